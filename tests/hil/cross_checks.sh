#!/usr/bin/env bash
# Checks on the aarch64 build (ctest cross.*). Exit 0 pass, 1 fail, 77 skip.
#   cross_checks.sh no-opencv BUILD [--require PROG]...
#       every ELF program in BUILD/bin and in BUILD's .deb: no NEEDED entry
#       (direct or through other libraries) may name OpenCV
#   cross_checks.sh no-opencv-selftest OPENCV_BIN PLAIN_BIN
#       the check rejects OPENCV_BIN and accepts PLAIN_BIN
#   cross_checks.sh deb BUILD
#       the pecman-onboard .deb: arm64, conffile, unit, helper, programs, Depends
set -uo pipefail
HIL_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HIL_DIR/../.." && pwd)
NEEDED=$ROOT/cross/elf-needed.sh
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
is_elf() { [ -f "$1" ] && [ "$(head -c 4 "$1" | od -An -c | tr -d ' ')" = '177ELF' ]; }

# opencv_free FILE BUILD: 0 when no library in FILE's closure is OpenCV.
opencv_free() {
  local out
  out=$("$NEEDED" -L "$2/_deps/root/usr/lib/aarch64-linux-gnu" "$1")
  local rc=$?
  if printf '%s\n' "$out" | grep -i opencv; then
    echo "  ^ OpenCV in the library closure of $1"
    return 1
  fi
  [ $rc -eq 0 ] || echo "note: some libraries of $1 were not found (listed as not-found):" \
    "$(printf '%s\n' "$out" | grep not-found | cut -f1 | tr '\n' ' ')"
  # The direct entries, as readelf -d shows them, for the log.
  echo "$(basename "$1"): NEEDED $("$NEEDED" --direct "$1" | cut -f1 | tr '\n' ' ')"
  return 0
}

no_opencv() {
  local build=$1 required=() f n=0 tmp
  shift
  while [ $# -gt 0 ]; do
    case "$1" in --require) required+=("$2"); shift 2 ;; *) echo "bad argument $1"; return 1 ;; esac
  done
  for f in "${required[@]}"; do
    [ -x "$build/bin/$f" ] || fail "$f is a target but $build/bin/$f was not built"
  done
  tmp=$(mktemp -d); trap 'rm -rf "$tmp"' RETURN
  for f in "$build"/pecman-onboard_*.deb; do [ -f "$f" ] && dpkg-deb -x "$f" "$tmp"; done
  for f in "$build"/bin/* "$tmp"/usr/bin/*; do
    is_elf "$f" || continue
    n=$((n + 1))
    opencv_free "$f" "$build" || fail "$f links OpenCV"
  done
  if [ $n -eq 0 ]; then
    echo "SKIP: no aarch64 programs in $build/bin or the package yet"
    return 77
  fi
  echo "checked $n programs"
}

selftest() {
  local out
  out=$(opencv_free "$1" /nonexistent)
  if [ $? -eq 0 ]; then fail "the check accepted $1, which links OpenCV"; else
    printf '%s\n' "$out" | grep -q 'libopencv_core' || fail "no libopencv_core named: $out"
  fi
  opencv_free "$2" /nonexistent || fail "the check rejected $2, which links no OpenCV"
}

deb() {
  local build=$1 debs tmp f unit arch
  debs=("$build"/pecman-onboard_*.deb)
  [ ${#debs[@]} -eq 1 ] && [ -f "${debs[0]}" ] || { fail "want exactly one .deb in $build: ${debs[*]}"; return 1; }
  f=${debs[0]}
  echo "package: $f"
  dpkg-deb -I "$f" | sed 's/^/  /'
  [ "$(dpkg-deb -f "$f" Package)" = pecman-onboard ] || fail "Package is not pecman-onboard"
  [ "$(dpkg-deb -f "$f" Architecture)" = arm64 ] || fail "Architecture is not arm64"
  tmp=$(mktemp -d); trap 'rm -rf "$tmp"' RETURN
  dpkg-deb -e "$f" "$tmp/DEBIAN" && dpkg-deb -x "$f" "$tmp/root" || { fail "cannot unpack $f"; return 1; }
  grep -qx /etc/pecman/onboard.yaml "$tmp/DEBIAN/conffiles" 2>/dev/null || fail "onboard.yaml is not a conffile"
  for s in postinst prerm postrm; do [ -x "$tmp/DEBIAN/$s" ] || fail "maintainer script $s missing"; done
  [ -s "$tmp/root/etc/pecman/onboard.yaml" ] || fail "/etc/pecman/onboard.yaml missing"
  sh "$tmp/root/usr/lib/pecman/pecman-can-setup" --check "$tmp/root/etc/pecman/onboard.yaml" ||
    fail "the packaged config's can: section is invalid"
  [ -x "$tmp/root/usr/lib/pecman/pecman-can-setup" ] || fail "pecman-can-setup missing or not executable"
  unit=$tmp/root/usr/lib/systemd/system/pecman-onboard.service
  if [ -f "$unit" ]; then
    for want in '^Type=notify$' '^Restart=on-failure$' '^WatchdogSec=[1-9]' \
                '^ExecStartPre=\+/usr/lib/pecman/pecman-can-setup /etc/pecman/onboard.yaml$' \
                '^ExecStart=/usr/bin/pecman-onboard ' '^WantedBy=multi-user.target$'; do
      grep -Eq "$want" "$unit" || fail "unit lacks a line matching $want"
    done
  else
    fail "usr/lib/systemd/system/pecman-onboard.service missing"
  fi
  local elves=0
  for p in "$tmp"/root/usr/bin/*; do
    is_elf "$p" || continue
    elves=$((elves + 1))
    arch=$(LC_ALL=C aarch64-linux-gnu-readelf -h "$p" | awk -F: '/Machine:/ {gsub(/^ +/, "", $2); print $2}')
    [ "$arch" = AArch64 ] || fail "$(basename "$p"): machine '$arch', want AArch64"
    aarch64-linux-gnu-readelf -S "$p" | grep -q '\.symtab' && fail "$(basename "$p") is not stripped"
  done
  if [ $elves -gt 0 ]; then
    dpkg-deb -f "$f" Depends | grep -q 'libc6 (>=' || fail "Depends lacks the shlibdeps libc6 entry"
  else
    echo "note: no programs in the package yet (pecman-onboard not built)"
  fi
  dpkg-deb -f "$f" Depends | grep -q iproute2 || fail "Depends lacks iproute2"
}

case "${1:-}" in
  no-opencv) shift; no_opencv "$@"; rc=$?; [ $rc -eq 77 ] && exit 77 ;;
  no-opencv-selftest) shift; selftest "$@" ;;
  deb) shift; deb "$@" ;;
  *) sed -n '2,9p' "$0"; exit 2 ;;
esac
[ $fails -eq 0 ] && echo PASS
[ $fails -eq 0 ]
