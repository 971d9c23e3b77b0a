#!/usr/bin/env bash
# ctest deploy.ssh: `./tools/pecman flash --host` against a throwaway sshd on
# 127.0.0.1 (spare port, fresh host and user keys) playing the robot.
#
# The "robot" is this machine seen through a private mount namespace
# (`unshare -m`, so root is needed; otherwise the test is skipped, exit 77):
# /etc is a copy (the config lands there, and it holds the sshd privilege
# separation user), /run is private, and /usr/local/sbin (first on
# root's PATH) holds fake dpkg/systemctl/sudo that log their arguments, so
# the real system is never touched. sshd is the system's if installed, else
# Debian's openssh-server unpacked (apt-get download + dpkg-deb -x) into
# build/hil-cache/sshd. The test kills sshd on exit.
# usage: deploy_ssh_test.sh AARCH64_BUILD_DIR WORK_DIR
set -uo pipefail
HIL_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HIL_DIR/../.." && pwd)
build=$1 work=$2
UNIT=pecman-onboard.service
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
skip() { echo "SKIP: $*"; exit 77; }

[ "$(id -u)" -eq 0 ] || skip "needs root (private mount namespace for the fake robot)"
unshare -m true 2>/dev/null || skip "unshare -m does not work here"
debs=("$build"/pecman-onboard_*_arm64.deb)
[ -f "${debs[0]}" ] && [ ${#debs[@]} -eq 1 ] || { echo "FAIL: want one .deb in $build"; exit 1; }
deb=${debs[0]}
case "$work" in /run/*|/etc/*|/usr/local/sbin/*) echo "FAIL: WORK_DIR must not be under /run, /etc or /usr/local/sbin"; exit 1 ;; esac
rm -rf "$work"
mkdir -p "$work"/{fake,keys}

# --- sshd: the system's, or Debian's unpacked into the cache ---------------
sshd_dir=$ROOT/build/hil-cache/sshd
sshd_env=()
locate_sshd() {
  if [ -x /usr/sbin/sshd ]; then SSHD=/usr/sbin/sshd; return 0; fi
  SSHD=$sshd_dir/root/usr/sbin/sshd
  if [ ! -x "$SSHD" ]; then
    echo "unpacking openssh-server (not installed) into $sshd_dir"
    rm -rf "$sshd_dir"; mkdir -p "$sshd_dir/debs"
    (cd "$sshd_dir/debs" && apt-get download -q -o APT::Sandbox::User=root openssh-server >/dev/null) ||
      return 1
    dpkg-deb -x "$sshd_dir"/debs/openssh-server_*.deb "$sshd_dir/root" || return 1
  fi
  # Libraries openssh-server pulls in that a minimal system may lack.
  local libdir=$sshd_dir/root/usr/lib/x86_64-linux-gnu missing pkg
  for _ in 1 2 3; do
    missing=$(LD_LIBRARY_PATH=$libdir ldd "$SSHD" | awk '/not found/ {print $1}')
    [ -z "$missing" ] && break
    for lib in $missing; do
      case "$lib" in
        libwrap.so.0) pkg=libwrap0 ;; libnsl.so.2) pkg=libnsl2 ;; libtirpc.so.3) pkg=libtirpc3 ;;
        *) echo "sshd needs $lib: unknown package"; return 1 ;;
      esac
      (cd "$sshd_dir/debs" && apt-get download -q -o APT::Sandbox::User=root "$pkg" >/dev/null) || return 1
      dpkg-deb -x "$sshd_dir"/debs/"$pkg"_*.deb "$sshd_dir/root" || return 1
    done
  done
  [ -z "$missing" ] || return 1
  sshd_env=(LD_LIBRARY_PATH="$sshd_dir/root/usr/lib/x86_64-linux-gnu:$sshd_dir/root/lib/x86_64-linux-gnu")
}
locate_sshd || { echo "FAIL: no sshd (apt-get download openssh-server failed)"; exit 1; }
echo "sshd: $SSHD"

# --- the fake robot ----------------------------------------------------------
log=$work/robot.log
for cmd in dpkg systemctl; do
  cat > "$work/fake/$cmd" <<EOF
#!/bin/sh
echo "$cmd \$*" >> "$log"
[ -e "$work/fail-$cmd" ] && exit 1
if [ "$cmd" = dpkg ] && [ "\$1" = -i ]; then
  echo "sha256 \$(sha256sum "\$2" | cut -d' ' -f1) package \$(dpkg-deb -f "\$2" Package)" >> "$log"
fi
exit 0
EOF
done
printf '#!/bin/sh\necho "sudo $*" >> "%s"\nexec "$@"\n' "$log" > "$work/fake/sudo"
chmod +x "$work"/fake/*
cp -a /etc "$work/etc"
grep -q '^sshd:' "$work/etc/passwd" ||
  echo 'sshd:x:64999:65534:privsep:/run/sshd:/usr/sbin/nologin' >> "$work/etc/passwd"
ssh-keygen -q -t ed25519 -N '' -C hil-host -f "$work/keys/host" || exit 1
ssh-keygen -q -t ed25519 -N '' -C hil-user -f "$work/keys/user" || exit 1
cp "$work/keys/user.pub" "$work/keys/authorized_keys"

port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
cat > "$work/sshd_config" <<EOF
Port $port
ListenAddress 127.0.0.1
HostKey $work/keys/host
AuthorizedKeysFile $work/keys/authorized_keys
PidFile $work/sshd.pid
UsePAM no
StrictModes no
PermitRootLogin prohibit-password
PasswordAuthentication no
KbdInteractiveAuthentication no
LogLevel VERBOSE
EOF
unshare -m sh -c "mount --bind '$work/etc' /etc && mount -t tmpfs tmpfs /run && mkdir -m 755 /run/sshd &&
  mount --bind '$work/fake' /usr/local/sbin &&
  exec env ${sshd_env[*]} '$SSHD' -D -e -f '$work/sshd_config'" 2> "$work/sshd.log" &
sshd_pid=$!
cleanup() {
  kill "$sshd_pid" 2>/dev/null
  wait "$sshd_pid" 2>/dev/null
  kill -0 "$sshd_pid" 2>/dev/null && echo "WARNING: sshd $sshd_pid still running"
}
trap cleanup EXIT

ssh_opts=(-o UserKnownHostsFile="$work/known_hosts" -o StrictHostKeyChecking=accept-new
          -o LogLevel=ERROR)
robot() { ssh -p "$port" -i "$work/keys/user" -o BatchMode=yes "${ssh_opts[@]}" root@127.0.0.1 "$@"; }
for _ in $(seq 50); do robot true 2>/dev/null && break; sleep 0.2; done
robot true || { echo "FAIL: sshd on port $port not reachable"; cat "$work/sshd.log"; exit 1; }
# Safety: the robot's dpkg/systemctl must be the fakes before anything runs.
for cmd in dpkg systemctl; do
  [ "$(robot "command -v $cmd")" = /usr/local/sbin/$cmd ] ||
    { echo "FAIL: remote $cmd is not the fake; not flashing"; exit 1; }
done

flash() {
  "$ROOT/tools/pecman" flash --host root@127.0.0.1 --port "$port" --identity "$work/keys/user" \
    -o "UserKnownHostsFile=$work/known_hosts" -o StrictHostKeyChecking=accept-new --deb "$deb" "$@"
}
cfg=$work/robot3.yaml
printf 'can:\n  interface: can0\n  bitrate: 1000000\nrobot:\n  id: 3\n' > "$cfg"

# 1. Dry run: prints, connects to nothing, installs nothing.
out=$(flash --config "$cfg" --dry-run 2>&1) || fail "dry run failed: $out"
echo "$out"
grep -q "^  + dpkg -i /tmp/pecman-flash.XXXXXX/$(basename "$deb")$" <<< "$out" || fail "dry run lacks dpkg -i"
grep -q "^  + systemctl enable $UNIT$" <<< "$out" || fail "dry run lacks systemctl enable"
[ ! -e "$log" ] || fail "dry run ran commands on the robot: $(cat "$log")"

# 2. The real thing. (The robot's /tmp is this machine's: remember what
# pecman-flash.* directories exist to spot a left-over one.)
tmp_before=$(ls -d /tmp/pecman-flash.* 2>/dev/null | sort)
flash --config "$cfg" || fail "flash --host failed"
echo "--- robot log"; cat "$log"
got=$(grep -v '^sha256 ' "$log" | sed 's|/tmp/pecman-flash\.[A-Za-z0-9]*/|/TMP/|')
want="dpkg -i /TMP/$(basename "$deb")
systemctl daemon-reload
systemctl enable $UNIT
systemctl restart $UNIT"
[ "$got" = "$want" ] || fail "robot commands differ; want:"$'\n'"$want"
grep -q "^sha256 $(sha256sum "$deb" | cut -d' ' -f1) package pecman-onboard$" "$log" ||
  fail "the .deb the robot got differs from $deb"
cmp -s "$cfg" "$work/etc/pecman/onboard.yaml" || fail "robot /etc/pecman/onboard.yaml is not the --config file"
tmp_after=$(ls -d /tmp/pecman-flash.* 2>/dev/null | sort)
[ "$tmp_after" = "$tmp_before" ] || fail "remote temp directory left: $(comm -13 <(echo "$tmp_before") <(echo "$tmp_after"))"

# 3. --host with --root: the SD card is mounted on the remote machine.
rm -f "$log"
mkdir -p "$work/remote-sd"/{etc,usr}
flash --root "$work/remote-sd" || fail "flash --host --root failed"
[ -f "$work/remote-sd/usr/lib/systemd/system/$UNIT" ] || fail "remote --root: unit not installed"
[ -L "$work/remote-sd/etc/systemd/system/multi-user.target.wants/$UNIT" ] || fail "remote --root: not enabled"
[ ! -e "$log" ] || fail "remote --root ran dpkg/systemctl: $(cat "$log")"

# 4. A failing step on the robot fails the flash.
touch "$work/fail-dpkg"
if flash 2>/dev/null; then fail "flash succeeded although dpkg -i failed on the robot"; fi
rm -f "$work/fail-dpkg"

cleanup
trap - EXIT
kill -0 "$sshd_pid" 2>/dev/null && fail "sshd still running after cleanup"
[ $fails -eq 0 ] && echo "deploy.ssh: PASS"
[ $fails -eq 0 ]
