#!/usr/bin/env bash
# ctest deploy.root: `./tools/pecman flash --root DIR` on a directory that
# looks like a merged-/usr Raspberry Pi OS root (lib -> usr/lib).
# usage: deploy_root_test.sh AARCH64_BUILD_DIR WORK_DIR
set -uo pipefail
HIL_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HIL_DIR/../.." && pwd)
build=$1 work=$2
UNIT=pecman-onboard.service
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

debs=("$build"/pecman-onboard_*_arm64.deb)
[ -f "${debs[0]}" ] && [ ${#debs[@]} -eq 1 ] || { echo "FAIL: want one .deb in $build"; exit 1; }
deb=${debs[0]}
rm -rf "$work"
mkdir -p "$work"

new_root() {  # DIR: an empty merged-/usr root with an os-release
  mkdir -p "$1"/{etc,usr/lib,usr/bin,var/lib}
  ln -s usr/lib "$1/lib"
  ln -s usr/bin "$1/bin"
  printf 'ID=debian\nVERSION_CODENAME=bookworm\n' > "$1/etc/os-release"
}
snapshot() { (cd "$1" && find . -printf '%p %y %l %s\n' | sort); }

cfg=$work/robot7.yaml
printf 'can:\n  interface: can1\n  bitrate: 250000\nrobot:\n  id: 7\n' > "$cfg"

# 1. --dry-run prints every step and changes nothing.
r=$work/dry
new_root "$r"
before=$(snapshot "$r")
out=$("$ROOT/tools/pecman" flash --root "$r" --deb "$deb" --config "$cfg" --dry-run 2>&1) ||
  fail "dry run failed: $out"
echo "$out"
[ "$(snapshot "$r")" = "$before" ] || fail "--dry-run changed $r"
for want in "+ dpkg-deb -x $deb $r" "+ install -D -m 0644 $cfg $r/etc/pecman/onboard.yaml" \
            "+ ln -sfn /usr/lib/systemd/system/$UNIT $r/etc/systemd/system/multi-user.target.wants/$UNIT" \
            "+ install -D -m 0644 $deb $r/var/cache/pecman/$(basename "$deb")"; do
  grep -qxF -- "$want" <<< "$out" || fail "dry run does not print: $want"
done

# 2. The real installation.
r=$work/sdcard
new_root "$r"
"$ROOT/tools/pecman" flash --root "$r" --deb "$deb" --config "$cfg" || fail "flash --root failed"
u=$r/usr/lib/systemd/system/$UNIT
[ -f "$u" ] || fail "unit not installed at $u"
grep -q '^Restart=on-failure$' "$u" && grep -q '^WatchdogSec=' "$u" || fail "unit lacks Restart/WatchdogSec"
[ -x "$r/usr/lib/pecman/pecman-can-setup" ] || fail "pecman-can-setup not installed"
cmp -s "$cfg" "$r/etc/pecman/onboard.yaml" || fail "/etc/pecman/onboard.yaml is not the --config file"
link=$r/etc/systemd/system/multi-user.target.wants/$UNIT
[ "$(readlink "$link")" = "/usr/lib/systemd/system/$UNIT" ] || fail "wants/ symlink wrong: $(readlink "$link")"
[ -L "$r/lib" ] && [ -L "$r/bin" ] || fail "the merged-/usr symlinks lib, bin were replaced"
cmp -s "$deb" "$r/var/cache/pecman/$(basename "$deb")" || fail "package copy missing in var/cache/pecman"
while read -r p; do
  p=${p#./}
  [ -f "$r/$p" ] || { fail "packaged program /$p missing"; continue; }
  LC_ALL=C aarch64-linux-gnu-readelf -h "$r/$p" | grep -q 'Machine:.*AArch64' || fail "/$p is not AArch64"
done < <(dpkg-deb -c "$deb" | awk '$1 ~ /^-/ && $6 ~ /^\.\/usr\/bin\// {print $6}')
if command -v systemctl >/dev/null; then
  state=$(systemctl --root="$r" is-enabled "$UNIT" 2>&1)
  [ "$state" = enabled ] || fail "systemctl --root is-enabled says '$state'"
fi
sh "$r/usr/lib/pecman/pecman-can-setup" --dry-run "$r/etc/pecman/onboard.yaml" | grep -q 'bitrate 250000' ||
  fail "the installed can-setup does not read the installed config"

# 3. --no-enable installs without the wants/ symlink.
r=$work/noenable
new_root "$r"
"$ROOT/tools/pecman" flash --root "$r" --deb "$deb" --no-enable || fail "flash --no-enable failed"
[ ! -e "$r/etc/systemd/system/multi-user.target.wants/$UNIT" ] || fail "--no-enable enabled the unit"
[ -s "$r/etc/pecman/onboard.yaml" ] || fail "the packaged default config is missing"

# 4. A config with a bad can: section is refused before anything is written.
r=$work/badcfg
new_root "$r"
printf 'can:\n  bitrate: 5000000\n' > "$work/bad.yaml"
before=$(snapshot "$r")
if "$ROOT/tools/pecman" flash --root "$r" --deb "$deb" --config "$work/bad.yaml" 2> "$work/bad.err"; then
  fail "flash accepted can.bitrate 5000000"
fi
grep -q 'can.bitrate' "$work/bad.err" || fail "the error does not name can.bitrate: $(cat "$work/bad.err")"
[ "$(snapshot "$r")" = "$before" ] || fail "a refused flash changed $r"

[ $fails -eq 0 ] && echo "deploy.root: PASS"
[ $fails -eq 0 ]
