#!/bin/busybox sh
# shellcheck shell=dash
# /init of the HIL initramfs (busybox, PID 1 of the QEMU guest).
#
# Contract with tests/hil/hil.sh (the host side):
#   - loads the kernel modules listed in /lib/modules/load.order (dependency
#     order, generated on the host with `modprobe --show-depends`);
#   - brings up lo (DDS stays on the guest's loopback) and vcan0;
#   - mounts the host's run directory (9p tag "host0") on /mnt and runs
#     /mnt/hil-run.sh, which runs the scenario;
#   - prints "HIL: boot uptime=S" when userspace starts, "HIL: test start
#     uptime=S" / "HIL: test end uptime=S" around the scenario, then
#     "RESULT=<exit code>" as the last line, and powers off.
# Anything going wrong before the scenario is reported as "HIL: ..." and
# makes the result non-zero (no RESULT line at all = the guest hung or
# panicked; the host treats that as a failure too).
/bin/busybox --install -s /bin
export PATH=/bin:/usr/bin
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev
mount -t tmpfs tmpfs /tmp
uptime_s() { cut -d' ' -f1 /proc/uptime; }
echo "HIL: boot uptime=$(uptime_s)"

setup_rc=0
while read -r m; do
  [ -n "$m" ] || continue
  insmod "/lib/modules/$m.ko" || { echo "HIL: insmod $m failed"; setup_rc=90; }
done < /lib/modules/load.order
ip link set lo up || { echo "HIL: lo up failed"; setup_rc=91; }
if ! { ip link add dev vcan0 type vcan && ip link set up vcan0; }; then
  echo "HIL: vcan0 setup failed"; setup_rc=92
fi
mkdir -p /mnt
if ! mount -t 9p -o trans=virtio,version=9p2000.L,msize=262144 host0 /mnt; then
  echo "HIL: 9p mount of the run directory failed"; setup_rc=93
fi

echo "HIL: test start uptime=$(uptime_s)"
if [ "$setup_rc" -ne 0 ]; then
  rc=$setup_rc
elif [ -f /mnt/hil-run.sh ]; then
  sh /mnt/hil-run.sh
  rc=$?
else
  echo "HIL: /mnt/hil-run.sh missing"; rc=127
fi
echo "HIL: test end uptime=$(uptime_s)"
sync
umount /mnt 2>/dev/null
echo "RESULT=$rc"
poweroff -f
