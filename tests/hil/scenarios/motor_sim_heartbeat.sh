#!/bin/sh
# pecman-motor-sim (cross-compiled) on the vcan bus, no commands sent: it must
# keep publishing heartbeats (default every 0.1 s) and encoder feedback
# (every 0.01 s); pecman-canutil decodes 200 frames (about 1 s of traffic).
# Also an example of a scenario running project binaries.
# hil-binaries: pecman-motor-sim pecman-canutil
# hil-artifacts: motor_sim.log frames.log
. "$HIL_ROOT/hil-lib.sh"
pecman-motor-sim --bus "socketcan:$HIL_IFACE" --duration 4 > motor_sim.log 2>&1 &
sim=$!
pecman-canutil dump --bus "socketcan:$HIL_IFACE" --count 200 --timeout 5 --profile pecman \
  > frames.log || hil_fail "fewer than 200 frames from pecman-motor-sim within 5 s"
wait "$sim" || hil_fail "pecman-motor-sim exited with an error: $(cat motor_sim.log)"
hb=$(grep -c ' Heartbeat$' frames.log)
enc=$(grep -c ' Encoder$' frames.log)
echo "motor_sim_heartbeat: 200 frames: $hb heartbeats, $enc encoder frames"
[ "$hb" -ge 3 ] || hil_fail "only $hb heartbeats in 200 frames (want >= 3)"
[ "$enc" -ge 50 ] || hil_fail "only $enc encoder frames in 200 frames (want >= 50)"
