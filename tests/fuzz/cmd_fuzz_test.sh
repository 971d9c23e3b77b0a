#!/usr/bin/env bash
# Test of tools/lib/cmd-fuzz.sh (`pecman fuzz`) with fake fuzzers: its exit
# status must be 0 only when every fuzzer exited 0 and left no artifact
# (issue 18: a fuzzer that exited non-zero without an artifact passed).
#
#   cmd_fuzz_test.sh REPO_ROOT
#
# Builds a throw-away tree (build/fuzz/bin/pecman-fuzz-fake, its seed folder
# and flags file)
# in a temporary directory, sources common.sh and cmd-fuzz.sh against it and
# runs `pecman_cmd --no-build` once per case. No compiler, no libFuzzer.
set -euo pipefail

repo=${1:?usage: cmd_fuzz_test.sh REPO_ROOT}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/build/fuzz/bin" "$tmp/tests/fuzz/corpus/fake" "$tmp/tools/lib/packages.d"
echo seed >"$tmp/tests/fuzz/corpus/fake/seed"

# The fake fuzzer: libFuzzer's final stats, then what FAKE_MODE says.
cat >"$tmp/build/fuzz/bin/pecman-fuzz-fake" <<'FAKE'
#!/usr/bin/env bash
prefix=
for a in "$@"; do case "$a" in -artifact_prefix=*) prefix=${a#-artifact_prefix=} ;; esac; done
echo "args: $*"
echo "#2 DONE cov: 7 ft: 9 corp: 1/4b"
echo "stat::number_of_executed_units: 1234"
echo "stat::average_exec_per_sec: 617"
case "$FAKE_MODE" in
  ok) exit 0 ;;
  artifact) echo crash >"${prefix}crash-0"; exit 1 ;;
  artifact_rc0) echo crash >"${prefix}crash-0"; exit 0 ;;
  exit1) exit 1 ;;
  signal) kill -KILL $$ ;;
esac
FAKE
chmod +x "$tmp/build/fuzz/bin/pecman-fuzz-fake"
# The target's own flags (CMake writes them for pecman_add_fuzz_target FLAGS).
mkdir -p "$tmp/build/fuzz/tests/fuzz"
printf -- '-max_len=77\n-len_control=0\n' >"$tmp/build/fuzz/tests/fuzz/fake.flags"

# run_case MODE WANT_RC: pecman fuzz in a subshell (die exits), with ROOT = tmp.
failures=0
run_case() {
  local mode=$1 want=$2 got=0
  (
    ROOT=$tmp
    # shellcheck source=tools/lib/common.sh
    source "$repo/tools/lib/common.sh"
    # shellcheck source=tools/lib/cmd-fuzz.sh
    source "$repo/tools/lib/cmd-fuzz.sh"
    FAKE_MODE=$mode pecman_cmd --no-build --seconds 1
  ) >"$tmp/out-$mode.txt" 2>&1 || got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL: fake fuzzer '$mode': pecman fuzz exited $got, expected $want; its output:"
    sed 's/^/  | /' "$tmp/out-$mode.txt"
    failures=$((failures + 1))
  else
    echo "ok: fake fuzzer '$mode': exit $got"
  fi
}

export FAKE_MODE
run_case ok 0
run_case artifact 1
run_case artifact_rc0 1
run_case exit1 1
run_case signal 1
# The summary names the exit status of a fuzzer that stopped without an artifact.
grep -q "fake: the fuzzer exited with status 1" "$tmp/out-exit1.txt" || {
  echo "FAIL: no 'exited with status 1' message for the exit1 case"
  failures=$((failures + 1))
}
grep -qE "^fake +1234 +617 +[0-9.]+ +[0-9?]+ +7 +9 " "$tmp/out-ok.txt" || {
  echo "FAIL: the summary line lacks the fake's executions and exec/s"
  sed 's/^/  | /' "$tmp/out-ok.txt"
  failures=$((failures + 1))
}
grep -q -- "-max_len=77 -len_control=0 " "$tmp/out/fuzz/fake/log.txt" || {
  echo "FAIL: the target's flags file was not passed to the fuzzer"
  failures=$((failures + 1))
}
[ "$failures" -eq 0 ] || exit 1
echo "cmd_fuzz_test: all cases passed"
