#!/bin/sh
# Every e-stop source of pecman-onboard (aarch64) on vcan0, one after the
# other on one running onboard: central heartbeat lost, plan stale, pose
# stale, motor-controller heartbeat gap and loss (pecman-motor-sim
# SIGSTOPped), external /robot1/estop, scan points in the stop zone. For
# each: zero-velocity frames by the source's deadline (+ slack, TCG is
# slow). The latching sources (central lost beyond central_grace, pose,
# motor silent beyond motor_grace, external) stay latched after the source
# recovers (/robot1/estop_state keeps the reason) and /robot1/estop false
# resets them; a stale plan, a motor gap shorter than motor_grace and the
# stop zone are non-latching stops that end by themselves (docs/ONBOARD.md
# "Stop zone", "Link loss"). Then 20 external e-stop cycles measure trigger ->
# zero-velocity frame latency (reported only).
# hil-binaries: pecman-onboard pecman-motor-sim pecman-onboard-probe
# hil-artifacts: onboard.log motor_sim.log probe-*.log candump.log
# hil-files: tests/hil/scenarios/onboard_common.inc
. "$HIL_ROOT/hil-lib.sh"
. "$HIL_ROOT/files/onboard_common.inc"
onboard_bus_up pecman
onboard_start
fails=""
for s in central-lost plan-stale pose-stale pose-gap external scan-zone; do
  probe_run "$s" "$s" || fails="$fails $s"
done
probe_run motor-gap motor-gap --motor-pid "$sim" || fails="$fails motor-gap"
probe_run motor-lost motor-lost --motor-pid "$sim" || fails="$fails motor-lost"
onboard_rss
probe_run latency latency --repeat 20 || fails="$fails latency"
onboard_down
grep -h '^HIL-METRIC' probe-*.log
[ -z "$fails" ] || hil_fail "e-stop scenarios failed:$fails"
echo "onboard_estop: every source stopped the robot; latching ones stayed latched and reset, the stops (plan, pose gap, motor gap, zone) released by themselves"
