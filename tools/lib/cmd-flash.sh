# `pecman flash`: put the pecman-onboard .deb on a robot (sourced by tools/pecman).
#
#   ./tools/pecman flash --host USER@ROBOT [--port N] [--identity KEY] [-o SSH_OPTION]...
#                        [--config FILE] [--deb FILE] [--no-enable] [--no-start] [--dry-run]
#   ./tools/pecman flash --root DIR [--config FILE] [--deb FILE] [--no-enable] [--dry-run]
#
# --host: one SSH connection streams a tar of {the .deb, the config,
#   cross/deploy/pecman-install.sh} to a fresh temporary directory on the
#   robot, runs the script there (dpkg -i, config, systemctl enable + restart;
#   sudo must not ask for a password) and removes the directory.
# --root: installs into a mounted root file system (e.g. the SD card's
#   rootfs partition): files unpacked with dpkg-deb -x, the unit enabled by
#   its wants/ symlink. With --host too, DIR is on the remote machine.
# --deb: default = the newest build/aarch64/pecman-onboard_*_arm64.deb,
#   built with `./tools/pecman cross` first if there is none.
# --config: checked with pecman-can-setup --check before anything is copied.
# --dry-run: print every step (local and remote) and change nothing.

flash_usage() { sed -n '3,/^$/p' "$ROOT/tools/lib/cmd-flash.sh" | sed '$d; s/^# \{0,1\}//'; }

flash_find_deb() {
  local d
  d=$(ls -t "$ROOT"/build/aarch64/pecman-onboard_*_arm64.deb 2>/dev/null | head -n 1 || true)
  printf '%s\n' "$d"
}

pecman_cmd() {
  local host="" root="" config="" deb="" dry=0 port="" ident="" ssh_opts=() inst_opts=()
  while [ $# -gt 0 ]; do
    case "$1" in
      --host) host=${2:?--host needs USER@ROBOT}; shift 2 ;;
      --root) root=${2:?--root needs a directory}; shift 2 ;;
      --config) config=${2:?--config needs a file}; shift 2 ;;
      --deb) deb=${2:?--deb needs a file}; shift 2 ;;
      --port) port=${2:?--port needs a number}; shift 2 ;;
      --identity|-i) ident=${2:?--identity needs a key file}; shift 2 ;;
      -o) ssh_opts+=(-o "${2:?-o needs an ssh option}"); shift 2 ;;
      --no-enable|--no-start) inst_opts+=("$1"); shift ;;
      --dry-run) dry=1; shift ;;
      -h|--help) flash_usage; return 0 ;;
      *) flash_usage >&2; die "flash: unknown argument '$1'" ;;
    esac
  done
  [ -n "$host" ] || [ -n "$root" ] || { flash_usage >&2; die "flash: give --host USER@ROBOT or --root DIR"; }
  [ -z "$port" ] || [[ "$port" =~ ^[0-9]+$ ]] || die "flash: --port: expected a number, got '$port'"

  if [ -z "$deb" ]; then
    deb=$(flash_find_deb)
    if [ -z "$deb" ]; then
      if [ $dry -eq 1 ]; then
        echo "+ ./tools/pecman cross    # no package in build/aarch64 yet"
        deb=$ROOT/build/aarch64/pecman-onboard_VERSION_arm64.deb
      else
        log "no package yet: running ./tools/pecman cross"
        "$ROOT/tools/pecman" cross || die "flash: building the package failed"
        deb=$(flash_find_deb)
        [ -n "$deb" ] || die "flash: ./tools/pecman cross made no build/aarch64/pecman-onboard_*_arm64.deb"
      fi
    fi
  fi
  [ $dry -eq 1 ] || [ -f "$deb" ] || die "flash: no such package: $deb"
  if [ -n "$config" ]; then
    [ -f "$config" ] || die "flash: no such config file: $config"
    sh "$ROOT/cross/debian/pecman-can-setup" --check "$config" || die "flash: $config: invalid can: section"
  fi
  log "package $(basename "$deb")${config:+, config $config}"

  if [ -z "$host" ]; then
    local args=(--root "$root" "${inst_opts[@]}")
    [ -n "$config" ] && args+=(--config "$config")
    [ $dry -eq 1 ] && args+=(--dry-run)
    if [ "$(id -u)" -ne 0 ] && [ $dry -eq 0 ] && [ ! -w "$root" ]; then
      as_root sh "$ROOT/cross/deploy/pecman-install.sh" "${args[@]}" "$deb"
    else
      sh "$ROOT/cross/deploy/pecman-install.sh" "${args[@]}" "$deb"
    fi
    return
  fi
  flash_ssh "$host" "$deb" "$config" "$root" "$dry" "$port" "$ident" "${#ssh_opts[@]}" \
    "${ssh_opts[@]}" "${inst_opts[@]}"
}

# flash_ssh HOST DEB CONFIG ROOT DRY PORT IDENT N SSH_OPT*N INSTALL_OPT...
flash_ssh() {
  local host=$1 deb=$2 config=$3 root=$4 dry=$5 port=$6 ident=$7 n=$8
  shift 8
  local ssh=(ssh -o BatchMode=yes -o ConnectTimeout=15 "${@:1:$n}")
  shift "$n"
  [ -n "$port" ] && ssh+=(-p "$port")
  [ -n "$ident" ] && ssh+=(-i "$ident")
  # The remote command: unpack into a private temp dir, install, clean up.
  # (Arguments are single words: options, $d paths, and a quoted --root.)
  local rargs="$*" remote
  [ -n "$root" ] && rargs+=" --root '${root//\'/}'"
  [ -n "$config" ] && rargs+=' --config "$d/onboard.yaml"'
  remote='d=$(mktemp -d /tmp/pecman-flash.XXXXXX) && tar -C "$d" -xf - &&'
  remote+=" sh \"\$d/pecman-install.sh\" $rargs \"\$d/$(basename "$deb")\"; rc=\$?;"
  remote+=' rm -rf "$d"; exit $rc'
  if [ "$dry" -eq 1 ]; then
    echo "+ tar -c {$(basename "$deb")${config:+, onboard.yaml}, pecman-install.sh} | ${ssh[*]} $host '$remote'"
    echo "  remote steps (pecman-install.sh --dry-run):"
    local dargs=("$@")
    [ -n "$root" ] && dargs+=(--root "$root")
    [ -n "$config" ] && dargs+=(--config /tmp/pecman-flash.XXXXXX/onboard.yaml)
    sh "$ROOT/cross/deploy/pecman-install.sh" "${dargs[@]}" --dry-run \
      "/tmp/pecman-flash.XXXXXX/$(basename "$deb")" | sed 's/^/  /'
    return 0
  fi
  local stage
  stage=$(mktemp -d)
  # shellcheck disable=SC2064
  trap "rm -rf '$stage'" EXIT
  cp "$deb" "$ROOT/cross/deploy/pecman-install.sh" "$stage/"
  [ -n "$config" ] && cp "$config" "$stage/onboard.yaml"
  log "installing on $host"
  tar -C "$stage" -cf - . | "${ssh[@]}" "$host" "$remote" || die "flash: installation on $host failed"
  rm -rf "$stage"
  log "done: $host"
}
