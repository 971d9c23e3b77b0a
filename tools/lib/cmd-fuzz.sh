# `pecman fuzz`: build the libFuzzer targets (preset fuzz: clang-14, ASan +
# UBSan) and run each for a while (sourced by tools/pecman).
#
#   ./tools/pecman fuzz [--seconds N] [--target NAME]... [--jobs J] [--no-build] [--list]
#
#   --seconds N    run time per target (default 60)
#   --target NAME  only this target (repeatable; default: every pecman-fuzz-*)
#   --jobs J       targets run at the same time (default 1; each uses one core)
#   --no-build     use build/fuzz as it is
#   --list         print the target names and exit
#
# Seeds come from tests/fuzz/corpus/<target>/ and tests/fuzz/regressions/<target>/
# (read only; a <base>_deep target reads <base>'s too); what libFuzzer learns
# goes to out/fuzz/<target>/corpus/, crashing inputs to out/fuzz/<target>/artifacts/
# (copy them to tests/fuzz/regressions/<target>/ with the fix), the log to
# out/fuzz/<target>/log.txt. Prints executions, exec/s (per wall second), CPU
# seconds, executions per CPU second, coverage and findings per target; exit
# status 1 if any target found something or any fuzzer exited non-zero (with
# or without an artifact). See docs/RELIABILITY.md "Fuzzing".

_fuzz_stat() {  # _fuzz_stat LOG NAME: value of libFuzzer's final "stat::NAME: V"
  sed -n "s/^stat::$2: *//p" "$1" | tail -n 1 || true
}

_fuzz_run_one() {  # _fuzz_run_one NAME SECONDS
  local name=$1 secs=$2 bin="$ROOT/build/fuzz/bin/pecman-fuzz-$1" out="$ROOT/out/fuzz/$1"
  mkdir -p "$out/corpus" "$out/artifacts"
  # A <base>_deep target shares <base>'s seeds and regressions (tests/fuzz/CMakeLists.txt).
  local base=${name%_deep} d
  local seeds=("$ROOT/tests/fuzz/corpus/$base") regressions=("$base")
  [ "$base" != "$name" ] && regressions+=("$name")
  for d in "${regressions[@]}"; do
    [ -d "$ROOT/tests/fuzz/regressions/$d" ] && seeds+=("$ROOT/tests/fuzz/regressions/$d")
  done
  # -timeout: one input may take 30 s at most (a hang is a finding; legitimately
  # heavy inputs such as a 100 km x 100 km walls map take ~2 s under ASan, and
  # 10 s flagged them on the loaded 2-core host);
  # -rss_limit_mb: a run above 2 GiB is a finding (memory blow-up).
  # The target's own flags (pecman_add_fuzz_target FLAGS, e.g. -max_len) come
  # from build/fuzz/tests/fuzz/<target>.flags, one per line.
  local rc=0 flags=() f TIMEFORMAT='%3U %3S'
  if [ -f "$ROOT/build/fuzz/tests/fuzz/$name.flags" ]; then
    while IFS= read -r f; do [ -n "$f" ] && flags+=("$f"); done <"$ROOT/build/fuzz/tests/fuzz/$name.flags"
  fi
  # CPU seconds (user, system) go to $out/cpu: exec per CPU second is what
  # compares across loads (libFuzzer's exec/s is per wall second).
  { time nice -n 10 "$bin" -max_total_time="$secs" -print_final_stats=1 -timeout=30 -rss_limit_mb=2048 \
      "${flags[@]}" -artifact_prefix="$out/artifacts/" "$out/corpus" "${seeds[@]}" >"$out/log.txt" 2>&1 \
      || rc=$?; } 2>"$out/cpu"
  echo "$rc" >"$out/rc"
}

_fuzz_report() {  # _fuzz_report NAME: one summary line
  local name=$1 out="$ROOT/out/fuzz/$1" log="$ROOT/out/fuzz/$1/log.txt"
  local execs rate cov ft corp findings rc cpu per_cpu
  execs=$(_fuzz_stat "$log" number_of_executed_units)
  rate=$(_fuzz_stat "$log" average_exec_per_sec)
  cpu=$(awk 'NF == 2 && $1 ~ /^[0-9.]+$/ { printf "%.1f", $1 + $2 }' "$out/cpu" 2>/dev/null || true)
  per_cpu=$(awk -v e="${execs:-0}" -v c="${cpu:-0}" 'BEGIN { if (c > 0 && e > 0) printf "%d", e / c }')
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n 1 | cut -d' ' -f2 || true)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -n 1 | cut -d' ' -f2 || true)
  corp=$(find "$out/corpus" -type f | wc -l)
  findings=$(find "$out/artifacts" -type f | wc -l)
  rc=$(cat "$out/rc" 2>/dev/null || echo '?')
  printf '%-16s %12s %8s %8s %10s %6s %7s %7s %9s %4s\n' "$name" "${execs:-?}" "${rate:-?}" "${cpu:-?}" \
    "${per_cpu:-?}" "${cov:-?}" "${ft:-?}" "$corp" "$findings" "$rc"
}

pecman_cmd() {
  local secs=60 jobs=1 build=1 list=0 names=() n
  while [ $# -gt 0 ]; do
    case "$1" in
      --seconds) secs=${2:?--seconds needs a number}; shift 2 ;;
      --target) names+=("${2:?--target needs a name}"); shift 2 ;;
      --jobs) jobs=${2:?--jobs needs a number}; shift 2 ;;
      --no-build) build=0; shift ;;
      --list) list=1; shift ;;
      -h|--help) sed -n '3,19p' "$ROOT/tools/lib/cmd-fuzz.sh" | sed 's/^# \{0,1\}//'; return 0 ;;
      *) die "fuzz: unknown option '$1' (see ./tools/pecman fuzz --help)" ;;
    esac
  done
  case "$secs" in ''|*[!0-9]*) die "fuzz: --seconds expects a whole number of seconds, got '$secs'" ;; esac
  case "$jobs" in ''|0|*[!0-9]*) die "fuzz: --jobs expects a positive whole number, got '$jobs'" ;; esac
  if [ $build -eq 1 ]; then
    pecman_setup
    pecman_build fuzz
  fi
  local all=()
  for n in "$ROOT"/build/fuzz/bin/pecman-fuzz-*; do
    [ -x "$n" ] && all+=("$(basename "$n" | sed 's/^pecman-fuzz-//')")
  done
  [ ${#all[@]} -gt 0 ] || die "fuzz: no targets in build/fuzz/bin (build with ./tools/pecman build fuzz)"
  if [ $list -eq 1 ]; then printf '%s\n' "${all[@]}"; return 0; fi
  [ ${#names[@]} -eq 0 ] && names=("${all[@]}")
  for n in "${names[@]}"; do
    [ -x "$ROOT/build/fuzz/bin/pecman-fuzz-$n" ] || die "fuzz: unknown target '$n' (have: ${all[*]})"
    rm -rf "$ROOT/out/fuzz/$n/artifacts" "$ROOT/out/fuzz/$n/rc"
  done
  log "fuzzing ${#names[@]} target(s) for ${secs} s each, $jobs at a time; logs in out/fuzz/<target>/"
  local running=0
  for n in "${names[@]}"; do
    _fuzz_run_one "$n" "$secs" &
    running=$((running + 1))
    if [ $running -ge "$jobs" ]; then wait -n || true; running=$((running - 1)); fi
  done
  wait || true
  printf '%-16s %12s %8s %8s %10s %6s %7s %7s %9s %4s\n' target executions exec/s 'cpu s' exec/cpu-s cov ft \
    corpus findings rc
  local rc=0 frc
  for n in "${names[@]}"; do
    _fuzz_report "$n"
    if [ -n "$(find "$ROOT/out/fuzz/$n/artifacts" -type f)" ]; then
      rc=1
      find "$ROOT/out/fuzz/$n/artifacts" -type f -printf 'pecman: fuzz: finding %p\n' >&2
    fi
    # A fuzzer that stops early without writing an artifact (killed by the OOM
    # killer or a signal, a bad flag, a crash in libFuzzer itself) is a failure
    # too: libFuzzer exits 0 only when -max_total_time ran out with no finding.
    frc=$(cat "$ROOT/out/fuzz/$n/rc" 2>/dev/null || echo 'missing')
    if [ "$frc" != 0 ]; then
      rc=1
      log "fuzz: $n: the fuzzer exited with status $frc (log: out/fuzz/$n/log.txt)"
    fi
  done
  return $rc
}
