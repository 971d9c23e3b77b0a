# `pecman cross`: the onboard stack for the Raspberry Pi 5 (sourced by tools/pecman).
#
#   ./tools/pecman cross [--no-package] [--sysroot DIR] [--target T]...
#
# Installs what the cross build needs (crossbuild-essential-arm64, multiarch
# arm64 libraries: PECMAN_CROSS_PACKAGES / PECMAN_CROSS_EXTRACT in
# tools/lib/packages.d/), configures the `aarch64` CMake preset
# (cross/aarch64-linux-gnu.cmake, -mcpu=cortex-a76, host idlc) into
# build/aarch64, builds it (or only the --target targets) and makes the
# .deb: build/aarch64/pecman-onboard_<version>_arm64.deb.
# --sysroot DIR: take the target libraries from DIR (e.g. a mounted Raspberry
#   Pi OS root) instead of multiarch; nothing arm64 is installed then.

cross_arm64_arch() {
  if ! dpkg --print-foreign-architectures | grep -qx arm64; then
    log "adding the arm64 architecture (multiarch)"
    as_root dpkg --add-architecture arm64 || die "dpkg --add-architecture arm64 failed"
    as_root apt-get -o DPkg::Lock::Timeout=900 update -qq || die "apt-get update failed"
  fi
}

# Unpack PECMAN_CROSS_EXTRACT into build/aarch64/_deps/root (once per version set).
cross_extract() {
  local deps=$ROOT/build/aarch64/_deps p want f
  [ ${#PECMAN_CROSS_EXTRACT[@]} -gt 0 ] || return 0
  # One apt-cache call (each one parses every list: seconds without pkgcache).
  want=$(apt-cache policy "${PECMAN_CROSS_EXTRACT[@]}" 2>/dev/null |
         awk '/^[^ ].*:$/ {p = substr($0, 1, length($0) - 1)}
              /^ +Candidate:/ && $2 != "(none)" {printf "%s=%s ", p, $2}')
  for p in "${PECMAN_CROSS_EXTRACT[@]}"; do
    [[ " $want" == *" $p="* ]] || die "cross: apt knows no candidate for $p"
  done
  [ "$(cat "$deps/stamp" 2>/dev/null)" = "$want" ] && return 0
  log "unpacking ${PECMAN_CROSS_EXTRACT[*]} into $deps/root"
  rm -rf "$deps"
  mkdir -p "$deps/debs" "$deps/root"
  # shellcheck disable=SC2086
  (cd "$deps/debs" && apt-get download -q -o APT::Sandbox::User="$(id -un)" $want >/dev/null) ||
    die "cross: apt-get download $want failed"
  for f in "$deps"/debs/*.deb; do dpkg-deb -x "$f" "$deps/root" || die "cross: dpkg-deb -x $f failed"; done
  echo "$want" > "$deps/stamp"
}

cross_summary() {
  local b=$ROOT/build/aarch64 f
  for f in "$b"/bin/*; do
    [ -f "$f" ] || continue
    log "built $(basename "$f"): $(aarch64-linux-gnu-readelf -h "$f" | awk -F: '/Machine/ {gsub(/^ +/, "", $2); print $2}'), $(stat -c %s "$f") bytes"
  done
  for f in "$b"/pecman-onboard_*.deb; do
    [ -f "$f" ] && log "package $f ($(dpkg-deb -f "$f" Architecture), Depends: $(dpkg-deb -f "$f" Depends))"
  done
  return 0
}

pecman_cmd() {
  local package=1 sysroot="" targets=()
  while [ $# -gt 0 ]; do
    case "$1" in
      --no-package) package=0; shift ;;
      --sysroot) sysroot=${2:?--sysroot needs a directory}; shift 2 ;;
      --target) targets+=(--target "${2:?--target needs a name}"); shift 2 ;;
      -h|--help) sed -n '3,13p' "$ROOT/tools/lib/cmd-cross.sh" | sed 's/^# \{0,1\}//'; return 0 ;;
      *) die "cross: unknown argument '$1' (see ./tools/pecman cross --help)" ;;
    esac
  done
  # One apt user at a time: the HIL harness (tests/hil/lib/image.sh) may run
  # beside us under ctest and takes the same lock.
  mkdir -p "$ROOT/build"
  exec 6>"$ROOT/build/.apt.lock"
  flock 6
  pecman_install "${PECMAN_CROSS_HOST_PACKAGES[@]}"
  local cfg=()
  if [ -n "$sysroot" ]; then
    [ -d "$sysroot" ] || die "cross: --sysroot $sysroot is not a directory"
    cfg=(-DPECMAN_SYSROOT="$(cd "$sysroot" && pwd)")
  else
    cross_arm64_arch
    pecman_install "${PECMAN_CROSS_PACKAGES[@]}"
    cross_extract
  fi
  flock -u 6
  exec 6>&-
  if [ ! -f "$ROOT/build/aarch64/build.ninja" ] || [ ${#cfg[@]} -gt 0 ]; then
    cmake --preset aarch64 "${cfg[@]}" >/dev/null || die "cmake configure (aarch64) failed"
  fi
  local jobs
  jobs=$(nproc 2>/dev/null || echo 2)
  cmake --build --preset aarch64 -j "$jobs" "${targets[@]}" || die "cross build (aarch64) failed"
  if [ $package -eq 1 ]; then
    rm -f "$ROOT"/build/aarch64/pecman-onboard_*.deb
    cmake --build --preset aarch64 --target package || die "cpack (aarch64 .deb) failed"
  fi
  cross_summary
}
