#!/usr/bin/env bash
#SBATCH --job-name=herdbench-shard
#SBATCH --nodes=1
#SBATCH --ntasks=1
# One shard of the benchmark suite per Slurm array task (docs/benchmarks.md,
# "Slurm"). Submit from the repository's root, built at the commit to run:
#
#   sbatch --array=1-N tools/slurm/herdbench-array.sbatch WORK_DIR [run args]
#
# Task K runs `herdbench run [run args] --shard K/N --out
# WORK_DIR/shard-K-of-N.json` (shard 1 also writes the figure trajectories
# beside its file). WORK_DIR must be on a file system every node sees; the
# dependent job tools/slurm/herdbench-merge.sbatch joins the shards.
# tools/slurm/submit.sh submits both with one command.
# Environment: HERDBENCH_REPO (default: the submit folder), HERDBENCH
# (default: $HERDBENCH_REPO/build/release/apps/herdbench).
set -euo pipefail
die() { echo "herdbench-array: error: $*" >&2; exit 2; }
[ $# -ge 1 ] || die "usage: sbatch --array=1-N herdbench-array.sbatch WORK_DIR [run args]"
work=$1
shift
k=${SLURM_ARRAY_TASK_ID:-}
[ -n "$k" ] || die "not a Slurm array task (submit with sbatch --array=1-N)"
n=${SLURM_ARRAY_TASK_COUNT:?}
[ "${SLURM_ARRAY_TASK_MIN:-}" = 1 ] && [ "${SLURM_ARRAY_TASK_MAX:-}" = "$n" ] ||
  die "the array must be exactly 1-N (got ${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?} with $n tasks)"
repo=${HERDBENCH_REPO:-${SLURM_SUBMIT_DIR:-$PWD}}
herdbench=${HERDBENCH:-$repo/build/release/apps/herdbench}
[ -x "$herdbench" ] || die "$herdbench not built on $(hostname)"
cd "$repo"
mkdir -p "$work"
echo "herdbench-array: shard $k/$n on $(hostname), job ${SLURM_ARRAY_JOB_ID:-?}_$k"
exec "$herdbench" run "$@" --shard "$k/$n" --out "$work/shard-$k-of-$n.json"
