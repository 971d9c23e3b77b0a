#!/bin/sh
# can-utils round trip: cangen sends 20 frames with incrementing payloads on
# the vcan interface, candump (started first) must receive exactly those.
# hil-binaries:
# hil-artifacts: can_utils.log
. "$HIL_ROOT/hil-lib.sh"
n=20
candump -n "$n" -T 10000 -L "$HIL_IFACE" > can_utils.log &
dump=$!
hil_wait_rx "$HIL_IFACE" 1 || hil_fail "candump did not start listening"
cangen -n "$n" -g 2 -I 123 -L 8 -D i "$HIL_IFACE" || hil_fail "cangen failed"
wait "$dump" || hil_fail "candump: fewer than $n frames within 10 s"
hil_frames can_utils.log > got.txt
i=0
: > want.txt
while [ $i -lt $n ]; do
  printf '%s 123#%02X00000000000000\n' "$HIL_IFACE" "$i" >> want.txt
  i=$((i + 1))
done
diff want.txt got.txt || hil_fail "received frames differ from the sent ones (want.txt vs got.txt)"
echo "can_utils: $n frames sent by cangen, received by candump, payloads match"
