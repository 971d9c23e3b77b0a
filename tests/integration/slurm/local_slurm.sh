# shellcheck shell=bash
# A throw-away single-node Slurm cluster in a temporary directory (sourced by
# slurm_campaign_test.sh; bash). Needs root and Debian's slurm-wlm + munge.
#
#   source local_slurm.sh
#   slurm_start DIR      # munged, slurmctld, slurmd; exports SLURM_CONF
#   ...                  # sbatch/squeue/scontrol now talk to this cluster
#   slurm_stop           # always call it (trap): cancels jobs, ends daemons
#
# Everything lives in DIR: munge key and socket, slurm.conf, state, spool, logs.
# The daemons run in the foreground (-F/-D) as children of this shell, so their
# pids are known and only they are ended. Ports are a free pair picked at
# random in 20000-29999 (Slurm's defaults are 6817/6818), the cluster name is
# unique, so a real Slurm or a second copy of this on the machine is untouched.
# Plugins are the ones that need neither systemd nor cgroups, which a
# container often lacks: proctrack/linuxproc, task/none, jobacct_gather/none,
# no accounting database (so no sacct: jobs are followed with scontrol, and
# MinJobAge keeps finished ones visible).

SLURM_TEST_DIR=''
SLURM_TEST_PIDS=()
SLURM_TEST_GUARD=''  # pid of the watchdog that cleans up after a killed shell

slurm_fail() { printf 'local_slurm: FAILED: %s\n' "$*" >&2; return 1; }

# port_free PORT: nothing listens on 127.0.0.1:PORT.
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

slurm_start() {
  local dir=$1 p tries=0 cpus
  [ "$(id -u)" -eq 0 ] || { slurm_fail "needs root (slurmd starts job steps as the submitting user)"; return 1; }
  local tool
  for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol sinfo scancel; do
    command -v "$tool" >/dev/null || { slurm_fail "$tool not found: apt-get install slurm-wlm munge (./tools/pecman setup does it)"; return 1; }
  done
  SLURM_TEST_DIR=$dir
  mkdir -p "$dir"/{munge,run,state,spool,log}
  # munged refuses a socket directory that others cannot traverse (DIR's
  # parents too: a mktemp -d parent needs chmod 755), and a key that others
  # can read.
  chmod 755 "$dir" "$dir/run"
  chmod 700 "$dir/munge"
  mungekey --create --keyfile="$dir/munge/munge.key" 2>/dev/null || { slurm_fail "mungekey failed"; return 1; }
  chmod 600 "$dir/munge/munge.key"
  munged -F --key-file="$dir/munge/munge.key" --socket="$dir/run/munge.socket" \
    --pid-file="$dir/run/munged.pid" --seed-file="$dir/munge/seed" \
    --log-file="$dir/log/munged.log" >"$dir/log/munged.out" 2>&1 &
  SLURM_TEST_PIDS+=($!)
  while [ ! -S "$dir/run/munge.socket" ]; do
    tries=$((tries + 1))
    if [ $tries -gt 100 ] || ! kill -0 "${SLURM_TEST_PIDS[0]}" 2>/dev/null; then
      cat "$dir/log/munged.out" >&2
      slurm_fail "munged did not create its socket (see its log above)"
      return 1
    fi
    sleep 0.1
  done

  while :; do
    p=$((20000 + RANDOM % 9999))
    port_free "$p" && port_free $((p + 1)) && break
  done
  cpus=$(nproc 2>/dev/null || echo 2)
  cat >"$dir/slurm.conf" <<EOF
ClusterName=pecman$$
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$p
SlurmdPort=$((p + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/run/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SwitchType=switch/none
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
MinJobAge=3600
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -D -f "$SLURM_CONF" >"$dir/log/slurmctld.out" 2>&1 &
  SLURM_TEST_PIDS+=($!)
  slurmd -D -f "$SLURM_CONF" -N localhost >"$dir/log/slurmd.out" 2>&1 &
  SLURM_TEST_PIDS+=($!)
  tries=0
  while [ "$(sinfo -h -n localhost -o %t 2>/dev/null)" != idle ]; do
    tries=$((tries + 1))
    if [ $tries -gt 60 ]; then
      tail -n 20 "$dir"/log/slurmctld.log "$dir"/log/slurmd.log "$dir"/log/*.out >&2 2>/dev/null
      sinfo -N -l >&2 2>&1 || true
      slurm_fail "the node did not become idle within 30 s (logs in $dir/log)"
      return 1
    fi
    sleep 0.5
  done
  # If this shell dies without running its trap (SIGKILL, e.g. a ctest
  # timeout), a guard ends the cluster: it polls this shell's pid.
  (
    while kill -0 $$ 2>/dev/null; do sleep 1; done
    SLURM_TEST_GUARD=''
    slurm_stop ) >/dev/null 2>&1 &
  SLURM_TEST_GUARD=$!
  printf 'local_slurm: cluster pecman%s up: ports %s/%s, %s CPUs, logs in %s/log\n' "$$" "$p" $((p + 1)) "$cpus" "$dir" >&2
}

# slurm_job_state ID: the JobState of job ID (for an array: one line per task).
slurm_job_state() {
  scontrol -o show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2
}

# slurm_wait ID TIMEOUT_S: wait until every task of job ID has ended; succeed
# only if all are COMPLETED. Prints the final states.
slurm_wait() {
  local id=$1 limit=$2 start=$SECONDS states
  while :; do
    states=$(slurm_job_state "$id" | sort -u | tr '\n' ' ')
    case "$states" in
      '' ) slurm_fail "job $id is unknown to slurmctld"; return 1 ;;
      *PENDING* | *RUNNING* | *CONFIGURING* | *COMPLETING* | *REQUEUED* | *SUSPENDED*) ;;
      'COMPLETED ') return 0 ;;
      *) echo "local_slurm: job $id ended: $states" >&2; return 1 ;;
    esac
    if [ $((SECONDS - start)) -ge "$limit" ]; then
      echo "local_slurm: job $id still '$states' after $limit s" >&2
      return 1
    fi
    sleep 1
  done
}

# slurm_stop: cancel every job, end the daemons this shell started, and any
# process still running from DIR (job steps). Safe to call twice.
slurm_stop() {
  [ -n "$SLURM_TEST_DIR" ] || return 0
  local dir=$SLURM_TEST_DIR pid i
  if [ -n "$SLURM_TEST_GUARD" ]; then
    kill "$SLURM_TEST_GUARD" 2>/dev/null || true
    wait "$SLURM_TEST_GUARD" 2>/dev/null || true
    SLURM_TEST_GUARD=''
  fi
  if [ -n "${SLURM_CONF:-}" ] && [ ${#SLURM_TEST_PIDS[@]} -ge 3 ]; then
    scancel --quiet --full --user=root 2>/dev/null || true
    for ((i = 0; i < 20; i++)); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  # Daemons in reverse start order: slurmd, slurmctld, munged.
  for ((i = ${#SLURM_TEST_PIDS[@]} - 1; i >= 0; i--)); do
    kill "${SLURM_TEST_PIDS[$i]}" 2>/dev/null || true
  done
  for pid in "${SLURM_TEST_PIDS[@]}"; do
    for ((i = 0; i < 50; i++)); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  # Left-over job processes (slurmstepd, pecman-sim) name the unique DIR.
  for pid in $(pgrep -f -- "$dir/" || true); do
    if [ "$pid" != $$ ]; then kill -KILL "$pid" 2>/dev/null || true; fi
  done
  SLURM_TEST_PIDS=()
  SLURM_TEST_DIR=''
}
