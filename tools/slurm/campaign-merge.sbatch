#!/usr/bin/env bash
# The merge job after a campaign job array (docs/SLURM.md):
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID tools/slurm/campaign-merge.sbatch OUT_DIR N [--no-plots]
#
# Checks that OUT_DIR/shard-0 .. OUT_DIR/shard-(N-1) each hold a trials.csv
# made with the same settings, then runs `pecman-sim campaign-merge` into
# OUT_DIR itself: OUT_DIR/trials.csv, summary.json, REPORT.md and (without
# --no-plots) the figures, the same layout as a one-machine
# `pecman-sim campaign --out OUT_DIR`. Also used by tools/slurm/local-shards.sh.
# PECMAN_SIM is the pecman-sim binary (default: pecman-sim on PATH).
#SBATCH --job-name=pecman-campaign-merge
#SBATCH --cpus-per-task=1
set -euo pipefail

die() { printf 'campaign-merge: error: %s\n' "$*" >&2; exit 2; }

[ $# -ge 2 ] || die "usage: campaign-merge.sbatch OUT_DIR N [--no-plots]"
out=$1
n=$2
shift 2
case "$n" in '' | *[!0-9]* | 0) die "N must be a positive shard count, got '$n'" ;; esac
for a in "$@"; do
  [ "$a" = --no-plots ] || die "unexpected argument '$a' (only --no-plots)"
done
sim=${PECMAN_SIM:-pecman-sim}

dirs=()
ref_settings=
for ((i = 0; i < n; i++)); do
  d="$out/shard-$i"
  [ -f "$d/trials.csv" ] || die "$d/trials.csv is missing (did shard $i/$n run?)"
  s=$(cat "$d/campaign.settings" 2>/dev/null) || die "$d/campaign.settings is missing"
  if [ $i -eq 0 ]; then
    ref_settings=$s
  elif [ "$s" != "$ref_settings" ]; then
    die "$d was made with '$s', shard-0 with '$ref_settings': these shards do not belong together"
  fi
  dirs+=("$d")
done
# A shard directory beyond N would mean the array was resubmitted with
# fewer tasks over an old output: its trials would be merged in unnoticed.
if [ -e "$out/shard-$n" ]; then
  die "$out/shard-$n exists but this campaign has $n shards: use a fresh OUT_DIR"
fi

exec "$sim" campaign-merge --out "$out" "$@" "${dirs[@]}"
