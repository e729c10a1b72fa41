#!/usr/bin/env bash
# Fuzzing: builds the libFuzzer targets (clang, ASan + UBSan, the `fuzz`
# preset) and runs each for a bounded time, seeded with the shipped scenarios
# and results and the committed regression corpus (tests/fuzz/regressions/).
# Fails on any crash, hang (> 5 s for one input), leak or memory blow-up; the
# failing input is left in build/fuzz/findings/<target>/ — add it to
# tests/fuzz/regressions/<target>/ with the fix.
#   FUZZ_SECONDS  time per target (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
seconds="${FUZZ_SECONDS:-60}"
cmake --preset fuzz >/dev/null
tools/build.sh fuzz scenario_fuzzer results_fuzzer compare_fuzzer merge_fuzzer

bin=build/fuzz
work="$bin/work"
findings="$bin/findings"
rm -rf "$work"
mkdir -p "$work" "$findings"
# Seeds: shipped inputs (copied, so the fuzzer's additions stay out of the
# source tree) and every past finding.
mkdir -p "$work/scenario" "$work/results" "$work/compare" "$work/merge"
find scenarios -name '*.yaml' -exec cp {} "$work/scenario/" \;
for f in results/baseline/baseline.json tests/compare/data/*.json; do
  cp "$f" "$work/results/"
  cp "$f" "$work/compare/"
done

status=0
# merge: the committed inputs (Monte Carlo and suite shards) are its seeds.
cp tests/compare/data/*.json "$work/merge/"

for target in scenario results compare merge; do
  mkdir -p "$findings/$target"
  start=$(date +%s)
  export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1"
  if ! "$bin/${target}_fuzzer" "$work/$target" "tests/fuzz/regressions/$target" \
      -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$findings/$target/" \
      > "$findings/$target.log" 2>&1; then
    echo "fuzz: $target FAILED (see $findings/$target.log; inputs in $findings/$target/)" >&2
    tail -40 "$findings/$target.log" >&2
    status=1
  fi
  runs=$(grep -ao 'stat::number_of_executed_units: *[0-9]*' "$findings/$target.log" | grep -o '[0-9]*$' || echo '?')
  echo "fuzz: $target: $((  $(date +%s) - start )) s, $runs inputs"
done
exit $status
