#!/bin/sh
# The onboard SocketCAN driver's own check (onboard/drivers/can/cantest.cpp),
# cross-compiled: frames of both CAN profiles through openCanBus between two
# endpoints, no echo to the sender, and (root, which the guest is) the
# interface-down path (send reports the bus down, then the link comes back).
# hil-binaries: pecman-cantest
pecman-cantest "$HIL_IFACE" --down-test
