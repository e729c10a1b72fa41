#!/usr/bin/env bash
# Opt-in end-to-end test of the Slurm scripts on this machine: starts a
# single-node Slurm cluster (munged + slurmctld + slurmd on localhost) whose
# key, configuration, state and logs all live in a temporary folder — the
# system's /etc/slurm and /etc/munge are not touched — submits a small quick
# suite with tools/slurm/submit.sh (array of 2 shards + dependent merge and
# report job), waits for it and checks the merged file against an unsharded
# run (tools/shard_equal.sh); then a suite whose shards fail must not be
# merged (the dependent job is cancelled). Everything it started is stopped on exit, also
# on failure (trap). Needs root (the daemons run as root here) and the
# Debian packages slurm-wlm and munge; no systemd (daemons start directly,
# process tracking by /proc and no task plugin, so no cgroups are needed).
# Usage: tools/slurm/selftest.sh   (builds the release preset's herdbench)
# Environment: HERDBENCH_SLURM_KEEP=1 keeps the temporary folder.
# Exit 0 pass, 1 fail.
set -euo pipefail
cd "$(dirname "$0")/../.."
repo=$PWD
for tool in munged slurmctld slurmd sbatch sinfo scontrol; do
  command -v "$tool" >/dev/null || PATH=$PATH:/usr/sbin
  command -v "$tool" >/dev/null || { echo "selftest: $tool not found (apt-get install slurm-wlm)" >&2; exit 1; }
done
[ "$(id -u)" -eq 0 ] || { echo "selftest: run as root (the test daemons run as root)" >&2; exit 1; }
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
cmake --preset release >/dev/null
cmake --build --preset release --target herdbench -- -j"$(nproc)" >/dev/null
export HERDBENCH=$repo/build/release/apps/herdbench

tmp=$(mktemp -d "${TMPDIR:-/tmp}/herdbench-slurm.XXXXXX")
pids=()
cleanup() {
  local status=$?
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ "$status" -ne 0 ]; then
    echo "selftest: FAIL; daemon logs:" >&2
    tail -n 15 "$tmp"/log/* >&2 2>/dev/null || true
  fi
  if [ "${HERDBENCH_SLURM_KEEP:-0}" = 1 ]; then
    echo "selftest: files kept in $tmp" >&2
  else
    rm -rf "$tmp"
  fi
  echo "selftest: stopped ${#pids[@]} daemons"
}
trap cleanup EXIT
trap 'exit 1' INT TERM
mkdir -p "$tmp"/{munge,state,spool,log,results}
chmod 700 "$tmp/munge"

# munge: a fresh key and socket of our own.
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$tmp/munge/munge.key"
munged --foreground --force --key-file="$tmp/munge/munge.key" \
  --socket="$tmp/munge/munge.socket" --pid-file="$tmp/munge/munged.pid" \
  --seed-file="$tmp/munge/munged.seed" --log-file="$tmp/log/munged.log" \
  >"$tmp/log/munged.out" 2>&1 &
pids+=($!)

host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
cat >"$tmp/slurm.conf" <<CONF
ClusterName=herdbench-selftest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
PlugStackConfig=$tmp/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
DependencyParameters=kill_invalid_depend
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=selftest Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
: >"$tmp/plugstack.conf"
export SLURM_CONF=$tmp/slurm.conf
for _ in $(seq 50); do [ -S "$tmp/munge/munge.socket" ] && break; sleep 0.1; done
slurmctld -D -i -f "$SLURM_CONF" >"$tmp/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >"$tmp/log/slurmd.out" 2>&1 &
pids+=($!)
ready=0
for _ in $(seq 60); do
  if sinfo -h -N -o '%t' 2>/dev/null | grep -qE '^idle'; then ready=1; break; fi
  sleep 0.5
done
[ "$ready" -eq 1 ] || { echo "selftest: the node did not come up" >&2; exit 1; }
echo "selftest: single-node Slurm up ($(sinfo -h -o '%P %D node(s) %C CPUs(A/I/O/T) %t'))"

filter='^(closed_loop/table1-inverse/(implicit/(lm|eigen-hybrid)/warm-start/T:100|explicit/euler/T:10)|replay/table1-inverse/eigen-hybrid/warm-start)/'
"$HERDBENCH" run --quick --filter "$filter" --no-report --out "$tmp/unsharded.json" >"$tmp/log/unsharded.run.log"
start=$SECONDS
tools/slurm/submit.sh --shards 2 --wait -- --quick --filter "$filter" \
  --results-dir "$tmp/results" --no-figures
echo "selftest: array + merge jobs finished in $((SECONDS - start)) s"
work=$(find "$tmp/results" -maxdepth 1 -name '.shards.*' -type d)
for log in "$work"/shard-*.log "$work"/merge.log; do
  echo "--- $(basename "$log")"
  grep -vE '^\[ *[0-9]+/' "$log" || true
done
merged=$(sed -n 's/^merged: \(.*\) ([0-9]* benchmarks from .*/\1/p' "$work/merge.log")
[ -f "$merged" ] && [ -f "$tmp/results/REPORT.md" ] ||
  { echo "selftest: no merged file or report" >&2; exit 1; }
tools/shard_equal.sh "$tmp/unsharded.json" "$merged"

# A failing shard: the merge job must never run and --wait must fail.
if tools/slurm/submit.sh --shards 2 --wait -- --quick --filter '^no-such-benchmark/' \
  --results-dir "$tmp/failing" --no-figures; then
  echo "selftest: a failing array was merged" >&2
  exit 1
fi
failed=$(find "$tmp/failing" -maxdepth 1 -name '.shards.*' -type d)
grep -h 'error' "$failed"/shard-*.log
[ ! -e "$failed/merge.log" ] || ! grep -q '^merged:' "$failed/merge.log" ||
  { echo "selftest: the merge job ran after a failed shard" >&2; exit 1; }
echo "selftest: a failing shard stops the merge job (as expected)"
echo "selftest: PASS"
