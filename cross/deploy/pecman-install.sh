#!/bin/sh
# pecman-install.sh: install the pecman-onboard .deb on the machine this runs
# on (the robot, reached by `./tools/pecman flash --host`), or into a mounted
# root file system (an SD card, `--root`). POSIX sh: runs on Raspberry Pi OS
# (dash) and busybox.
#
# usage: pecman-install.sh [--root DIR] [--config FILE] [--no-enable]
#                          [--no-start] [--dry-run] DEB
#   (system)  dpkg -i DEB; install FILE as /etc/pecman/onboard.yaml;
#             systemctl daemon-reload, enable, restart pecman-onboard.service
#             (sudo is used when not root; it must not ask for a password).
#   --root    dpkg-deb -x DEB DIR (files only: no maintainer scripts, the
#             package is not registered with DIR's dpkg); FILE into
#             DIR/etc/pecman; the [Install] WantedBy= symlinks under
#             DIR/etc/systemd/system (what `systemctl enable` creates); a copy
#             of DEB in DIR/var/cache/pecman/ for `dpkg -i` on the robot later.
#   --dry-run print every step ("+ command") and change nothing.
# Exit: 0 ok, 2 usage, 1 a step failed (the step is printed).
set -eu

UNIT=pecman-onboard.service
root="" config="" enable=1 start=1 dry=0 deb=""
while [ $# -gt 0 ]; do
  case "$1" in
    --root) root=${2:?--root needs a directory}; shift 2 ;;
    --config) config=${2:?--config needs a file}; shift 2 ;;
    --no-enable) enable=0; start=0; shift ;;
    --no-start) start=0; shift ;;
    --dry-run) dry=1; shift ;;
    -*) echo "pecman-install: unknown option '$1'" >&2; exit 2 ;;
    *) [ -z "$deb" ] || { echo "pecman-install: one .deb only" >&2; exit 2; }; deb=$1; shift ;;
  esac
done
[ -n "$deb" ] || { echo "usage: pecman-install.sh [--root DIR] [--config FILE] [--no-enable] [--no-start] [--dry-run] DEB" >&2; exit 2; }

step() {
  echo "+ $*"
  [ "$dry" -eq 1 ] && return 0
  "$@" || { echo "pecman-install: step failed: $*" >&2; exit 1; }
}

if [ "$dry" -eq 0 ]; then
  [ -f "$deb" ] || { echo "pecman-install: no such package: $deb" >&2; exit 1; }
  [ -z "$config" ] || [ -f "$config" ] || { echo "pecman-install: no such config: $config" >&2; exit 1; }
fi

# wanted_by UNITFILE: the targets of its [Install] WantedBy= lines.
wanted_by() {
  awk '/^\[/ { sec = $0; next }
       sec == "[Install]" && /^WantedBy=/ { sub(/^WantedBy=/, ""); print }' "$1" | tr ' ' '\n' |
    sed '/^$/d'
}

if [ -n "$root" ]; then
  [ "$dry" -eq 1 ] || [ -d "$root" ] || { echo "pecman-install: --root $root is not a directory" >&2; exit 1; }
  [ "$dry" -eq 1 ] || [ -d "$root/etc" ] ||
    echo "pecman-install: warning: $root/etc missing; is $root really a root file system?" >&2
  step dpkg-deb -x "$deb" "$root"
  if [ -n "$config" ]; then
    step install -D -m 0644 "$config" "$root/etc/pecman/onboard.yaml"
  fi
  if [ "$enable" -eq 1 ]; then
    unitfile=$root/usr/lib/systemd/system/$UNIT
    if [ "$dry" -eq 1 ] && [ ! -f "$unitfile" ]; then
      targets=multi-user.target  # what the packaged unit says; not extracted in a dry run
    else
      targets=$(wanted_by "$unitfile")
      [ -n "$targets" ] || { echo "pecman-install: $unitfile has no WantedBy=" >&2; exit 1; }
    fi
    for t in $targets; do
      step mkdir -p "$root/etc/systemd/system/$t.wants"
      step ln -sfn "/usr/lib/systemd/system/$UNIT" "$root/etc/systemd/system/$t.wants/$UNIT"
    done
  fi
  step install -D -m 0644 "$deb" "$root/var/cache/pecman/$(basename "$deb")"
  if [ "$dry" -eq 1 ]; then
    echo "pecman-install: dry run, nothing changed"
  else
    echo "pecman-install: installed into $root; on the robot, 'sudo dpkg -i" \
         "/var/cache/pecman/$(basename "$deb")' registers the package with dpkg (optional)"
  fi
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo -n"
step $SUDO dpkg -i "$deb"
if [ -n "$config" ]; then
  step $SUDO install -D -m 0644 "$config" /etc/pecman/onboard.yaml
fi
step $SUDO systemctl daemon-reload
if [ "$enable" -eq 1 ]; then
  step $SUDO systemctl enable "$UNIT"
fi
if [ "$start" -eq 1 ]; then
  step $SUDO systemctl restart "$UNIT"
fi
if [ "$dry" -eq 1 ]; then
  echo "pecman-install: dry run, nothing changed"
else
  echo "pecman-install: done ($(hostname))"
fi
