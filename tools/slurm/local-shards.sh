#!/usr/bin/env bash
# The Slurm campaign without Slurm (docs/SLURM.md): the same N shards and the
# same merge, on this machine, with GNU parallel or plain shell background jobs.
#
#   tools/slurm/local-shards.sh --out DIR --shards N [--jobs-per-shard J]
#       [--parallel P] [--runner parallel|shell] [--sim PATH] [--no-plots]
#       -- CAMPAIGN_OPTIONS...
#
# Shard i runs tools/slurm/campaign.sbatch itself with the variables a Slurm
# array task would have (SLURM_ARRAY_TASK_ID=i, SLURM_ARRAY_TASK_COUNT=N,
# SLURM_CPUS_PER_TASK=J), so a shard here is exactly a shard there; P shards
# run at once (default: CPUs / J). Then campaign-merge.sbatch merges them into
# DIR. --runner defaults to GNU parallel when it is installed. Logs: DIR/logs/.
# Exit status: 0 when every shard and the merge succeeded, 1 otherwise.
# Re-running with the same DIR resumes every shard.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)

usage() { sed -n '2,15p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }
die() { printf 'local-shards.sh: error: %s\n' "$*" >&2; exit 2; }
posint() { case "$2" in '' | *[!0-9]* | 0) die "$1 must be a positive number, got '$2'" ;; esac; }

out='' shards='' per=1 par='' runner='' sim=${PECMAN_SIM:-} plots=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=${2:?--out needs DIR}; shift 2 ;;
    --shards) shards=${2:?--shards needs N}; shift 2 ;;
    --jobs-per-shard) per=${2:?--jobs-per-shard needs J}; shift 2 ;;
    --parallel) par=${2:?--parallel needs P}; shift 2 ;;
    --runner) runner=${2:?--runner needs parallel or shell}; shift 2 ;;
    --sim) sim=${2:?--sim needs PATH}; shift 2 ;;
    --no-plots) plots=(--no-plots); shift ;;
    --) shift; break ;;
    -h|--help) usage ;;
    *) die "unknown option '$1' (campaign options go after --)" ;;
  esac
done
campaign=("$@")
[ -n "$out" ] || die "missing --out DIR"
posint --shards "$shards"
posint --jobs-per-shard "$per"
[ -n "$par" ] || par=$(( $(nproc 2>/dev/null || echo 1) / per ))
[ "$par" -ge 1 ] 2>/dev/null || par=1
posint --parallel "$par"
[ ${#campaign[@]} -gt 0 ] || die "no campaign options after -- (e.g. -- --scenarios all --trials 100)"
if [ -z "$runner" ]; then
  if command -v parallel >/dev/null; then runner=parallel; else runner=shell; fi
fi
case "$runner" in
  parallel) command -v parallel >/dev/null || die "--runner parallel: GNU parallel is not installed (apt-get install parallel)" ;;
  shell) ;;
  *) die "--runner expects parallel or shell, got '$runner'" ;;
esac
if [ -z "$sim" ]; then
  sim="$root/build/host/bin/pecman-sim"
  [ -x "$sim" ] || sim=$(command -v pecman-sim) || die "no pecman-sim: build it (./tools/pecman build) or give --sim PATH"
fi
[ -x "$sim" ] || die "--sim $sim is not an executable"
mkdir -p "$out/logs"

# run_shard I: one array task, its output in DIR/logs/shard-I.log.
run_shard() {
  SLURM_ARRAY_JOB_ID=local SLURM_ARRAY_TASK_ID=$1 SLURM_ARRAY_TASK_COUNT=$shards SLURM_ARRAY_TASK_MIN=0 \
    SLURM_ARRAY_TASK_MAX=$((shards - 1)) SLURM_CPUS_PER_TASK=$per PECMAN_SIM=$sim \
    bash "$here/campaign.sbatch" "$out" "${campaign[@]}" >>"$out/logs/shard-$1.log" 2>&1
}

printf 'local-shards.sh: %s shards x %s jobs, %s at once (%s) -> %s\n' "$shards" "$per" "$par" "$runner" "$out" >&2
failed=0
if [ "$runner" = parallel ]; then
  export -f run_shard
  export here out shards per sim
  # Arrays cannot be exported: hand the campaign options over NUL-separated.
  PECMAN_CAMPAIGN_ARGV=$(printf '%s\0' "${campaign[@]}" | base64 -w0)
  export PECMAN_CAMPAIGN_ARGV
  # shellcheck disable=SC2016  # expanded by the shell parallel starts
  PARALLEL_SHELL=bash parallel --will-cite -j "$par" --joblog "$out/logs/parallel.joblog" \
    'mapfile -d "" -t campaign < <(printf %s "$PECMAN_CAMPAIGN_ARGV" | base64 -d); run_shard {}' \
    ::: $(seq 0 $((shards - 1))) || failed=$?
else
  pids=()
  for ((i = 0; i < shards; i++)); do
    while [ "$(jobs -rp | wc -l)" -ge "$par" ]; do wait -n || true; done
    run_shard "$i" &
    pids+=($!)
  done
  for i in "${!pids[@]}"; do
    wait "${pids[$i]}" || { failed=$((failed + 1)); echo "local-shards.sh: shard $i failed, see $out/logs/shard-$i.log" >&2; }
  done
fi
if [ "$failed" -ne 0 ]; then
  echo "local-shards.sh: $failed shard(s) failed (logs in $out/logs/); not merging" >&2
  exit 1
fi
PECMAN_SIM=$sim bash "$here/campaign-merge.sbatch" "$out" "$shards" "${plots[@]}" \
  >>"$out/logs/merge.log" 2>&1 || { echo "local-shards.sh: merge failed, see $out/logs/merge.log" >&2; exit 1; }
tail -n 1 "$out/logs/merge.log" >&2
