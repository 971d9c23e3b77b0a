# `pecman test`: setup, build, ctest with every label that can run here.

pecman_test() {
  local sanitizers=0 args=()
  while [ $# -gt 0 ]; do
    case "$1" in
      --sanitizers) sanitizers=1 ;;
      *) args+=("$1") ;;
    esac
    shift
  done
  pecman_setup
  local presets=(host)
  [ $sanitizers -eq 1 ] && presets=(asan tsan)
  local rc=0 preset
  for preset in "${presets[@]}"; do
    pecman_build "$preset"
    log "running tests ($preset)"
    local jobs
    jobs=$(nproc 2>/dev/null || echo 2)
    if ! ctest --preset "$preset" -j "$jobs" --timeout 1200 "${args[@]}"; then
      rc=1
    fi
  done
  return $rc
}
