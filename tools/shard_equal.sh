#!/usr/bin/env bash
# Checks that a merged sharded run equals an unsharded run of the same suite
# on everything that does not depend on timing:
#  - the same benchmarks, entries in the same order, the same errors
#    (error_occurred and error_message of every entry, and the same
#    skipped benchmarks at the same places);
#  - every counter the regression gate checks equal: the rows of the metric
#    schema (sim/metrics/metric_schema.h, printed by `herdbench list --metrics`)
#    whose gate is higher-is-worse, lower-is-worse or final-error.
#    `herdbench compare` passes in both directions, with a zero final-error
#    tolerance, so no such counter is worse either way. The script lists the
#    counters it checks, read from the schema.
# Usage: tools/shard_equal.sh UNSHARDED.json MERGED.json
# Environment: HERDBENCH (default build/release/apps/herdbench).
# Exit 0 equal, 1 different, 2 bad usage.
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: shard_equal.sh UNSHARDED.json MERGED.json" >&2; exit 2; }
herdbench=${HERDBENCH:-$(cd "$(dirname "$0")/.." && pwd)/build/release/apps/herdbench}
python3 - "$1" "$2" <<'PY' || exit 1
import json, sys
def entries(path):
    with open(path) as f:  # Python's json reads Google Benchmark's NaN tokens
        d = json.load(f)
    ran = [(e["name"], e.get("run_type"), e.get("error_occurred", False),
            e.get("error_message", "")) for e in d["benchmarks"]]
    # Benchmarks that did not run, with their places in the suite.
    skipped = [(e["name"], "skipped", e.get("position"), e["error_message"])
               for e in d.get("skipped", [])]
    return ran + skipped
a, b = entries(sys.argv[1]), entries(sys.argv[2])
if a != b:
    for i, (x, y) in enumerate(zip(a + [None] * len(b), b + [None] * len(a))):
        if x != y:
            print(f"shard_equal: entry {i} differs: {x} vs {y}", file=sys.stderr)
            break
    sys.exit(1)
print(f"shard_equal: {len(a)} entries, same names, order and errors")
PY
# The deterministic counters of the schema (columns: name, ..., counter 8,
# gate 10; see the header line of `herdbench list --metrics`).
gated=$("$herdbench" list --metrics | awk -F'\t' '
  NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  $col["gate"] ~ /^(higher-is-worse|lower-is-worse|final-error)$/ {
    printf "%s%s", sep, $col["counter"]; sep = ", " }')
[ -n "$gated" ] || { echo "shard_equal: no gated counter in '$herdbench list --metrics'" >&2; exit 2; }
echo "shard_equal: gated counters compared: $gated"
for pair in "$1 $2" "$2 $1"; do
  # shellcheck disable=SC2086
  if ! out=$("$herdbench" compare $pair --final-error-tolerance 0); then
    echo "$out" >&2
    echo "shard_equal: deterministic counters differ (herdbench compare $pair)" >&2
    exit 1
  fi
  tail -1 <<<"$out"
done
