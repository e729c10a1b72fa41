#!/usr/bin/env bash
# End-to-end test of the instruction gate (docs/ci.md): a deliberately
# slowed build must fail `herdbench compare` while an unchanged rebuild
# passes it.
#
#  1. Builds the release preset and build/gate-slowed: the same flags plus
#     the test-only HERDBENCH_TEST_SLOWDOWN=ON, which adds fixed extra work
#     to the `lm` backend's iteration loop. Only lm_root_solver.cc differs,
#     so the compiler cache serves every other object.
#  2. Measures the lm instruction count three times (`herdbench baseline
#     --instructions-only --solvers lm`): a reference and an unchanged
#     rerun with the release build, and one with the slowed build.
#  3. Expects `herdbench compare reference unchanged` to exit 0 and
#     `herdbench compare reference slowed` to exit 1.
#
# Usage: tools/gate_selftest.sh
# Environment:
#   HERDBENCH_GATE_OUT              folder for the files (default: a new
#                                   temporary folder)
#   HERDBENCH_GATE_BUILD_DIR        unchanged build (default: the release
#                                   preset's, build/release)
#   HERDBENCH_GATE_SLOWED_BUILD_DIR slowed build (default build/gate-slowed)
#   HERDBENCH_GATE_JOBS             parallel build jobs (default: nproc)
# Exit: 0 when both expectations hold, 1 otherwise, 2 when a step failed.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
out="${HERDBENCH_GATE_OUT:-}"
[ -n "$out" ] || out=$(mktemp -d "${TMPDIR:-/tmp}/herdbench-gate-selftest.XXXXXX")
mkdir -p "$out"

jobs="${HERDBENCH_GATE_JOBS:-$(nproc)}"
build="${HERDBENCH_GATE_BUILD_DIR:-build/release}"
slowed_build="${HERDBENCH_GATE_SLOWED_BUILD_DIR:-build/gate-slowed}"
configure() {  # configure DIR [CACHE ARGS]: like the release preset
  local dir=$1
  shift
  if ! cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
       -DHERDBENCH_WERROR=ON -DHERDBENCH_SANITIZE=OFF "$@" \
       >"$out/configure.log" 2>&1; then
    cat "$out/configure.log" >&2
    echo "gate-selftest: ERROR: configuring $dir failed" >&2
    exit 2
  fi
}
start=$SECONDS
if [ -z "${HERDBENCH_GATE_BUILD_DIR:-}" ]; then
  cmake --preset release -DHERDBENCH_TEST_SLOWDOWN=OFF >/dev/null
else
  configure "$build" -DHERDBENCH_TEST_SLOWDOWN=OFF
fi
cmake --build "$build" --target herdbench -- -j"$jobs"
configure "$slowed_build" -DHERDBENCH_BUILD_TESTS=OFF \
  -DHERDBENCH_TEST_SLOWDOWN=ON
cmake --build "$slowed_build" --target herdbench -- -j"$jobs"
echo "gate-selftest: builds took $((SECONDS - start)) s"

release="$build/apps/herdbench"
slowed="$slowed_build/apps/herdbench"
measure() {  # measure BINARY NAME
  if ! "$1" baseline --instructions-only --solvers lm --out "$out/$2.json" \
       >"$out/$2.log" 2>&1; then
    cat "$out/$2.log" >&2
    echo "gate-selftest: ERROR: measuring $2 failed" >&2
    exit 2
  fi
}
instructions() {  # the lm entry's instruction count in FILE
  sed -n 's/^ *"instructions": \([0-9][0-9]*\),\{0,1\}$/\1/p' "$1"
}
measure "$release" reference
measure "$release" unchanged
measure "$slowed" slowed
if ! grep -q 'test slowdown build' "$out/slowed.json"; then
  echo "gate-selftest: ERROR: $slowed is not a slowdown build" >&2
  exit 2
fi

ref=$(instructions "$out/reference.json")
unchanged=$(instructions "$out/unchanged.json")
slow=$(instructions "$out/slowed.json")
change() {  # change A B: (B - A) / A in percent
  awk -v a="$1" -v b="$2" 'BEGIN { printf "%+.3f %%", 100 * (b - a) / a }'
}
echo "gate-selftest: lm instructions: reference $ref," \
     "unchanged $unchanged ($(change "$ref" "$unchanged"))," \
     "slowed $slow ($(change "$ref" "$slow"))"

compare_exit() {  # compare_exit NAME: herdbench compare's exit code
  local rc=0
  "$release" compare "$out/reference.json" "$out/$1.json" \
    --out "$out/compare-$1.md" >"$out/compare-$1.log" 2>&1 || rc=$?
  echo "$rc"
}
failures=0
check() {  # check WHAT EXPECTED ACTUAL
  if [ "$2" = "$3" ]; then
    echo "gate-selftest: ok:   $1: compare exit $3"
  else
    echo "gate-selftest: FAIL: $1: compare exit $3, expected $2"
    failures=$((failures + 1))
  fi
}
check "unchanged rebuild passes the instruction gate" 0 \
  "$(compare_exit unchanged)"
check "slowed build fails the instruction gate" 1 "$(compare_exit slowed)"
echo "gate-selftest: files in $out"
if [ "$failures" -ne 0 ]; then
  for f in "$out"/compare-*.log; do echo "--- $f"; cat "$f"; done
  exit 1
fi
echo "gate-selftest: PASS"
