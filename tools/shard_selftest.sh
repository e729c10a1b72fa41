#!/usr/bin/env bash
# CI test of sharded runs (docs/benchmarks.md, "Sharded runs"): a small
# quick suite (closed-loop and replay benchmarks of both Table I scenarios)
# runs once unsharded and once as 2 shards through GNU parallel
# (tools/parallel_run.sh: run --shard, merge, report), and the merged file
# must equal the unsharded one on every deterministic counter
# (tools/shard_equal.sh). Then `herdbench report` and `compare` read it.
# Usage: tools/shard_selftest.sh   (builds the release preset's herdbench)
# Environment: HERDBENCH_SHARD_OUT folder for the files (default: temporary,
# removed on success).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
cmake --preset release >/dev/null
tools/build.sh release herdbench
export HERDBENCH=$PWD/build/release/apps/herdbench
out=${HERDBENCH_SHARD_OUT:-$(mktemp -d "${TMPDIR:-/tmp}/herdbench-shard-selftest.XXXXXX")}
mkdir -p "$out"
filter='^(closed_loop/table1-(inverse|exponential)/(implicit/(lm|lm-adaptive|eigen-hybrid)/warm-start/T:100|explicit/(euler|rk4)/T:10)|replay/table1-(inverse|exponential)/(lm-adaptive|eigen-hybrid)/warm-start)/'
start=$SECONDS
"$HERDBENCH" run --quick --filter "$filter" --no-report --out "$out/unsharded.json" >"$out/unsharded.log"
echo "shard-selftest: unsharded run: $((SECONDS - start)) s"
t=$SECONDS
tools/parallel_run.sh --shards 2 --jobs 2 -- --quick --filter "$filter" \
  --results-dir "$out/results" --no-figures >"$out/parallel.log" 2>&1 ||
  { cat "$out/parallel.log" >&2; echo "shard-selftest: FAIL: parallel_run.sh failed" >&2; exit 1; }
grep -E '^(  shard|merged:)' "$out/parallel.log"
echo "shard-selftest: 2 shards through GNU parallel, merged and reported: $((SECONDS - t)) s"
merged=$(sed -n 's/^merged: \(.*\) ([0-9]* benchmarks from .*/\1/p' "$out/parallel.log")
[ -f "$merged" ] && [ -f "$out/results/REPORT.md" ] ||
  { echo "shard-selftest: FAIL: no merged file or report" >&2; exit 1; }
tools/shard_equal.sh "$out/unsharded.json" "$merged" ||
  { echo "shard-selftest: FAIL: merged != unsharded (files in $out)" >&2; exit 1; }
echo "shard-selftest: PASS in $((SECONDS - start)) s"
[ -n "${HERDBENCH_SHARD_OUT:-}" ] || rm -rf "$out"
