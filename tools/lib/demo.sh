# `pecman demo`: the one-command full-system demo (docs/DEMO.md).
#
# Installs what is missing (setup), builds the processes and the launcher
# (build/host), then runs tools/demo's pecman-demo: pecman-world,
# pecman-central and per robot pecman-onboard + pecman-motor-sim as separate
# processes over loopback DDS on a private domain; outputs in out/demo/
# (metrics.json, demo.png, demo.mp4, logs/). Options go to pecman-demo
# (`./tools/pecman demo --help`), e.g. --robots 2 --time-limit 120 --headless.

pecman_demo() {
  local a defaults=(--repo "$ROOT" --out "$ROOT/out/demo")
  for a in "$@"; do
    if [ "$a" = "--help" ] || [ "$a" = "-h" ]; then
      [ -x "$ROOT/build/host/bin/pecman-demo" ] && exec "$ROOT/build/host/bin/pecman-demo" --help
    fi
    case "$a" in --out|--out=*) defaults=(--repo "$ROOT") ;; esac
  done
  pecman_setup
  pecman_build_demo host
  log "running the full-system demo (Ctrl-C stops every process cleanly)"
  # exec: Ctrl-C reaches pecman-demo, which stops its children in order.
  exec "$ROOT/build/host/bin/pecman-demo" "${defaults[@]}" "$@"
}

# Builds only what the demo runs (faster than the whole tree on 2 cores).
pecman_build_demo() {
  local preset=${1:-host}
  if [ ! -f "$ROOT/build/$preset/build.ninja" ]; then
    cmake --preset "$preset" >/dev/null || die "cmake configure ($preset) failed"
  fi
  cmake --build --preset "$preset" -j "$(nproc 2>/dev/null || echo 2)" --target pecman-demo \
    || die "build ($preset) of pecman-demo failed"
}
