# shellcheck shell=bash
# HIL guest image: kernel + initramfs for qemu-system-aarch64 (sourced by
# tests/hil/hil.sh; needs ROOT, HIL_DIR, CACHE and tools/lib/common.sh).
#
# Everything comes from Debian arm64 packages, downloaded with `apt-get
# download` and unpacked with `dpkg -x` (nothing is installed):
#   the kernel package linux-image-arm64:arm64 depends on (resolved on every
#   run, so a kernel ABI bump is noticed), busybox-static:arm64, can-utils:arm64.
# Cache layout (CACHE = build/hil-cache by default):
#   debs/                          the downloaded .debs (current versions only)
#   img-<kernel pkg>_<version>/    vmlinuz, initrd.gz, initramfs/ (the tree),
#                                  root.stamp, initrd.stamp
# root.stamp holds the package versions and module list: when it differs the
# packages are unpacked again; initrd.stamp adds the hashes of init.sh and of
# the base libraries: when it differs only the cpio archive is rebuilt.
# Directories and .debs of other versions are deleted.

HIL_MODULES=(can-raw vcan 9p 9pnet_virtio virtio_pci)
HIL_CANUTILS=(candump cangen canplayer cansend canbusload canfdtest)
# Libraries every dynamic aarch64 program needs; they are in the initramfs,
# scenario binaries get any others in the run directory's lib/.
HIL_BASE_LIBS=(ld-linux-aarch64.so.1 libc.so.6 libm.so.6 libstdc++.so.6 libgcc_s.so.1)
HIL_TRIPLE=aarch64-linux-gnu

# The apt lock: `pecman cross` (the cross.build fixture) may install packages
# at the same moment; dpkg --add-architecture / apt-get update / install run
# one at a time under this lock (cmd-cross.sh takes the same one).
hil_apt_lock() { mkdir -p "$ROOT/build"; exec 6>"$ROOT/build/.apt.lock"; flock 6; }
hil_apt_unlock() { flock -u 6; exec 6>&-; }

hil_need_host_tools() {
  local missing=0 t
  for t in qemu-system-aarch64 cpio depmod modprobe "$HIL_TRIPLE-g++" "$HIL_TRIPLE-readelf" \
           dpkg-deb gzip flock; do
    command -v "$t" >/dev/null || missing=1
  done
  [ $missing -eq 0 ] && return 0
  hil_apt_lock
  pecman_install qemu-system-arm cpio kmod crossbuild-essential-arm64
  hil_apt_unlock
}

# Multiarch arm64 in apt, so `apt-get download foo:arm64` and `apt-cache`
# know the arm64 packages.
hil_ensure_arm64_arch() {
  dpkg --print-foreign-architectures | grep -qx arm64 && return 0
  hil_apt_lock
  if ! dpkg --print-foreign-architectures | grep -qx arm64; then
    log "adding the arm64 architecture to dpkg/apt (multiarch)"
    as_root dpkg --add-architecture arm64 || die "dpkg --add-architecture arm64 failed"
    as_root apt-get -o DPkg::Lock::Timeout=900 update -qq || die "apt-get update failed"
  fi  # lists without arm64 packages: hil_image's failed hil_resolve updates them
  hil_apt_unlock
}

hil_apt_update() { hil_apt_lock; as_root apt-get -o DPkg::Lock::Timeout=900 update -qq || die "apt-get update failed"; hil_apt_unlock; }

# Sets HIL_KPKG (the kernel package linux-image-arm64:arm64 depends on),
# HIL_KVER, HIL_BBVER, HIL_CUVER from the apt lists, with one apt-cache call
# (each call parses all lists: seconds on a Docker-style apt without pkgcache).
hil_resolve() {
  local line
  line=$(apt-cache show --no-all-versions linux-image-arm64:arm64 busybox-static:arm64 \
           can-utils:arm64 2>/dev/null | awk '
    /^Package:/ { p = $2 }
    /^Version:/ { v[p] = $2 }
    /^Depends:/ && p == "linux-image-arm64" {
      if (match($0, /linux-image-[0-9][^ ,]*( \(= [^)]*\))?/)) dep = substr($0, RSTART, RLENGTH)
    }
    END {
      n = split(dep, a, " "); kv = (n >= 3) ? a[3] : "-"; sub(/\)$/, "", kv)
      print a[1], kv, v["busybox-static"], v["can-utils"]
    }') || return 1
  read -r HIL_KPKG HIL_KVER HIL_BBVER HIL_CUVER <<< "$line"
  [ -n "$HIL_KPKG" ] && [ -n "$HIL_CUVER" ] || return 1
  HIL_KPKG=${HIL_KPKG%:arm64}:arm64
  if [ "$HIL_KVER" = - ]; then  # no "(= version)" in the Depends: ask for the candidate
    HIL_KVER=$(apt-cache policy "$HIL_KPKG" | awk '/Candidate:/ {print $2; exit}')
  fi
  [ -n "$HIL_KVER" ] && [ "$HIL_KVER" != "(none)" ]
}

hil_download() {  # into $CACHE/debs; a failure refreshes the apt lists once
  local d=$CACHE/debs pkgs
  mkdir -p "$d"
  pkgs=("$HIL_KPKG=$HIL_KVER" "busybox-static:arm64=$HIL_BBVER" "can-utils:arm64=$HIL_CUVER")
  hil_debs_present && return 0
  log "downloading ${pkgs[*]}"
  if ! (cd "$d" && apt-get download -q -o APT::Sandbox::User="$(id -un)" "${pkgs[@]}" >/dev/null); then
    log "download failed; refreshing the apt lists and resolving again"
    hil_apt_update
    hil_resolve || die "cannot resolve the arm64 kernel/busybox/can-utils packages"
    pkgs=("$HIL_KPKG=$HIL_KVER" "busybox-static:arm64=$HIL_BBVER" "can-utils:arm64=$HIL_CUVER")
    (cd "$d" && apt-get download -q -o APT::Sandbox::User="$(id -un)" "${pkgs[@]}" >/dev/null) ||
      die "apt-get download ${pkgs[*]} failed"
  fi
  hil_debs_present || die "downloaded packages not found in $d"
}

hil_deb_name() {  # PKG:arm64 VERSION -> the file name apt-get download gives
  local p=${1%:arm64} v=${2/:/%3a}
  printf '%s_%s_arm64.deb\n' "$p" "$v"
}

hil_debs_present() {
  [ -f "$CACHE/debs/$(hil_deb_name "$HIL_KPKG" "$HIL_KVER")" ] &&
  [ -f "$CACHE/debs/$(hil_deb_name busybox-static:arm64 "$HIL_BBVER")" ] &&
  [ -f "$CACHE/debs/$(hil_deb_name can-utils:arm64 "$HIL_CUVER")" ]
}

# Unpacks the three packages into a scratch root and fills $img/initramfs
# with busybox, can-utils and the needed modules (+ load.order), $img/vmlinuz.
hil_unpack() {
  local img=$1 unp kabi ko f
  unp=$(mktemp -d "$CACHE/unpack.XXXXXX")
  log "unpacking kernel, busybox and can-utils (arm64)"
  for f in "$(hil_deb_name "$HIL_KPKG" "$HIL_KVER")" "$(hil_deb_name busybox-static:arm64 "$HIL_BBVER")" \
           "$(hil_deb_name can-utils:arm64 "$HIL_CUVER")"; do
    dpkg-deb -x "$CACHE/debs/$f" "$unp" || die "dpkg-deb -x $f failed"
  done
  kabi=$(ls "$unp/lib/modules")
  [ "$(printf '%s\n' "$kabi" | wc -l)" -eq 1 ] || die "expected one kernel in $HIL_KPKG, got: $kabi"
  depmod -b "$unp" "$kabi" || die "depmod failed"
  rm -rf "$img/initramfs"
  mkdir -p "$img/initramfs"/{bin,usr/bin,lib/modules,proc,sys,dev,tmp,mnt}
  cp "$unp/bin/busybox" "$img/initramfs/bin/"
  for f in "${HIL_CANUTILS[@]}"; do cp "$unp/usr/bin/$f" "$img/initramfs/usr/bin/"; done
  : > "$img/initramfs/lib/modules/load.order"
  # insmod lines in dependency order (builtin ones are skipped), each once.
  for ko in $(modprobe -a -d "$unp" -S "$kabi" --show-depends "${HIL_MODULES[@]}" |
              awk '$1 == "insmod" && !seen[$2]++ {print $2}'); do
    f=$(basename "$ko"); f=${f%%.ko*}
    case "$ko" in
      *.ko) cp "$ko" "$img/initramfs/lib/modules/$f.ko" ;;
      *.ko.xz) xz -dc "$ko" > "$img/initramfs/lib/modules/$f.ko" ;;
      *.ko.zst) zstd -qdc "$ko" > "$img/initramfs/lib/modules/$f.ko" ;;
      *) die "unexpected module file $ko" ;;
    esac
    echo "$f" >> "$img/initramfs/lib/modules/load.order"
  done
  grep -qx vcan "$img/initramfs/lib/modules/load.order" || die "vcan module missing from $HIL_KPKG"
  cp "$unp/boot/vmlinuz-$kabi" "$img/vmlinuz"
  echo "$kabi" > "$img/kernel-abi"
  rm -rf "$unp"
}

hil_lib_dir() { echo "/usr/$HIL_TRIPLE/lib"; }  # the cross toolchain's glibc/libstdc++

hil_initrd_key() {
  local f
  cat "$1/root.stamp"
  sha256sum "$HIL_DIR/guest/init.sh" | cut -d' ' -f1
  for f in "${HIL_BASE_LIBS[@]}"; do sha256sum "$(readlink -f "$(hil_lib_dir)/$f")" | cut -d' ' -f1; done
}

hil_build_initrd() {
  local img=$1 f
  for f in "${HIL_BASE_LIBS[@]}"; do
    cp -L "$(hil_lib_dir)/$f" "$img/initramfs/lib/" || die "missing $(hil_lib_dir)/$f (crossbuild-essential-arm64)"
  done
  install -m 0755 "$HIL_DIR/guest/init.sh" "$img/initramfs/init"
  (cd "$img/initramfs" && find . -print0 | cpio --null -o -H newc -R 0:0 --quiet | gzip -1) \
    > "$img/initrd.gz.tmp" || die "building the initramfs failed"
  mv "$img/initrd.gz.tmp" "$img/initrd.gz"
}

hil_prune() {  # drop images and .debs of other versions
  local keep=$1 d f
  for d in "$CACHE"/img-*; do
    [ -d "$d" ] && [ "$d" != "$keep" ] && { log "removing old image $(basename "$d")"; rm -rf "$d"; }
  done
  for f in "$CACHE"/debs/*.deb; do
    [ -f "$f" ] || continue
    case "$(basename "$f")" in
      "$(hil_deb_name "$HIL_KPKG" "$HIL_KVER")"|"$(hil_deb_name busybox-static:arm64 "$HIL_BBVER")"|\
      "$(hil_deb_name can-utils:arm64 "$HIL_CUVER")") ;;
      *) rm -f "$f" ;;
    esac
  done
}

hil_lock() { mkdir -p "$CACHE"; exec 8>"$CACHE/.lock"; flock 8; }
hil_unlock() { flock -u 8; exec 8>&-; }

# The initramfs from $HIL_IMG/initramfs + init.sh + base libraries, rebuilt
# when its stamp differs (no apt involved). Call with the lock held.
hil_initrd() {
  if [ "$(cat "$HIL_IMG/initrd.stamp" 2>/dev/null)" != "$(hil_initrd_key "$HIL_IMG")" ]; then
    hil_build_initrd "$HIL_IMG"
    hil_initrd_key "$HIL_IMG" > "$HIL_IMG/initrd.stamp"
  fi
}

# hil_image: resolve the current package versions, fetch and unpack what
# changed, (re)build the initramfs; sets HIL_IMG.
hil_image() {
  hil_need_host_tools
  hil_ensure_arm64_arch
  hil_lock
  hil_resolve || { hil_apt_update; hil_resolve; } ||
    die "cannot resolve linux-image-arm64:arm64, busybox-static:arm64, can-utils:arm64 with apt-cache"
  HIL_IMG="$CACHE/img-${HIL_KPKG%:arm64}_${HIL_KVER//:/_}"
  local root_key
  root_key="kernel=$HIL_KPKG=$HIL_KVER busybox=$HIL_BBVER can-utils=$HIL_CUVER modules=${HIL_MODULES[*]} canutils=${HIL_CANUTILS[*]}"
  mkdir -p "$HIL_IMG"
  if [ "$(cat "$HIL_IMG/root.stamp" 2>/dev/null)" != "$root_key" ]; then
    hil_download
    rm -f "$HIL_IMG/initrd.stamp"
    hil_unpack "$HIL_IMG"
    echo "$root_key" > "$HIL_IMG/root.stamp"
  fi
  hil_initrd
  hil_prune "$HIL_IMG"
  hil_unlock
}

# hil_current_image: the image `hil_image` made last (scenario runs do not ask
# apt again; `hil.sh setup`, the ctest fixture, does), else hil_image.
hil_current_image() {
  HIL_IMG=$(ls -dt "$CACHE"/img-* 2>/dev/null | head -n 1 || true)
  if [ -z "$HIL_IMG" ] || [ ! -f "$HIL_IMG/root.stamp" ] || [ ! -f "$HIL_IMG/vmlinuz" ]; then
    hil_image
    return
  fi
  hil_need_host_tools
  hil_lock
  hil_initrd
  hil_unlock
}
