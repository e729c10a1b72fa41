#!/usr/bin/env bash
# Submits the benchmark suite to Slurm as one command: an array of N shard
# jobs (herdbench-array.sbatch) and a merge + report job that starts when
# every shard succeeded (herdbench-merge.sbatch, --dependency=afterok).
#
# Usage: tools/slurm/submit.sh [--shards N] [--wait] -- [herdbench run args]
#   --shards N  number of shards = array tasks (default 4)
#   --wait      block until the merge job ends; exit with its status
#   run args    as for `herdbench run`; --results-dir DIR (default results)
#               and --no-figures / --no-report also steer the merge job
# Run from anywhere; jobs run in the repository's root, which every node
# must see at the same path with the same build (build/release). Extra
# sbatch options come from Slurm's own SBATCH_* environment variables
# (e.g. SBATCH_PARTITION, SBATCH_EXCLUSIVE=1 for one shard per node).
# Prints the two job ids and the shard folder.
set -euo pipefail
cd "$(dirname "$0")/../.."
die() { echo "submit: error: $*" >&2; exit 2; }
shards=4 wait=0
while [ $# -gt 0 ]; do
  case $1 in
    --shards) [ $# -ge 2 ] || die "--shards needs a number"; shards=$2; shift 2 ;;
    --wait) wait=1; shift ;;
    --) shift; break ;;
    *) die "unknown option '$1' (usage: submit.sh [--shards N] [--wait] -- [run args])" ;;
  esac
done
[[ $shards =~ ^[1-9][0-9]*$ ]] || die "--shards: expected an integer >= 1, got '$shards'"
run_args=("$@")
results_dir=results merge_args=()
for ((i = 0; i < ${#run_args[@]}; i++)); do
  case ${run_args[i]} in
    --results-dir) results_dir=${run_args[i + 1]:-} ;;
    --results-dir=*) results_dir=${run_args[i]#*=} ;;
    --no-figures|--no-report) merge_args+=("${run_args[i]}") ;;
    --shard|--shard=*|--out|--out=*) die "'${run_args[i]}' is chosen by the array job" ;;
  esac
done
command -v sbatch >/dev/null || die "sbatch not found"
mkdir -p "$results_dir"
work=$(mktemp -d "$(cd "$results_dir" && pwd)/.shards.XXXXXX")
array=$(sbatch --parsable --array=1-"$shards" --output="$work/shard-%a.log" \
  tools/slurm/herdbench-array.sbatch "$work" "${run_args[@]}")
array=${array%%;*}
wait_flag=()
[ "$wait" -eq 0 ] || wait_flag=(--wait)
echo "submit: array job $array ($shards shards), shard files and logs in $work"
status=0
merge=$(sbatch --parsable "${wait_flag[@]}" --dependency=afterok:"$array" \
  --output="$work/merge.log" tools/slurm/herdbench-merge.sbatch "$work" "$shards" \
  --results-dir "$results_dir" "${merge_args[@]}") || status=$?
merge=${merge%%;*}
echo "submit: merge job $merge (after array job $array succeeds)"
if [ "$wait" -eq 1 ] && [ "$status" -eq 0 ]; then
  # sbatch --wait exits 0 also for a job cancelled before it started (its
  # dependency failed): ask for the final state while Slurm still has it.
  state=$(scontrol show job -o "$merge" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
  if [ -n "$state" ] && [ "$state" != COMPLETED ]; then
    echo "submit: error: merge job $merge ended $state (a shard failed? logs in $work)" >&2
    status=1
  fi
fi
exit "$status"
