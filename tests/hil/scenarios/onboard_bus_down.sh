#!/bin/sh
# CAN bus down: while pecman-onboard (aarch64) drives, `ip link set vcan0
# down` for 0.5 s, then up. Writes fail with ENETDOWN; the first frames
# after the link is back must already command zero velocity (EStop assert
# first), /robot1/estop_state reports BUS_DOWN, the e-stop stays latched and
# /robot1/estop false resets it. candump runs with -D (survives the down).
# hil-binaries: pecman-onboard pecman-motor-sim pecman-onboard-probe
# hil-artifacts: onboard.log motor_sim.log probe-bus-down.log candump.log
# hil-files: tests/hil/scenarios/onboard_common.inc
. "$HIL_ROOT/hil-lib.sh"
. "$HIL_ROOT/files/onboard_common.inc"
onboard_bus_up pecman
onboard_start
probe_run bus-down bus-down --trigger-cmd "ip link set $HIL_IFACE down" \
  --recover-cmd "ip link set $HIL_IFACE up" || hil_fail "bus down"
onboard_down
grep -h '^HIL-METRIC' probe-bus-down.log
grep -q 'CAN bus down' onboard.log || hil_fail "onboard.log does not mention the bus-down e-stop"
echo "onboard_bus_down: zero velocity after the link came back, latched, reset"
