#!/usr/bin/env bash
# The CI performance-regression gate (docs/ci.md): build Release, measure
# the gate suite with `herdbench baseline` (the quick Google Benchmark suite
# plus callgrind instruction counts of a fixed workload per backend), then
# `herdbench compare` it against the committed baseline. Deterministic
# counters and instruction counts gate; wall time is reported only.
#
# Usage: tools/gate.sh [extra `herdbench compare` flags, e.g.
#                       --threshold-instructions 0.05]
# Environment:
#   HERDBENCH_GATE_BASELINE  baseline file
#                            (default results/baseline/baseline.json)
#   HERDBENCH_GATE_OUT       folder for current.json and compare.md
#                            (default: a new temporary folder)
#   HERDBENCH_GATE_SOLVERS   comma-separated backends to measure (default: all;
#                            the other backends' benchmarks are then missing
#                            from current.json, so compare gets --allow-missing)
#   HERDBENCH_GATE_BUILD_DIR build folder (default: the release preset's,
#                            build/release); configured like that preset
#   HERDBENCH_GATE_JOBS      parallel build jobs (default: nproc)
# Exit: 0 pass, 1 regression, 2 unusable input (compare's codes); when
# measuring fails, `herdbench baseline`'s code (3: a tool missing or failing).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"

baseline="${HERDBENCH_GATE_BASELINE:-results/baseline/baseline.json}"
if [ ! -f "$baseline" ]; then
  echo "gate: ERROR: no baseline at $baseline; create it on purpose with" \
       "'herdbench baseline' (docs/ci.md)" >&2
  exit 2
fi
out="${HERDBENCH_GATE_OUT:-}"
[ -n "$out" ] || out=$(mktemp -d "${TMPDIR:-/tmp}/herdbench-gate.XXXXXX")
mkdir -p "$out"

start=$SECONDS
build="${HERDBENCH_GATE_BUILD_DIR:-build/release}"
if [ -z "${HERDBENCH_GATE_BUILD_DIR:-}" ]; then
  cmake --preset release -DHERDBENCH_TEST_SLOWDOWN=OFF >/dev/null
else
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DHERDBENCH_WERROR=ON -DHERDBENCH_SANITIZE=OFF \
    -DHERDBENCH_TEST_SLOWDOWN=OFF >/dev/null
fi
# `herdbench` depends on herdbench-bench and herdbench-workload.
jobs="${HERDBENCH_GATE_JOBS:-$(nproc)}"
cmake --build "$build" --target herdbench -- -j"$jobs"
echo "gate: build took $((SECONDS - start)) s"

herdbench="$build/apps/herdbench"
measure_args=(--out "$out/current.json")
compare_args=()
if [ -n "${HERDBENCH_GATE_SOLVERS:-}" ]; then
  measure_args+=(--solvers "$HERDBENCH_GATE_SOLVERS")
  compare_args+=(--allow-missing)
fi
start=$SECONDS
rc=0
"$herdbench" baseline "${measure_args[@]}" || rc=$?
if [ "$rc" -ne 0 ]; then
  echo "gate: ERROR: measuring failed (herdbench baseline exit $rc)" >&2
  exit "$rc"
fi
echo "gate: measuring took $((SECONDS - start)) s"

rc=0
"$herdbench" compare "$baseline" "$out/current.json" --out "$out/compare.md" \
  ${compare_args[@]+"${compare_args[@]}"} "$@" || rc=$?
case "$rc" in
  0) verdict="PASS (gated counters and instruction counts did not regress)" ;;
  1) verdict="FAIL (performance regression; see the report)" ;;
  *) verdict="ERROR (herdbench compare exit $rc: unusable input)" ;;
esac
echo "gate: $verdict"
echo "gate: report $out/compare.md, measurements $out/current.json," \
     "baseline $baseline"
exit "$rc"
