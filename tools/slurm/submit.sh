#!/usr/bin/env bash
# Submit the Monte-Carlo campaign to Slurm: a job array of N shard tasks
# (campaign.sbatch) and a merge job that starts when all of them succeeded
# (campaign-merge.sbatch, --dependency=afterok). See docs/SLURM.md.
#
#   tools/slurm/submit.sh --out DIR --tasks N [--cpus C] [--sim PATH]
#       [--no-plots] [--array-max M] [--sbatch ARG]... -- CAMPAIGN_OPTIONS...
#
# CAMPAIGN_OPTIONS are pecman-sim campaign's (--scenarios, --trials, ...),
# without --out/--shard/--jobs/--resume, which the array task sets.
# --sbatch ARG is passed to both sbatch calls (e.g. --sbatch --partition=cpu
# --sbatch --time=12:00:00); --array-max M limits how many tasks run at once.
# Prints "ARRAY_JOB_ID MERGE_JOB_ID" on stdout; everything else on stderr.
# Logs: DIR/logs/. Re-running with the same DIR resumes every shard.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)

usage() { sed -n '2,14p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }
die() { printf 'submit.sh: error: %s\n' "$*" >&2; exit 2; }

out='' tasks='' cpus=2 sim=${PECMAN_SIM:-} plots=() extra=() array_max=''
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=${2:?--out needs DIR}; shift 2 ;;
    --tasks) tasks=${2:?--tasks needs N}; shift 2 ;;
    --cpus) cpus=${2:?--cpus needs C}; shift 2 ;;
    --sim) sim=${2:?--sim needs PATH}; shift 2 ;;
    --array-max) array_max=${2:?--array-max needs M}; shift 2 ;;
    --no-plots) plots=(--no-plots); shift ;;
    --sbatch) extra+=("${2:?--sbatch needs ARG}"); shift 2 ;;
    --) shift; break ;;
    -h|--help) usage ;;
    *) die "unknown option '$1' (campaign options go after --)" ;;
  esac
done
campaign=("$@")
[ -n "$out" ] || die "missing --out DIR"
case "$tasks" in '' | *[!0-9]* | 0) die "--tasks must be a positive number, got '$tasks'" ;; esac
case "$cpus" in '' | *[!0-9]* | 0) die "--cpus must be a positive number, got '$cpus'" ;; esac
case "$array_max" in '' ) ;; *[!0-9]* | 0) die "--array-max must be a positive number" ;; esac
[ ${#campaign[@]} -gt 0 ] || die "no campaign options after -- (e.g. -- --scenarios all --trials 100)"
command -v sbatch >/dev/null || die "sbatch not found (is this a Slurm login node?)"

# The tasks run on other nodes from a spooled copy of the script: every path
# they see must be absolute and on a shared file system.
if [ -z "$sim" ]; then
  if [ -x "$root/build/host/bin/pecman-sim" ]; then
    sim="$root/build/host/bin/pecman-sim"
  else
    sim=$(command -v pecman-sim) || die "no pecman-sim: build it (./tools/pecman build) or give --sim PATH"
  fi
fi
[ -x "$sim" ] || die "--sim $sim is not an executable"
sim=$(cd "$(dirname "$sim")" && pwd)/$(basename "$sim")
# Catch a binary without the campaign command here, not N times on the cluster.
"$sim" campaign --help >/dev/null 2>&1 || die "$sim has no 'campaign' command"
mkdir -p "$out/logs"
out=$(cd "$out" && pwd)

range="0-$((tasks - 1))"
[ -n "$array_max" ] && range="$range%$array_max"
export PECMAN_SIM="$sim"
array_id=$(sbatch --parsable --array="$range" --cpus-per-task="$cpus" \
  --output="$out/logs/shard-%a.log" --open-mode=append --requeue \
  "${extra[@]}" "$here/campaign.sbatch" "$out" "${campaign[@]}") \
  || die "sbatch of the array failed"
array_id=${array_id%%;*}  # --parsable prints "id[;cluster]"
merge_id=$(sbatch --parsable --dependency="afterok:$array_id" --kill-on-invalid-dep=yes \
  --output="$out/logs/merge.log" --open-mode=append \
  "${extra[@]}" "$here/campaign-merge.sbatch" "$out" "$tasks" "${plots[@]}") \
  || die "sbatch of the merge job failed (the array $array_id is queued: scancel $array_id)"
merge_id=${merge_id%%;*}
printf 'submit.sh: array job %s (%s tasks x %s CPUs), merge job %s -> %s\n' \
  "$array_id" "$tasks" "$cpus" "$merge_id" "$out" >&2
printf '%s %s\n' "$array_id" "$merge_id"
