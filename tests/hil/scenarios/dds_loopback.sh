#!/bin/sh
# Cyclone DDS on the guest's loopback: three processes, each must discover
# the other two through the loopback-only config (CYCLONEDDS_URI, multicast
# off). Discovery times are printed as HIL-METRIC lines.
# hil-binaries: pecman-hil-dds
. "$HIL_ROOT/hil-lib.sh"
[ -n "${CYCLONEDDS_URI:-}" ] || hil_fail "no loopback DDS config (config/dds/cyclonedds-loopback.xml)"
pecman-hil-dds --peers 2 --linger-ms 2000 > a.log 2>&1 & a=$!
pecman-hil-dds --peers 2 --linger-ms 2000 > b.log 2>&1 & b=$!
pecman-hil-dds --peers 2 --linger-ms 2000 > c.log 2>&1 & c=$!
rc=0
wait "$a" || rc=1; wait "$b" || rc=1; wait "$c" || rc=1
cat a.log b.log c.log
[ "$rc" -eq 0 ] || hil_fail "a DDS participant did not discover both peers"
