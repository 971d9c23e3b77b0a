# shellcheck shell=sh
# Helpers of the onboard_* HIL scenarios (POSIX sh, busybox). Sourced after
# hil-lib.sh; listed in each scenario's "# hil-files:" line. The scenario
# runs in $HIL_OUT; the real processes are the cross-compiled
# pecman-onboard, pecman-motor-sim and pecman-onboard-probe (the test
# driver: DDS on the guest's loopback, CAN on vcan0).

# onboard_config PROFILE: the onboard YAML for vcan0 on stdout. The
# timeouts are relaxed (central 0.5 s instead of 0.15 s, pose 1 s, motor
# 0.6 s): under TCG the probe itself, which plays central and SLAM, misses
# 150 ms publishing deadlines now and then. The checks measure against the
# configured values, so the e-stop logic is tested all the same.
onboard_config() {
  cat <<YAML
robot:
  name: robot1
supervisor:
  central_timeout: ${HIL_CENTRAL_TIMEOUT:-0.5}
  pose_timeout: 1.0
  motor_timeout: 0.6
can:
  bus: socketcan:$HIL_IFACE
  profile: $1
threads:
  realtime: auto
YAML
}

# onboard_bus_up PROFILE: candump -l (kept as candump.log) and the motor
# simulator; returns when both listen on the bus.
onboard_bus_up() {
  onboard_config "$1" > onboard.yaml
  mkdir -p rec
  (cd rec && exec candump -D -l "$HIL_IFACE") & dump=$!
  pecman-motor-sim --bus "socketcan:$HIL_IFACE" --profile "$1" > motor_sim.log 2>&1 & sim=$!
  hil_wait_rx "$HIL_IFACE" 2 || hil_fail "candump/pecman-motor-sim did not start listening"
}

onboard_start() {
  pecman-onboard --config onboard.yaml > onboard.log 2>&1 & onboard=$!
}

# wait_gone PID SECONDS: 0 once PID has exited, 1 after SECONDS.
wait_gone() {
  _i=0
  while kill -0 "$1" 2>/dev/null; do
    _i=$((_i + 1))
    [ "$_i" -le $(($2 * 20)) ] || return 1
    sleep 0.05
  done
}

# probe_run NAME SCENARIO [ARGS...]: pecman-onboard-probe, output in probe-NAME.log.
probe_run() {
  _name=$1
  shift
  pecman-onboard-probe --config onboard.yaml --slack "${PROBE_SLACK:-0.3}" --start-timeout 90 \
    --scenario "$@" > "probe-$_name.log" 2>&1
  _rc=$?
  cat "probe-$_name.log"
  return $_rc
}

# onboard_down: SIGTERM pecman-onboard (must exit 0 within 5 s), stop the
# simulator and candump, keep candump.log, print the onboard's own stats as
# HIL-METRIC lines.
onboard_down() {
  _t0=$(cut -d' ' -f1 /proc/uptime)
  kill -TERM "$onboard" 2>/dev/null
  wait_gone "$onboard" 5 || { kill -9 "$onboard"; hil_fail "pecman-onboard did not exit within 5 s of SIGTERM"; }
  wait "$onboard"
  _rc=$?
  _t1=$(cut -d' ' -f1 /proc/uptime)
  echo "HIL-METRIC onboard_shutdown_s=$(awk -v a="$_t0" -v b="$_t1" 'BEGIN {printf "%.2f", b - a}')"
  [ "$_rc" -eq 0 ] || hil_fail "pecman-onboard exited with $_rc: $(tail -5 onboard.log)"
  kill -TERM "$sim" 2>/dev/null; wait "$sim" 2>/dev/null
  kill -TERM "$dump" 2>/dev/null; wait "$dump" 2>/dev/null
  set -- rec/candump-*.log
  [ -f "$1" ] && mv "$1" candump.log
  sed -n 's/.*stats \([a-z_]*\) n=\([0-9]*\) p50=\([0-9]*\)us p99=\([0-9]*\)us max=\([0-9]*\)us.*/HIL-METRIC onboard_\1_p50_us=\3\
HIL-METRIC onboard_\1_p99_us=\4\
HIL-METRIC onboard_\1_max_us=\5/p' onboard.log
  # RSS of the onboard was sampled while it ran (onboard_rss).
  [ -n "${rss_kb:-}" ] && echo "HIL-METRIC onboard_rss_kb=$rss_kb"
  return 0
}

# onboard_rss: VmRSS of pecman-onboard now [kB] into $rss_kb.
onboard_rss() {
  rss_kb=$(awk '/^VmRSS:/ {print $2}' "/proc/$onboard/status" 2>/dev/null)
}
