#!/usr/bin/env bash
# Runs the benchmark suite as N shards with GNU parallel — on this machine or
# on ssh hosts — then merges the shards and writes the report, the way one
# `herdbench run` would (docs/benchmarks.md, "Sharded runs").
#
# Usage: tools/parallel_run.sh [--shards N] [--jobs J] [--hosts FILE]
#                              [--keep-shards] -- [herdbench run args]
#   --shards N     number of shards (default: the number of hosts in FILE,
#                  else 2)
#   --jobs J       shards at a time per host (default 1: concurrent shards
#                  on one host share its cores and slow each other's wall
#                  times; the deterministic counters do not change)
#   --hosts FILE   GNU parallel --sshloginfile: one ssh login per line, ':'
#                  for this machine. Every host must have this repository at
#                  the same path, built at the same commit, and see the same
#                  results folder (a shared file system): shards write their
#                  files there and shard 1 its figure trajectories.
#   --keep-shards  keep the shard files after a successful merge
#   run args       passed to every `herdbench run --shard K/N`, e.g. --quick,
#                  --filter REGEX, --results-dir DIR (default results),
#                  --no-figures, --no-report (merge only)
# Environment: HERDBENCH (default build/release/apps/herdbench).
# Exit: 0 merged (and reported), 1 a shard, the merge or the report failed,
# 2 bad usage.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
herdbench=${HERDBENCH:-$repo/build/release/apps/herdbench}
die() { echo "parallel_run: error: $*" >&2; exit "${2:-1}"; }
usage() { sed -n '5,24p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }

shards="" jobs=1 hosts="" keep=0
while [ $# -gt 0 ]; do
  case $1 in
    --shards) [ $# -ge 2 ] || usage; shards=$2; shift 2 ;;
    --jobs) [ $# -ge 2 ] || usage; jobs=$2; shift 2 ;;
    --hosts) [ $# -ge 2 ] || usage; hosts=$2; shift 2 ;;
    --keep-shards) keep=1; shift ;;
    --) shift; break ;;
    *) echo "parallel_run: unknown option '$1'" >&2; usage ;;
  esac
done
run_args=("$@")
results_dir=results report=1 figures=1
for ((i = 0; i < ${#run_args[@]}; i++)); do
  case ${run_args[i]} in
    --results-dir) results_dir=${run_args[i + 1]:-} ;;
    --results-dir=*) results_dir=${run_args[i]#*=} ;;
    --no-report) report=0 ;;
    --no-figures) figures=0 ;;
    --shard|--shard=*|--out|--out=*|--shard-plan|--shard-plan=*)
      die "'${run_args[i]}' is chosen by this script; leave it out of the run args" 2 ;;
  esac
done
command -v parallel >/dev/null || die "GNU parallel not found (tools/setup.sh installs it)"
[ -x "$herdbench" ] || die "$herdbench not built (cmake --build --preset release --target herdbench)"
parallel_args=(--will-cite --halt "soon,fail=1" -j "$jobs" --line-buffer)
if [ -n "$hosts" ]; then
  [ -r "$hosts" ] || die "--hosts: cannot read '$hosts'" 2
  parallel_args+=(--sshloginfile "$hosts" --workdir "$repo")
  [ -n "$shards" ] || shards=$(grep -cvE '^[[:space:]]*(#|$)' "$hosts" || true)
fi
[ -n "$shards" ] || shards=2
[[ $shards =~ ^[1-9][0-9]*$ ]] || die "--shards: expected an integer >= 1, got '$shards'" 2
[[ $jobs =~ ^[1-9][0-9]*$ ]] || die "--jobs: expected an integer >= 1, got '$jobs'" 2

mkdir -p "$results_dir"
results_abs=$(cd "$results_dir" && pwd)
work=$(mktemp -d "$results_abs/.shards.XXXXXX")
echo "parallel_run: $shards shards, files in $work" >&2
# One shell command per shard (run on the host GNU parallel picks).
cmd=$(printf '%q ' "$herdbench" run "${run_args[@]}")
cmd+="--shard {}/$shards --out $(printf '%q' "$work")/shard-{}-of-$shards.json"
start=$SECONDS
status=0
parallel "${parallel_args[@]}" --joblog "$work/joblog" \
  --tagstring "[shard {}/$shards]" "cd $(printf '%q' "$repo") && $cmd" \
  ::: $(seq 1 "$shards") || status=$?
echo "parallel_run: shards took $((SECONDS - start)) s; per shard (host, seconds, exit):" >&2
# joblog: Seq (= K, the arguments are 1..N in order), Host, Starttime,
# JobRuntime, Send, Receive, Exitval, Signal, Command.
awk -F'\t' -v n="$shards" 'NR > 1 { printf "  shard %s/%s  %s  %.1f s  exit %s\n", $1, n, $2, $4, $7 }' \
  "$work/joblog" | sort -n -k2 >&2
if [ "$status" -ne 0 ]; then
  die "a shard failed (GNU parallel exit $status; see the [shard K/N] lines and the table above); shard files kept in $work"
fi
merged_line=$("$herdbench" merge "$work"/shard-*-of-"$shards".json --results-dir "$results_dir") ||
  die "merge failed; shard files kept in $work"
echo "$merged_line"
merged=$(sed -n 's/^merged: \(.*\) ([0-9]* benchmarks from .*/\1/p' <<<"$merged_line")
[ -n "$merged" ] || die "merge printed no output file"
if [ "$report" -eq 1 ]; then
  report_args=("$merged" --out "$results_dir/REPORT.md")
  [ "$figures" -eq 1 ] || report_args+=(--no-figures)
  "$herdbench" report "${report_args[@]}" || die "report failed (merged file: $merged)"
fi
if [ "$keep" -eq 0 ]; then rm -rf "$work"; else echo "parallel_run: shard files kept in $work" >&2; fi
echo "parallel_run: done in $((SECONDS - start)) s: $merged"
