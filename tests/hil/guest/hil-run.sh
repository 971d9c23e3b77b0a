#!/bin/sh
# Runs one HIL scenario; identical in the VM (busybox sh, run directory on
# /mnt) and natively (host sh inside `unshare -rn`, run directory in place).
# Lives in the run directory next to hil-env.sh (written by hil.sh) and
# scenario.sh. The scenario sees:
#   HIL_ROOT   the run directory (its bin/ is first on PATH, lib/ on
#              LD_LIBRARY_PATH)
#   HIL_OUT    $HIL_ROOT/artifacts: files written there are kept on the host
#   HIL_IFACE  the CAN interface that is up (vcan0)
#   HIL_MODE   vm | native
#   CYCLONEDDS_URI  a loopback-only Cyclone DDS config, when the run has one
# and starts with the working directory $HIL_OUT. Its exit code is the test's.
HIL_ROOT=$(cd "$(dirname "$0")" && pwd)
export HIL_ROOT
export HIL_OUT="$HIL_ROOT/artifacts"
export HIL_IFACE=vcan0
export PATH="$HIL_ROOT/bin:$PATH"
export LD_LIBRARY_PATH="$HIL_ROOT/lib"
export GTEST_COLOR=no
[ -f "$HIL_ROOT/etc/cyclonedds.xml" ] && export CYCLONEDDS_URI="file://$HIL_ROOT/etc/cyclonedds.xml"
# shellcheck disable=SC1091
. "$HIL_ROOT/hil-env.sh"
mkdir -p "$HIL_OUT"
cd "$HIL_OUT" || exit 126
sh "$HIL_ROOT/scenario.sh"
