#!/bin/sh
# Two processes, one CAN_RAW socket each, 1000 request/reply round trips on
# the vcan interface: every reply is checked; the round-trip times are printed
# as HIL-METRIC lines (TCG timings: pessimistic, never asserted).
# hil-binaries: pecman-hil-vcan
pecman-hil-vcan --iface "$HIL_IFACE" --count 1000 --timeout-ms 5000
