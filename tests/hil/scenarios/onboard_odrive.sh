#!/bin/sh
# ODrive CANSimple profile: pecman-onboard (aarch64) against pecman-motor-sim
# --profile odrive on vcan0. The probe listens before the onboard starts and
# checks, per axis, Set_Controller_Mode(VELOCITY, PASSTHROUGH) before
# Set_Axis_State(CLOSED_LOOP_CONTROL), no velocity set-point in an earlier
# tick, heartbeats reporting closed loop, then forward Set_Input_Vel while
# driving; then a lost central heartbeat gives Set_Input_Vel(0) + Estop per
# axis, latched, and the reset (Clear_Errors, re-arm) drives again.
# hil-binaries: pecman-onboard pecman-motor-sim pecman-onboard-probe
# hil-artifacts: onboard.log motor_sim.log probe-odrive-startup.log probe-odrive-central-lost.log candump.log
# hil-files: tests/hil/scenarios/onboard_common.inc
. "$HIL_ROOT/hil-lib.sh"
. "$HIL_ROOT/files/onboard_common.inc"
onboard_bus_up odrive
probe_run odrive-startup odrive-startup & probe=$!
hil_wait_rx "$HIL_IFACE" 3 || hil_fail "the probe did not start listening"
onboard_start
wait "$probe" || hil_fail "ODrive start-up sequence"
probe_run odrive-central-lost central-lost || hil_fail "ODrive e-stop"
onboard_down
grep -h '^HIL-METRIC' probe-odrive-*.log
echo "onboard_odrive: CANSimple start-up, driving, e-stop and reset checked"
