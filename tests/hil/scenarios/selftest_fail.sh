#!/bin/sh
# Harness self-test (ctest expects exit code 7): a frame is sent and
# received, then the scenario reports a failure; hil.sh must pass the exact
# exit code through the guest's RESULT line.
# hil-binaries:
. "$HIL_ROOT/hil-lib.sh"
candump -n 1 -T 5000 -L "$HIL_IFACE" > one.log &
dump=$!
hil_wait_rx "$HIL_IFACE" 1 || hil_fail "candump did not start"
cansend "$HIL_IFACE" 7FF#07 || hil_fail "cansend failed"
wait "$dump" || hil_fail "frame not received"
[ "$(hil_frames one.log)" = "$HIL_IFACE 7FF#07" ] || hil_fail "wrong frame: $(cat one.log)"
exit 7
