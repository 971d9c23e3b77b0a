#!/bin/sh
# Record mixed traffic with `candump -l` (standard and extended ids, random
# lengths), keep the log as an artifact, replay it with canplayer and check
# that the replayed frames equal the recorded ones, in order.
# hil-binaries:
# hil-artifacts: candump.log replay.log
. "$HIL_ROOT/hil-lib.sh"
n_std=30
n_ext=20
n=$((n_std + n_ext))
mkdir -p rec && cd rec || exit 1
candump -l -n "$n" -T 10000 "$HIL_IFACE" &
dump=$!
hil_wait_rx "$HIL_IFACE" 1 || hil_fail "candump -l did not start listening"
cangen -n "$n_std" -g 1 -I r -L r -D r "$HIL_IFACE" || hil_fail "cangen (standard ids) failed"
cangen -n "$n_ext" -g 1 -e -I r -L r -D r "$HIL_IFACE" || hil_fail "cangen (extended ids) failed"
wait "$dump" || hil_fail "candump -l: fewer than $n frames"
cd .. || exit 1
set -- rec/candump-*.log
[ -f "$1" ] || hil_fail "candump -l wrote no log file"
mv "$1" candump.log
[ "$(hil_frames candump.log | wc -l)" -eq "$n" ] || hil_fail "candump.log does not hold $n frames"

candump -n "$n" -T 10000 -L "$HIL_IFACE" > replay.log &
dump=$!
hil_wait_rx "$HIL_IFACE" 1 || hil_fail "candump (replay) did not start listening"
canplayer -I candump.log || hil_fail "canplayer failed"
wait "$dump" || hil_fail "replay: fewer than $n frames received"
hil_frames candump.log > recorded.txt
hil_frames replay.log > replayed.txt
diff recorded.txt replayed.txt || hil_fail "replayed frames differ from the recorded ones"
echo "candump_replay: $n frames recorded (candump.log), replayed with canplayer, identical"
