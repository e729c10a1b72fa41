#!/usr/bin/env bash
# Builds a CMake preset with a progress display instead of ninja's stream:
# one line "build PRESET: K/N (P%)" redrawn in place on a terminal, a line
# every 10 % otherwise (CI logs). Anything the build prints besides ninja's
# status lines (compiler errors, warnings, CMake messages) is shown at once,
# and a failure ends with the failing commands and ninja's exit code.
# Usage: tools/build.sh PRESET [TARGET...]   (after `cmake --preset PRESET`)
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: tools/build.sh PRESET [TARGET...]" >&2; exit 2; }
preset=$1
shift
targets=()
for t in "$@"; do targets+=(--target "$t"); done
tty=0
[ -t 2 ] && tty=1
start=$SECONDS
export NINJA_STATUS="[%f/%t] "
set +e
cmake --build --preset "$preset" "${targets[@]}" -- -j"$(nproc)" 2>&1 |
  awk -v tty="$tty" -v preset="$preset" '
    function status(done, total,   pct) {
      pct = total > 0 ? int(100 * done / total) : 100
      if (tty) {
        printf "\rbuild %s: %d/%d (%d%%)", preset, done, total, pct > "/dev/stderr"
        shown = 1
      } else if (pct >= next_pct || done == total) {
        printf "build %s: %d/%d (%d%%)\n", preset, done, total, pct > "/dev/stderr"
        next_pct = pct - pct % 10 + 10
      }
      fflush("/dev/stderr")
    }
    /^\[[0-9]+\/[0-9]+\] / {
      split(substr($1, 2, length($1) - 2), n, "/")
      status(n[1] + 0, n[2] + 0)
      next
    }
    /^ninja: no work to do/ { next }
    {
      if (shown) { printf "\n" > "/dev/stderr"; shown = 0 }
      print > "/dev/stderr"
      fflush("/dev/stderr")
    }
    END { if (shown) printf "\n" > "/dev/stderr" }'
rc=${PIPESTATUS[0]}
set -e
if [ "$rc" -ne 0 ]; then
  echo "build $preset: FAILED (exit $rc); the errors are above" >&2
  exit "$rc"
fi
echo "build $preset: done in $((SECONDS - start)) s" >&2
