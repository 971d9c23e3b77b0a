# Shared helpers for tools/pecman (sourced, not run).

# Debian packages every build and test needs. Keep this list the single
# source of truth; README.md and docs/DEVELOPING.md point here.
PECMAN_PACKAGES=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
  libopencv-dev libyaml-dev nlohmann-json3-dev
  cyclonedds-dev cyclonedds-tools libconcurrentqueue-dev
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  python3 python3-matplotlib
)
# Parts of the project add their own packages in tools/lib/packages.d/*.sh
# (each appends to PECMAN_PACKAGES), so this file stays conflict-free.
for _pkgfile in "$ROOT"/tools/lib/packages.d/*.sh; do
  # shellcheck disable=SC1090
  [ -f "$_pkgfile" ] && source "$_pkgfile"
done
unset _pkgfile

log() { printf 'pecman: %s\n' "$*" >&2; }
die() { printf 'pecman: error: %s\n' "$*" >&2; exit 1; }

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

# pecman_install PKG...: apt-get install the packages that are missing;
# silent when everything is present.
pecman_install() {
  local missing=() p
  local -A seen=()
  for p in "$@"; do
    [ -n "${seen[$p]:-}" ] && continue  # parts may list the same package
    seen[$p]=1
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
      missing+=("$p")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  log "installing Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  # Wait for another apt/dpkg run instead of failing on its lock.
  local lock=(-o DPkg::Lock::Timeout=900)
  as_root apt-get "${lock[@]}" update -qq || die "apt-get update failed"
  as_root apt-get "${lock[@]}" install -y -qq --no-install-recommends "${missing[@]}" >/dev/null \
    || die "apt-get install failed for: ${missing[*]}"
}

pecman_setup() { pecman_install "${PECMAN_PACKAGES[@]}"; }

# pecman_build PRESET: configure (once) and build build/PRESET.
pecman_build() {
  local preset=${1:-host}
  if [ ! -f "$ROOT/build/$preset/build.ninja" ]; then
    cmake --preset "$preset" >/dev/null || die "cmake configure ($preset) failed"
  fi
  local jobs
  jobs=$(nproc 2>/dev/null || echo 2)
  cmake --build --preset "$preset" -j "$jobs" || die "build ($preset) failed"
}
