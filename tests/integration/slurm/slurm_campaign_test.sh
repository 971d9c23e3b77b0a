#!/usr/bin/env bash
# Integration test (ctest label integration): the campaign as a Slurm job
# array on a single-node Slurm started here, and the same shards without
# Slurm (tools/slurm/local-shards.sh), each equal to a one-process run.
#
#   slurm_campaign_test.sh PECMAN_SIM REPO_ROOT
#
# Checks, for tools/slurm/submit.sh and local-shards.sh (GNU parallel and
# plain shell): the merged trials.csv rows (sorted) and summary.json (less
# command/machine/wall_clock_s/wall_clock_total_s/runs/jobs) equal those of `pecman-sim campaign` run
# directly; every shard ran some trials and the shards add up; the array tasks
# really ran under Slurm. Also that a requeued task resumes, and that a
# failing array cancels its merge job instead of leaving it pending. Never
# skips: anything missing (root, slurm, munge, parallel) fails with the reason.
# Set PECMAN_KEEP_TMP=1 to keep the temporary directory (it is kept anyway
# when the test fails).
set -uo pipefail

sim=${1:?usage: slurm_campaign_test.sh PECMAN_SIM REPO_ROOT}
repo=${2:?usage: slurm_campaign_test.sh PECMAN_SIM REPO_ROOT}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=tests/integration/slurm/local_slurm.sh
source "$here/local_slurm.sh"

# An outer Slurm job (ctest inside sbatch) must not leak into this cluster.
for v in $(compgen -e | grep '^SLURM_' || true); do unset "$v"; done

# The campaign under test: 1 scenario x 2 seeds x 2 strategies x 2 modes = 8
# trials in 3 shards (3, 3 and 2 trials).
campaign=(--scenarios office --trials 2 --no-timing --no-plots)
expected_trials=8
shards=3
wait_s=150

tmp=$(mktemp -d /tmp/pecman-slurm-test.XXXXXX)
chmod 755 "$tmp"  # munged's socket directory below must be traversable
failures=0
fail() { printf 'slurm_campaign_test: FAIL: %s\n' "$*" >&2; failures=$((failures + 1)); }
cleanup() {
  slurm_stop
  if [ "$failures" -eq 0 ] && [ -z "${PECMAN_KEEP_TMP:-}" ]; then
    rm -rf "$tmp"
  else
    echo "slurm_campaign_test: kept $tmp" >&2
  fi
}
trap cleanup EXIT
trap 'fail "interrupted"; exit 1' INT TERM

# rows DIR: trials.csv's header, then its rows sorted.
rows() { head -n 1 "$1/trials.csv"; tail -n +2 "$1/trials.csv" | LC_ALL=C sort; }
# summary DIR: summary.json without what describes the run, not the trials.
summary() { grep -v -e '"command"' -e '"machine"' -e '"wall_clock_s"' -e '"wall_clock_total_s"' -e '"runs"' -e '"jobs"' "$1/summary.json"; }
count_rows() { echo $(($(wc -l <"$1/trials.csv") - 1)); }

# same_as_reference NAME DIR: DIR's merged results equal the reference run's,
# and its shards split the trials between them.
same_as_reference() {
  local name=$1 dir=$2 i n total=0
  if [ ! -f "$dir/trials.csv" ] || [ ! -f "$dir/summary.json" ]; then
    fail "$name: no merged trials.csv/summary.json in $dir"
    return
  fi
  if ! diff <(rows "$ref") <(rows "$dir") >"$tmp/$name.csv.diff"; then
    fail "$name: merged trials.csv differs from the one-process run (diff: $tmp/$name.csv.diff)"
  fi
  if ! diff <(summary "$ref") <(summary "$dir") >"$tmp/$name.summary.diff"; then
    fail "$name: merged summary.json differs from the one-process run (diff: $tmp/$name.summary.diff)"
  fi
  for ((i = 0; i < shards; i++)); do
    n=$(count_rows "$dir/shard-$i" 2>/dev/null || echo 0)
    [ "$n" -gt 0 ] || fail "$name: shard $i ran no trial"
    total=$((total + n))
  done
  [ "$total" -eq "$expected_trials" ] || fail "$name: the shards ran $total trials, expected $expected_trials"
  [ "$(count_rows "$dir")" -eq "$expected_trials" ] || fail "$name: merged table has $(count_rows "$dir") rows, expected $expected_trials"
  echo "slurm_campaign_test: $name: $total trials in $shards shards, merged results equal the one-process run" >&2
}

show_logs() {
  local f
  for f in "$1"/logs/*; do
    [ -f "$f" ] && { echo "--- $f" >&2; tail -n 15 "$f" >&2; }
  done
  squeue >&2 2>/dev/null || true
  tail -n 15 "$SLURM_TEST_DIR/log/slurmctld.log" "$SLURM_TEST_DIR/log/slurmd.log" >&2 2>/dev/null || true
}

start=$SECONDS
[ -x "$sim" ] || { fail "pecman-sim not executable: $sim"; exit 1; }
command -v parallel >/dev/null || { fail "GNU parallel not found: apt-get install parallel (./tools/pecman setup does it)"; exit 1; }

# 1. The reference: one process, all trials.
ref="$tmp/reference"
if ! "$sim" campaign "${campaign[@]}" --jobs 2 --out "$ref" >"$tmp/reference.log" 2>&1; then
  cat "$tmp/reference.log" >&2
  fail "the one-process reference campaign failed"
  exit 1
fi
[ "$(count_rows "$ref")" -eq "$expected_trials" ] || { fail "reference has $(count_rows "$ref") rows, expected $expected_trials"; exit 1; }
echo "slurm_campaign_test: reference run done ($((SECONDS - start)) s)" >&2

# 2. Slurm: the array and the dependent merge through submit.sh.
if ! slurm_start "$tmp/slurm"; then
  fail "could not start a single-node Slurm here (see above)"
  exit 1
fi
sl="$tmp/on-slurm"
if ! ids=$(bash "$repo/tools/slurm/submit.sh" --out "$sl" --tasks "$shards" --cpus 1 --sim "$sim" \
  --no-plots -- "${campaign[@]}"); then
  fail "submit.sh failed"
  exit 1
fi
read -r array_id merge_id <<<"$ids"
echo "slurm_campaign_test: submitted array $array_id, merge $merge_id" >&2
if ! slurm_wait "$merge_id" "$wait_s"; then
  fail "the merge job $merge_id did not complete (array: $(slurm_job_state "$array_id" | sort | uniq -c | tr '\n' ' '))"
  show_logs "$sl"
  exit 1
fi
[ "$(slurm_job_state "$array_id" | grep -c COMPLETED)" -eq "$shards" ] || fail "not all $shards array tasks COMPLETED"
for ((i = 0; i < shards; i++)); do
  grep -q "job ${array_id}_$i on " "$sl/logs/shard-$i.log" 2>/dev/null \
    || fail "shard $i's log does not show array task ${array_id}_$i"
done
same_as_reference slurm "$sl"

# 2b. A requeued task resumes: drop shard 1's last row (as if the task had
#     been stopped there), requeue the task, and it runs only that trial.
task1="${array_id}_1"
rows "$sl/shard-1" >"$tmp/shard-1.before"
n1=$(count_rows "$sl/shard-1")
head -n -1 "$sl/shard-1/trials.csv" >"$tmp/shard-1.cut" && mv "$tmp/shard-1.cut" "$sl/shard-1/trials.csv"
# Slurm holds a requeued job back (Reason=BeginTime; over 100 s here): start it now.
if scontrol requeue "$task1" && scontrol update JobId="$task1" StartTime=now && slurm_wait "$task1" 60; then
  grep -q "resuming, $((n1 - 1)) of $n1 trials already done" "$sl/logs/shard-1.log" \
    || fail "requeued task $task1 did not resume (log: $sl/logs/shard-1.log)"
  rows "$sl/shard-1" | diff "$tmp/shard-1.before" - >/dev/null \
    || fail "requeued task $task1: shard 1's rows differ from its first run"
else
  fail "requeueing $task1 failed"
  show_logs "$sl"
fi
echo "slurm_campaign_test: Slurm part done ($((SECONDS - start)) s)" >&2

# 3. A failing array (a bad campaign option): its merge is cancelled, not
#    left pending forever, and submit.sh's caller can tell.
if ids=$(bash "$repo/tools/slurm/submit.sh" --out "$tmp/bad" --tasks 2 --cpus 1 --sim "$sim" \
  --no-plots -- --scenarios no-such-scenario --trials 1 2>"$tmp/bad-submit.log"); then
  read -r bad_array bad_merge <<<"$ids"
  if slurm_wait "$bad_merge" 60; then
    fail "the merge after a failing array ran anyway"
  fi
  state=$(slurm_job_state "$bad_merge")
  [ "$state" = CANCELLED ] || fail "merge after a failing array: state '$state', expected CANCELLED"
  [ "$(slurm_job_state "$bad_array" | grep -c FAILED)" -eq 2 ] || fail "the bad array's tasks did not all FAIL"
  grep -q "unknown scenario" "$tmp/bad/logs/shard-0.log" || fail "the bad shard's log does not name the bad option"
else
  fail "submit.sh of the bad campaign failed at submission: $(cat "$tmp/bad-submit.log")"
fi
slurm_stop

# 4. Without Slurm: the same shards with GNU parallel, then with the shell.
for runner in parallel shell; do
  d="$tmp/local-$runner"
  if ! bash "$repo/tools/slurm/local-shards.sh" --out "$d" --shards "$shards" --parallel 2 \
    --runner "$runner" --sim "$sim" --no-plots -- "${campaign[@]}" 2>"$tmp/local-$runner.log"; then
    cat "$tmp/local-$runner.log" >&2
    show_logs "$d"
    fail "local-shards.sh --runner $runner failed"
    continue
  fi
  same_as_reference "local-$runner" "$d"
done

echo "slurm_campaign_test: $((SECONDS - start)) s" >&2
if [ "$failures" -ne 0 ]; then
  echo "slurm_campaign_test: $failures check(s) failed" >&2
  exit 1
fi
echo "slurm_campaign_test: all checks passed" >&2
