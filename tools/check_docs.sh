#!/usr/bin/env bash
# Docs that cannot go stale: fails when a hand-written page of docs/ states
# a measured time, ratio or rate next to a backend or benchmark family
# (tools/check_docs.py says what counts and what is allowed). First proves
# the check can fail: a copy of docs/ with a planted "0.123 µs" must be
# refused. Run by .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."
py=/usr/bin/python3
[ -x "$py" ] || py=python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp -r docs "$tmp/docs"
printf '\nThe `lm` backend takes 0.123 µs per solve.\n' >> "$tmp/docs/solvers.md"
if "$py" tools/check_docs.py "$tmp/docs" > "$tmp/out" 2>&1; then
  echo "check_docs: self-test FAILED: a planted '0.123 µs' was not found" >&2
  exit 1
fi
grep -q "0.123 µs" "$tmp/out" || {
  echo "check_docs: self-test FAILED: the finding does not quote the figure" >&2
  cat "$tmp/out" >&2
  exit 1
}
"$py" tools/check_docs.py docs
echo "check_docs: PASS (docs/ states no hand-typed measured figure)"
