# shellcheck shell=sh
# Helpers for HIL scenarios (POSIX sh, busybox compatible). A scenario uses
# them with:  . "$HIL_ROOT/hil-lib.sh"

# hil_fail MSG...: print "FAIL: MSG" on stderr and exit 1.
hil_fail() { echo "FAIL: $*" >&2; exit 1; }

# hil_rx_count IFACE: how many CAN_RAW receive filters are registered on
# IFACE (one per socket without filters, one per filter otherwise), from
# /proc/net/can/rcvlist_* of this network namespace.
hil_rx_count() {
  cat /proc/net/can/rcvlist_all /proc/net/can/rcvlist_fil /proc/net/can/rcvlist_sff \
      /proc/net/can/rcvlist_eff /proc/net/can/rcvlist_inv 2>/dev/null |
    awk -v i="$1" '$1 == i && $NF == "raw" {n++} END {print n + 0}'
}

# hil_wait_rx IFACE N [TIMEOUT_S]: wait until at least N receivers listen on
# IFACE (so a sender started next cannot be faster than the receiver).
# Returns 1 after TIMEOUT_S seconds (default 10).
hil_wait_rx() {
  _n=0
  while [ "$(hil_rx_count "$1")" -lt "$2" ]; do
    _n=$((_n + 1))
    [ "$_n" -le $((${3:-10} * 20)) ] || return 1
    sleep 0.05
  done
}

# hil_frames FILE: the "iface id#data" part of candump -L / -l lines (no
# timestamps), one per line.
hil_frames() { sed -n 's/^([0-9.]*) \([^ ]* [^ ]*\).*$/\1/p' "$1"; }
