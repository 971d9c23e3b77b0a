# `pecman hil`: run hardware-in-the-loop scenarios (sourced by tools/pecman).
#
#   ./tools/pecman hil [--mode auto|vm|native] [--no-build] [SCENARIO...]
#
# Builds what the scenarios run (vm: `pecman cross --no-package`, native:
# the host preset), prepares the harness (tests/hil/hil.sh setup) and runs
# the scenarios (default: every tests/hil/scenarios/*.sh except the harness
# self-tests selftest_*), one after the other. Run directories (console log,
# metrics.txt, artifacts/) land in build/hil-runs/<name>/. See docs/HIL.md.
# The same scenarios run under ctest with label hil (`pecman test -L hil`).

pecman_cmd() {
  local mode_opt=() build=1 names=() n rc=0 results=()
  while [ $# -gt 0 ]; do
    case "$1" in
      --mode) mode_opt=(--mode "${2:?--mode needs auto, vm or native}"); shift 2 ;;
      --no-build) build=0; shift ;;
      -h|--help) sed -n '3,11p' "$ROOT/tools/lib/cmd-hil.sh" | sed 's/^# \{0,1\}//'; return 0 ;;
      -*) die "hil: unknown option '$1'" ;;
      *) names+=("$1"); shift ;;
    esac
  done
  if [ ${#names[@]} -eq 0 ]; then
    for n in "$ROOT"/tests/hil/scenarios/*.sh; do
      n=$(basename "$n" .sh)
      case "$n" in selftest_*) ;; *) names+=("$n") ;; esac
    done
  fi
  local mode
  mode=$("$ROOT/tests/hil/hil.sh" mode "${mode_opt[1]:-}") || die "hil: cannot tell the mode"
  log "HIL mode: $mode"
  if [ $build -eq 1 ]; then
    if [ "$mode" = vm ]; then
      "$ROOT/tools/pecman" cross --no-package || die "hil: cross build failed"
    else
      pecman_setup; pecman_build host
    fi
  fi
  "$ROOT/tests/hil/hil.sh" setup --mode "$mode" || die "hil: setup failed"
  for n in "${names[@]}"; do
    if "$ROOT/tests/hil/hil.sh" run "$n" --mode "$mode" --native-bin-dir "$ROOT/build/host/bin"; then
      results+=("PASS $n")
    else
      results+=("FAIL $n (exit $?)"); rc=1
    fi
  done
  printf 'pecman: hil: %s\n' "${results[@]}" >&2
  return $rc
}
