#!/bin/sh
# pecman-onboard (aarch64, native CAN profile) follows a straight and then a
# curved plan on vcan0: pecman-onboard-probe publishes plan/poses/central
# heartbeats over the guest's loopback DDS, integrates the pose from
# pecman-motor-sim's wheel feedback and checks the commanded wheel
# velocities (forward and equal; right faster on a left arc, at the arc's
# curvature). The candump -l log is kept and a slice of it is replayed with
# canplayer and must come back identical.
# hil-binaries: pecman-onboard pecman-motor-sim pecman-onboard-probe
# hil-artifacts: onboard.log motor_sim.log probe-straight.log probe-curve.log candump.log replay.log
# hil-files: tests/hil/scenarios/onboard_common.inc
. "$HIL_ROOT/hil-lib.sh"
. "$HIL_ROOT/files/onboard_common.inc"
onboard_bus_up pecman
onboard_start
probe_run straight drive-straight || hil_fail "straight plan"
onboard_rss
probe_run curve drive-curve || hil_fail "curved plan"
onboard_down
grep -h '^HIL-METRIC' probe-straight.log probe-curve.log
[ -s candump.log ] || hil_fail "candump -l wrote no log"
# Replay 300 recorded frames with canplayer (original timing) and record them again.
head -n 300 candump.log > replay-in.log
candump -n 300 -T 10000 -L "$HIL_IFACE" > replay.log & rdump=$!
hil_wait_rx "$HIL_IFACE" 1 || hil_fail "candump (replay) did not start"
canplayer -I replay-in.log || hil_fail "canplayer failed"
wait "$rdump" || hil_fail "replay: fewer than 300 frames came back"
hil_frames replay-in.log > recorded.txt
hil_frames replay.log > replayed.txt
diff recorded.txt replayed.txt > /dev/null || hil_fail "replayed frames differ from the recording"
echo "onboard_drive: straight and curved plans followed; $(wc -l < candump.log) frames logged, 300 replayed identically"
