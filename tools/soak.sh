#!/usr/bin/env bash
# Soak: peak resident memory of `herdbench simulate` on Table I as the run
# grows (1e4, 1e5, 1e6 samples, T = 0.01 s), from the kernel's accounting
# (GNU time's "Maximum resident set size"). The trajectory is streamed to
# disk, so the peak should stay flat; fails when the 1e6-sample run needs
# more than SOAK_LIMIT_MB (default 50). Release build. Not part of the test
# suite (it takes minutes); methods in docs/performance.md.
set -euo pipefail
cd "$(dirname "$0")/.."
limit_mb="${SOAK_LIMIT_MB:-50}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
if [ -z "${HERDBENCH:-}" ]; then
  cmake --preset release >/dev/null
  cmake --build --preset release --target herdbench -- -j"$(nproc)" >/dev/null
  HERDBENCH=build/release/apps/herdbench
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
peak_kb() {  # prints the peak RSS (kB) of the command
  python3 - "$@" <<'PY'
import resource, subprocess, sys
subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL)
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
PY
}
last=0
for samples in 10000 100000 1000000; do
  duration=$((samples / 100))
  start=$(date +%s)
  kb=$(peak_kb "$HERDBENCH" simulate paper/table1-inverse --set "duration=$duration" \
         --out "$out/run-$samples")
  size=$(du -m "$out/run-$samples/trajectory.csv" | cut -f1)
  echo "soak: $samples samples: peak RSS $((kb / 1024)) MB, trajectory.csv $size MB, $(( $(date +%s) - start )) s"
  last=$kb
  rm -rf "$out/run-$samples"
done
if [ "$last" -gt $((limit_mb * 1024)) ]; then
  echo "soak: FAILED: peak RSS $((last / 1024)) MB > $limit_mb MB" >&2
  exit 1
fi
echo "soak: ok (<= $limit_mb MB)"
