#!/bin/sh
# Unit test of cross/debian/pecman-can-setup (dry-run / check modes only:
# no interface is touched). usage: can_setup_test.sh PATH/TO/pecman-can-setup
set -u
tool=$1
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# expect NAME WANT_RC WANT_OUTPUT_FILE ARGS...: compare exit code and stdout.
expect() {
  name=$1 want_rc=$2 want=$3
  shift 3
  sh "$tool" "$@" > "$t/out" 2> "$t/err"
  rc=$?
  [ "$rc" -eq "$want_rc" ] || fail "$name: exit $rc, want $want_rc ($(cat "$t/err"))"
  if [ -n "$want" ]; then
    diff -u "$want" "$t/out" > "$t/diff" || { fail "$name: output differs"; cat "$t/diff"; }
  fi
}
err_has() { grep -q "$2" "$t/err" || fail "$1: stderr lacks '$2': $(cat "$t/err")"; }

cat > "$t/default.yaml" <<'Y'
# comment
can:
  interface: can0
  bitrate: 500000
Y
printf '%s\n' "ip link set dev can0 down" \
  "ip link set dev can0 type can bitrate 500000 restart-ms 100" "ip link set dev can0 up" > "$t/want0"
expect default 0 "$t/want0" --dry-run "$t/default.yaml"

cat > "$t/nested.yaml" <<'Y'
robot:
  can:
    bitrate: 125000
can:   # the motor bus
  limits:
    bitrate: 42
  interface: "can1"
  bitrate: 1000000   # 1 Mbit/s
  restart_ms: '0'
planner: {x: 1}
Y
printf '%s\n' "ip link set dev can1 down" \
  "ip link set dev can1 type can bitrate 1000000 restart-ms 0" "ip link set dev can1 up" > "$t/want1"
expect nested 0 "$t/want1" --dry-run "$t/nested.yaml"

printf 'can:\n  interface: vcan2\n' > "$t/vcan.yaml"
printf '%s\n' "ip link add dev vcan2 type vcan" "ip link set dev vcan2 up" > "$t/want2"
expect vcan 0 "$t/want2" --dry-run "$t/vcan.yaml"

expect missing-file 0 "$t/want0" --dry-run "$t/does-not-exist.yaml"
err_has missing-file "using defaults"

printf 'can:\n  bitrate: fast\n' > "$t/bad1.yaml"
expect bad-bitrate 2 "" --check "$t/bad1.yaml"
err_has bad-bitrate "can.bitrate: expected an integer bit rate"
printf 'can:\n  bitrate: 2000000\n' > "$t/bad2.yaml"
expect bitrate-range 2 "" --dry-run "$t/bad2.yaml"
err_has bitrate-range "got '2000000'"
printf 'can:\n  interface: can0;reboot\n' > "$t/bad3.yaml"
expect bad-interface 2 "" --dry-run "$t/bad3.yaml"
err_has bad-interface "can.interface"
printf 'can:\n  restart_ms: -1\n' > "$t/bad4.yaml"
expect bad-restart 2 "" --dry-run "$t/bad4.yaml"
err_has bad-restart "can.restart_ms"
printf 'can: {bitrate: 250000}\n' > "$t/flow.yaml"
expect flow-style 2 "" --check "$t/flow.yaml"
err_has flow-style "block mapping"
printf 'can:\n  bus: socketcan:can2\n  bitrate: 125000\n' > "$t/bus.yaml"
printf '%s\n' "ip link set dev can2 down" \
  "ip link set dev can2 type can bitrate 125000 restart-ms 100" "ip link set dev can2 up" > "$t/want3"
expect bus-spec 0 "$t/want3" --dry-run "$t/bus.yaml"
printf 'can:\n  bus: unix:/tmp/pecman/bus0\n' > "$t/unix.yaml"
printf 'pecman-can-setup: can.bus is unix:/tmp/pecman/bus0: no CAN interface to set up\n' > "$t/want4"
expect unix-bus 0 "$t/want4" --dry-run "$t/unix.yaml"
printf 'can:\n  interface: can0\n  bus: socketcan:can1\n' > "$t/clash.yaml"
expect bus-clash 2 "" --check "$t/clash.yaml"
err_has bus-clash "can.bus"
printf 'can:\n  bus: tcp:1.2.3.4\n' > "$t/badbus.yaml"
expect bad-bus 2 "" --check "$t/badbus.yaml"
err_has bad-bus "socketcan:IFACE or unix:DIR"
expect good-check 0 "" --check "$t/nested.yaml"
expect bad-option 2 "" --frobnicate

[ "$fails" -eq 0 ] && echo "can_setup_test: all cases passed"
[ "$fails" -eq 0 ]
