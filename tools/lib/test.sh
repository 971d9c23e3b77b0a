# `pecman test`: setup, build, ctest with every label that can run here.
#
#   ./tools/pecman test [--sanitizers | --ci-sanitizers] [ctest args]
#
#   (default)          the host preset, every test
#   --sanitizers       the asan and tsan presets, every test (long: two full builds)
#   --ci-sanitizers    after the host run, the CI sanitizer subset below
# With CI=true in the environment (CI's .ci/run), the subset runs after the
# host tests as if --ci-sanitizers was given (PECMAN_CI_SANITIZERS=0 turns it
# off). See docs/RELIABILITY.md "Sanitizers" for what it covers and costs.

# The CI subset. ASan + UBSan: every unit test and every fuzz corpus replay
# (test executables defined under tests/unit, label unit or fuzz). TSan: the
# tests whose code runs threads (fleet delta log and server, onboard rings,
# CAN receive loop, control loop, the in-process fleet server under bad input).
# Only these executables (and what they link) are built in build/asan and
# build/tsan; tests of executables that were not built are not run.
PECMAN_TSAN_CI_TARGETS=(fleet_test fleet_shutdown_test fleet_bad_input_test onboard_core_test
                        can_driver_test onboard_app_test)
PECMAN_TSAN_CI_LABELS='^(unit|integration)$'
PECMAN_ASAN_CI_LABELS='^(unit|fuzz)$'

_pecman_unit_test_targets() {  # every test executable defined under tests/unit
  grep -rhoE 'pecman_add_(dds_)?test\([a-z0-9_]+' "$ROOT/tests/unit" --include=CMakeLists.txt |
    sed 's/.*(//' | sort -u
}

# _pecman_ctest_subset PRESET LABELS TARGET...: configure (once), build only
# TARGETs, run the tests with a matching label.
_pecman_ctest_subset() {
  local preset=$1 labels=$2 jobs start
  shift 2
  jobs=$(nproc 2>/dev/null || echo 2)
  start=$(date +%s)
  if [ ! -f "$ROOT/build/$preset/build.ninja" ]; then
    cmake --preset "$preset" >/dev/null || die "cmake configure ($preset) failed"
  fi
  # Only targets this configuration defines (some exist only with optional parts).
  local known=() t
  for t in "$@"; do
    ninja -C "$ROOT/build/$preset" -t query "$t" >/dev/null 2>&1 && known+=("$t")
  done
  log "building the CI $preset subset: ${known[*]}"
  cmake --build --preset "$preset" -j "$jobs" --target "${known[@]}" || die "build ($preset subset) failed"
  local built=$(($(date +%s) - start)) rc=0 regex
  # Only the tests whose command is one of the built executables (script
  # tests with the same labels need binaries this subset does not build);
  # a subset that selects no test fails instead of passing empty.
  regex=$(ctest --preset "$preset" --show-only=json-v1 | python3 -c '
import json, os, re, sys
targets = set(sys.argv[1:])
names = [t["name"] for t in json.load(sys.stdin)["tests"]
         if t.get("command") and os.path.basename(t["command"][0]) in targets]
print("^(" + "|".join(re.escape(n) for n in names) + ")$" if names else "^$")' "${known[@]}")
  log "running the CI $preset subset (labels $labels)"
  ctest --preset "$preset" -j "$jobs" --timeout 1200 --no-tests=error -L "$labels" -R "$regex" || rc=1
  log "CI $preset subset: build ${built} s, tests $(($(date +%s) - start - built)) s, $([ $rc -eq 0 ] && echo passed || echo FAILED)"
  return $rc
}

pecman_test() {
  local sanitizers=0 ci_san=0 args=()
  if [ "${CI:-}" = true ] && [ "${PECMAN_CI_SANITIZERS:-1}" != 0 ]; then ci_san=1; fi
  while [ $# -gt 0 ]; do
    case "$1" in
      --sanitizers) sanitizers=1 ;;
      --ci-sanitizers) ci_san=1 ;;
      *) args+=("$1") ;;
    esac
    shift
  done
  pecman_setup
  local presets=(host)
  [ $sanitizers -eq 1 ] && presets=(asan tsan) && ci_san=0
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
  if [ $ci_san -eq 1 ]; then
    local unit_targets
    mapfile -t unit_targets < <(_pecman_unit_test_targets)
    _pecman_ctest_subset asan "$PECMAN_ASAN_CI_LABELS" "${unit_targets[@]}" pecman-fuzz-replay-all || rc=1
    _pecman_ctest_subset tsan "$PECMAN_TSAN_CI_LABELS" "${PECMAN_TSAN_CI_TARGETS[@]}" || rc=1
  fi
  return $rc
}
