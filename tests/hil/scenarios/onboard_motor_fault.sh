#!/bin/sh
# Motor controller in fault: while pecman-onboard (aarch64) drives on vcan0,
# pecman-motor-sim gets SIGUSR1 and reports an overcurrent fault in its
# heartbeat. Zero-velocity frames by two control periods after the trigger
# (+ slack), /robot1/estop_state reports MOTOR_FAULT, the e-stop stays
# latched, and /robot1/estop false resets it: the reset's ClearFaults
# command clears the controller's fault and the robot drives again.
# (A silent controller is onboard_estop's motor-lost case.)
# hil-binaries: pecman-onboard pecman-motor-sim pecman-onboard-probe
# hil-artifacts: onboard.log motor_sim.log probe-motor-fault.log candump.log
# hil-files: tests/hil/scenarios/onboard_common.inc
. "$HIL_ROOT/hil-lib.sh"
. "$HIL_ROOT/files/onboard_common.inc"
onboard_bus_up pecman
onboard_start
probe_run motor-fault motor-fault --trigger-cmd "kill -USR1 $sim" || hil_fail "motor fault e-stop"
onboard_down
grep -h '^HIL-METRIC' probe-motor-fault.log
grep -q 'fault injected: ' motor_sim.log || hil_fail "motor_sim.log: the fault was never injected"
grep -q 'faults cleared' motor_sim.log || hil_fail "motor_sim.log: the reset did not clear the controller's fault"
grep -q 'motor controller fault' onboard.log || hil_fail "onboard.log does not report the motor controller fault"
echo "onboard_motor_fault: zero velocity, MOTOR_FAULT reported, latched, cleared by the reset"
