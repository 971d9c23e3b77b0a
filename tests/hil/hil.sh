#!/usr/bin/env bash
# tests/hil/hil.sh: hardware-in-the-loop scenarios on a virtual CAN bus.
#
#   hil.sh mode                 print where scenarios run here: native | vm
#   hil.sh setup [--mode M]     everything the scenarios need (image, guest programs)
#   hil.sh image                the cached arm64 kernel + initramfs (VM mode)
#   hil.sh guest [--native]     build the guest test programs (tests/hil/guest)
#   hil.sh run NAME|FILE [--out DIR] [--bin-dir DIR]... [--native-bin-dir DIR]...
#              [--timeout S] [--mode M]
#                               run one scenario, exit with its exit code
#                               (--native-bin-dir: searched in native mode only)
#
# Modes (PECMAN_HIL_MODE or --mode: auto | vm | native; auto = native when
# this kernel can create a vcan interface, else vm):
#   native  the scenario runs on this host inside `unshare -n` (root) or
#           `unshare -rn` with a private vcan0; binaries are the host build's.
#   vm      qemu-system-aarch64 (TCG) boots a Debian arm64 kernel with an
#           initramfs (lib/image.sh) that creates vcan0; the run directory is
#           shared over 9p and the guest runs the aarch64 binaries there.
# A scenario is tests/hil/scenarios/NAME.sh (POSIX sh) with header lines
#   # hil-binaries: prog1 prog2 opt?    programs to put on the guest's PATH
#                                       (a trailing ? = only if built)
#   # hil-artifacts: PATTERN...         files it must leave in $HIL_OUT
#   # hil-files: PATH...                repository files to copy to $HIL_ROOT/files/
# See docs/HIL.md. Binaries are looked up in the --bin-dir directories, then
# (vm) build/aarch64/bin, build/hil-guest-aarch64/bin and the image's
# can-utils, or (native) build/hil-guest-host/bin and PATH.
set -euo pipefail

HIL_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HIL_DIR/../.." && pwd)
# shellcheck source=tools/lib/common.sh
source "$ROOT/tools/lib/common.sh"
# shellcheck source=tests/hil/lib/image.sh
source "$HIL_DIR/lib/image.sh"
CACHE=${PECMAN_HIL_CACHE:-$ROOT/build/hil-cache}

hil_native_possible() {
  local un=(unshare -rn)
  [ "$(id -u)" -eq 0 ] && un=(unshare -n)
  "${un[@]}" ip link add dev vcan0 type vcan 2>/dev/null && return 0
  [ "$(id -u)" -eq 0 ] && modprobe vcan 2>/dev/null &&
    "${un[@]}" ip link add dev vcan0 type vcan 2>/dev/null
}

hil_mode() {
  local m=${1:-${PECMAN_HIL_MODE:-auto}}
  case "$m" in
    vm|native) echo "$m" ;;
    auto) if hil_native_possible; then echo native; else echo vm; fi ;;
    *) die "unknown HIL mode '$m' (expected auto, vm or native)" ;;
  esac
}

# hil_guest [native]: build tests/hil/guest into build/hil-guest-<arch>.
hil_guest() {
  local native=${1:-} b args=(-G Ninja -DCMAKE_BUILD_TYPE=Release -DPECMAN_WERROR=ON)
  if [ -n "$native" ]; then
    b=$ROOT/build/hil-guest-host
  else
    b=$ROOT/build/hil-guest-aarch64
    args+=(--toolchain "$ROOT/cross/aarch64-linux-gnu.cmake")
  fi
  mkdir -p "$b"
  exec 7>"$b.lock"
  flock 7
  # Configure again when Cyclone DDS was missing last time (pecman-hil-dds is
  # built only with it; `pecman cross` installs the arm64 one).
  if [ ! -f "$b/build.ninja" ] || grep -q '^CycloneDDS_DIR:PATH=.*NOTFOUND' "$b/CMakeCache.txt"; then
    cmake -S "$HIL_DIR/guest" -B "$b" "${args[@]}" -UCycloneDDS_DIR >/dev/null ||
      die "configuring $b failed"
  fi
  cmake --build "$b" >/dev/null || die "building the guest programs in $b failed"
  flock -u 7
  exec 7>&-
}

# --- scenario runs ---------------------------------------------------------

hil_header() {  # FILE KEY -> the words of all "# hil-KEY:" lines
  sed -n "s/^#[[:space:]]*hil-$2:[[:space:]]*//p" "$1" | tr '\n' ' '
}

hil_find_bin() {  # NAME DIR... -> path of the first DIR/NAME that is executable
  local n=$1 d
  shift
  for d in "$@"; do
    [ -n "$d" ] && [ -x "$d/$n" ] && [ -f "$d/$n" ] && { echo "$d/$n"; return 0; }
  done
  return 1
}

# hil_stage RUN MODE SCENARIO BINDIR...: fill the run directory.
hil_stage() {
  local run=$1 mode=$2 scen=$3 b opt p
  shift 3
  rm -rf "$run"
  mkdir -p "$run"/{bin,lib,etc,artifacts}
  cp "$scen" "$run/scenario.sh"
  cp "$HIL_DIR/guest/hil-run.sh" "$HIL_DIR/guest/hil-lib.sh" "$run/"
  echo "HIL_MODE=$mode; export HIL_MODE" > "$run/hil-env.sh"
  [ -f "$ROOT/config/dds/cyclonedds-loopback.xml" ] &&
    cp "$ROOT/config/dds/cyclonedds-loopback.xml" "$run/etc/cyclonedds.xml"
  for b in $(hil_header "$scen" binaries); do
    opt=0
    case "$b" in *\?) opt=1; b=${b%\?} ;; esac
    if [ "$mode" = vm ] && [ -x "$HIL_IMG/initramfs/usr/bin/$b" ]; then continue; fi
    if p=$(hil_find_bin "$b" "$@"); then
      if [ "$mode" = vm ] && ! LC_ALL=C "$HIL_TRIPLE-readelf" -h "$p" 2>/dev/null | grep -q 'Machine:.*AArch64'; then
        die "binary '$p' is not an AArch64 ELF file (the VM runs aarch64 programs)"
      fi
      cp -L "$p" "$run/bin/$b"
    elif [ "$mode" = native ] && p=$(command -v "$b"); then
      cp -L "$p" "$run/bin/$b"
    elif [ $opt -eq 1 ]; then
      log "optional binary $b not built: skipped"
    else
      die "binary '$b' (from $(basename "$scen")) not found in: $*"
    fi
  done
  for b in $(hil_header "$scen" files); do
    [ -f "$ROOT/$b" ] || die "file '$b' (from $(basename "$scen")) not found in the repository"
    mkdir -p "$run/files"
    cp "$ROOT/$b" "$run/files/"
  done
  [ "$mode" = vm ] || return 0
  # Shared libraries of the staged programs beyond the initramfs' base set.
  local bins=("$run"/bin/*) name path
  [ -e "${bins[0]}" ] || return 0
  while IFS=$'\t' read -r name path; do
    [[ " ${HIL_BASE_LIBS[*]} " == *" $name "* ]] && continue
    [ "$path" != not-found ] || die "library $name (needed by $(basename "$scen")'s binaries) not found"
    cp -L "$path" "$run/lib/$name"
  done < <("$ROOT/cross/elf-needed.sh" -L "$ROOT/build/aarch64/_deps/root/usr/lib/$HIL_TRIPLE" \
             "${bins[@]}" || true)
}

hil_boot() {  # RUN TIMEOUT -> exit status of timeout/qemu; console in RUN/console.log
  local run=$1 t=$2 rc=0 pid
  timeout --kill-after=10 "$t" qemu-system-aarch64 -M virt -cpu cortex-a76 -m 512 -smp 1 \
    -nodefaults -nic none -display none -no-reboot -serial stdio \
    -kernel "$HIL_IMG/vmlinuz" -initrd "$HIL_IMG/initrd.gz" \
    -virtfs "local,path=$run,mount_tag=host0,security_model=none,id=host0" \
    -append "console=ttyAMA0 panic=-1 quiet" \
    < /dev/null > "$run/console.raw" 2> "$run/qemu.log" &
  pid=$!
  trap 'kill "$pid" 2>/dev/null' EXIT INT TERM
  wait "$pid" || rc=$?
  trap - EXIT INT TERM
  tr -d '\r' < "$run/console.raw" > "$run/console.log"
  rm -f "$run/console.raw"
  return $rc
}

hil_native() {  # RUN TIMEOUT -> the scenario's exit status; output in RUN/console.log
  local run=$1 t=$2 rc=0 un=(unshare -rn)
  [ "$(id -u)" -eq 0 ] && un=(unshare -n)
  timeout --kill-after=10 "$t" "${un[@]}" sh -c '
    ip link set lo up && ip link add dev vcan0 type vcan && ip link set up vcan0 ||
      { echo "HIL: vcan0 setup failed"; exit 92; }
    echo "HIL: test start uptime=$(cut -d" " -f1 /proc/uptime)"
    sh "$1/hil-run.sh"; rc=$?
    echo "HIL: test end uptime=$(cut -d" " -f1 /proc/uptime)"
    echo "RESULT=$rc"' hil-native "$run" > "$run/console.log" 2>&1 || rc=$?
  return $rc
}

hil_metrics() {  # RUN WALL_S: metrics.txt from the console log
  local run=$1 log=$1/console.log
  {
    echo "wall_s=$2"
    sed -n 's/^HIL: boot uptime=\([0-9.]*\).*/boot_uptime_s=\1/p' "$log"
    sed -n 's/^HIL: test start uptime=\([0-9.]*\).*/test_start_uptime_s=\1/p' "$log"
    sed -n 's/^HIL: test end uptime=\([0-9.]*\).*/test_end_uptime_s=\1/p' "$log"
    sed -n 's/^HIL-METRIC \([A-Za-z0-9_]*=[-0-9.eE+]*\).*/\1/p' "$log"
  } > "$run/metrics.txt"
}

hil_run() {
  local name="" out="" t=300 mode_opt="" bindirs=() nativedirs=()
  while [ $# -gt 0 ]; do
    case "$1" in
      --out) out=$2; shift 2 ;;
      --bin-dir) bindirs+=("$2"); shift 2 ;;
      --native-bin-dir) nativedirs+=("$2"); shift 2 ;;
      --timeout) t=$2; shift 2 ;;
      --mode) mode_opt=$2; shift 2 ;;
      -*) die "run: unknown option '$1'" ;;
      *) [ -z "$name" ] || die "run: one scenario at a time"; name=$1; shift ;;
    esac
  done
  [ -n "$name" ] || die "run: which scenario? (tests/hil/scenarios/*.sh)"
  local scen=$name
  [ -f "$scen" ] || scen=$HIL_DIR/scenarios/$name.sh
  [ -f "$scen" ] || die "no scenario '$name' (looked for $scen)"
  name=$(basename "$scen" .sh)
  [ -n "$out" ] || out=$ROOT/build/hil-runs/$name
  mkdir -p "$out" && out=$(cd "$out" && pwd)
  local mode
  mode=$(hil_mode "$mode_opt")
  if [ "$mode" = vm ]; then
    hil_current_image
    hil_guest
    bindirs+=("$ROOT/build/aarch64/bin" "$ROOT/build/hil-guest-aarch64/bin")
  else
    hil_guest native
    command -v candump >/dev/null || pecman_install can-utils
    bindirs+=("${nativedirs[@]}" "$ROOT/build/hil-guest-host/bin")
  fi
  hil_stage "$out" "$mode" "$scen" "${bindirs[@]}"
  log "scenario $name ($mode), run directory $out"
  local t0 t1 rc=0
  t0=$(date +%s.%N)
  if [ "$mode" = vm ]; then hil_boot "$out" "$t" || rc=$?; else hil_native "$out" "$t" || rc=$?; fi
  t1=$(date +%s.%N)
  cat "$out/console.log"
  [ -s "$out/qemu.log" ] 2>/dev/null && sed 's/^/qemu: /' "$out/qemu.log"
  hil_metrics "$out" "$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.2f", b - a}')"
  local result
  result=$(sed -n 's/^RESULT=\([0-9][0-9]*\)$/\1/p' "$out/console.log" | tail -n 1)
  if [ $rc -eq 124 ] || [ $rc -eq 137 ]; then
    log "scenario $name: timed out after ${t}s"; return 124
  fi
  if [ -z "$result" ]; then
    log "scenario $name: no RESULT line (exit status $rc; in vm mode: the guest crashed or hung)"
    return 125
  fi
  local pat f found
  for pat in $(hil_header "$scen" artifacts); do
    found=0
    for f in "$out"/artifacts/$pat; do [ -s "$f" ] && found=1; done
    if [ $found -eq 0 ]; then
      log "scenario $name: artifact '$pat' missing or empty in $out/artifacts"
      [ "$result" -ne 0 ] || result=126
    fi
  done
  log "scenario $name: RESULT=$result ($(tr '\n' ' ' < "$out/metrics.txt"))"
  return "$result"
}

cmd=${1:-}
[ $# -gt 0 ] && shift
case "$cmd" in
  mode) hil_mode "${1:-}" ;;
  image) hil_image; echo "$HIL_IMG" ;;
  guest) hil_guest "${1:+native}" ;;
  setup)
    [ "${1:-}" = --mode ] && mode=$(hil_mode "${2:-}") || mode=$(hil_mode)
    log "HIL mode here: $mode"
    if [ "$mode" = vm ]; then hil_image; hil_guest; else hil_guest native; fi ;;
  run) hil_run "$@" ;;
  *) sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//' >&2; exit 2 ;;
esac
