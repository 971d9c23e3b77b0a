#!/usr/bin/env bash
# expect_rc.sh RC COMMAND...: run COMMAND, pass iff it exits with exactly RC
# (for harness self-tests: a failing scenario must be reported as failing).
want=$1
shift
"$@"
rc=$?
if [ "$rc" -ne "$want" ]; then
  echo "expect_rc: '$*' exited $rc, expected $want" >&2
  exit 1
fi
echo "expect_rc: exit code $rc as expected"
