#!/usr/bin/env bash
# One task of the Monte-Carlo campaign as a Slurm job array (docs/SLURM.md).
#
#   sbatch --array=0-7 --cpus-per-task=4 tools/slurm/campaign.sbatch \
#       OUT_DIR --scenarios all --trials 100 [other pecman-sim campaign options]
#
# Task i of an array of n tasks (the array must be 0-(n-1), without a step)
# runs shard i/n of the campaign's fixed trial order into OUT_DIR/shard-i with
# --jobs $SLURM_CPUS_PER_TASK and --resume, so a requeued or resubmitted task
# continues where it stopped instead of starting over. tools/slurm/submit.sh
# submits this array plus the dependent merge job (campaign-merge.sbatch).
#
# Instead of arguments, the environment may give the output directory and the
# campaign options: PECMAN_CAMPAIGN_OUT, PECMAN_CAMPAIGN_ARGS (split at
# whitespace). PECMAN_SIM is the pecman-sim binary (default: pecman-sim on
# PATH); sbatch copies this script to a spool directory, so paths relative to
# the script do not work: give absolute paths.
#
# The script sets --out, --shard, --jobs, --resume and --no-plots itself; the
# figures come from the merge.
#SBATCH --job-name=pecman-campaign
#SBATCH --array=0-7
#SBATCH --cpus-per-task=2
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail

die() { printf 'campaign.sbatch: error: %s\n' "$*" >&2; exit 2; }

out=${PECMAN_CAMPAIGN_OUT:-}
if [ $# -gt 0 ]; then
  out=$1
  shift
  args=("$@")
else
  # shellcheck disable=SC2206  # word splitting is the documented contract
  args=(${PECMAN_CAMPAIGN_ARGS:-})
fi
[ -n "$out" ] || die "no output directory: give OUT_DIR as the first argument or set PECMAN_CAMPAIGN_OUT"
[ ${#args[@]} -gt 0 ] || die "no campaign options (e.g. --scenarios all --trials 100)"
plots=(--no-plots)
for a in "${args[@]}"; do
  case "$a" in
    --out|--out=*|--shard|--shard=*|--jobs|--jobs=*|--resume)
      die "$a is set by this script, remove it from the campaign options" ;;
    --no-plots) plots=() ;;
  esac
done

[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || die "not a job array task (submit with sbatch --array=0-(N-1))"
task=$SLURM_ARRAY_TASK_ID
count=${SLURM_ARRAY_TASK_COUNT:?}
# A shard index must be 0..n-1: an array like 1-8 or 0-15:2 would leave
# trials out, so refuse it instead of producing a silently incomplete result.
if [ "${SLURM_ARRAY_TASK_MIN:-0}" != 0 ] || [ "${SLURM_ARRAY_TASK_MAX:-$((count - 1))}" != $((count - 1)) ]; then
  die "array must be 0-$((count - 1)) (got ${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?} for $count tasks)"
fi
jobs=${SLURM_CPUS_PER_TASK:-1}
sim=${PECMAN_SIM:-pecman-sim}
shard_dir="$out/shard-$task"
mkdir -p "$shard_dir"

echo "campaign.sbatch: job ${SLURM_ARRAY_JOB_ID:-?}_$task on $(hostname): shard $task/$count, $jobs jobs -> $shard_dir" >&2
# exec: Slurm's SIGTERM (scancel, preemption, time limit) reaches pecman-sim,
# which stops its workers and keeps every finished row for the --resume.
exec "$sim" campaign "${args[@]}" "${plots[@]}" \
  --shard "$task/$count" --out "$shard_dir" --jobs "$jobs" --resume
