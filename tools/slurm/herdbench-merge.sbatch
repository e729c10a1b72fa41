#!/usr/bin/env bash
#SBATCH --job-name=herdbench-merge
#SBATCH --nodes=1
#SBATCH --ntasks=1
# Joins the shards of tools/slurm/herdbench-array.sbatch and writes the
# report; submit it to start after the whole array succeeded:
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID tools/slurm/herdbench-merge.sbatch \
#       WORK_DIR N [--results-dir DIR] [--no-figures] [--no-report]
#
# Merges WORK_DIR/shard-*-of-N.json into DIR/<machine>/<date>-<commit>
# [-quick].json (DIR default results, relative to the submit folder) with
# `herdbench merge`, then `herdbench report` writes DIR/REPORT.md.
# Environment: as herdbench-array.sbatch.
set -euo pipefail
die() { echo "herdbench-merge: error: $*" >&2; exit 2; }
[ $# -ge 2 ] || die "usage: herdbench-merge.sbatch WORK_DIR N [--results-dir DIR] [--no-figures] [--no-report]"
work=$1 n=$2
shift 2
results_dir=results report=1 report_args=()
while [ $# -gt 0 ]; do
  case $1 in
    --results-dir) [ $# -ge 2 ] || die "--results-dir needs a folder"; results_dir=$2; shift 2 ;;
    --no-figures) report_args+=(--no-figures); shift ;;
    --no-report) report=0; shift ;;
    *) die "unknown option '$1'" ;;
  esac
done
repo=${HERDBENCH_REPO:-${SLURM_SUBMIT_DIR:-$PWD}}
herdbench=${HERDBENCH:-$repo/build/release/apps/herdbench}
cd "$repo"
shopt -s nullglob
files=("$work"/shard-*-of-"$n".json)
[ ${#files[@]} -gt 0 ] || die "no shard files $work/shard-*-of-$n.json"
line=$("$herdbench" merge "${files[@]}" --results-dir "$results_dir")
echo "$line"
merged=$(sed -n 's/^merged: \(.*\) ([0-9]* benchmarks from .*/\1/p' <<<"$line")
[ -n "$merged" ] || die "merge printed no output file"
if [ "$report" -eq 1 ]; then
  "$herdbench" report "$merged" --out "$results_dir/REPORT.md" "${report_args[@]}"
fi
