#!/usr/bin/env bash
# `pecman setup` names each missing package once, however many parts list it
# (issue 13): pecman_install from tools/lib/common.sh with dpkg-query stubbed
# to report nothing installed and apt-get replaced by a recorder.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/bin"
printf '#!/bin/sh\nexit 1\n' > "$work/bin/dpkg-query"
chmod +x "$work/bin/dpkg-query"
export PATH="$work/bin:$PATH"
# shellcheck source=tools/lib/common.sh
source "$ROOT/tools/lib/common.sh"
as_root() { printf '%s\n' "$*" >> "$work/apt.log"; }
pecman_install a b a c b 2> "$work/log"
want='pecman: installing Debian packages: a b c'
got=$(cat "$work/log")
[ "$got" = "$want" ] || { echo "FAIL: printed '$got', want '$want'"; exit 1; }
grep -q -- 'install -y -qq --no-install-recommends a b c$' "$work/apt.log" ||
  { echo "FAIL: apt-get was asked for: $(tail -1 "$work/apt.log")"; exit 1; }
# The real list: every package once.
pecman_setup 2> "$work/log"
dups=$(sed 's/^pecman: installing Debian packages: //' "$work/log" | tr ' ' '\n' | sort | uniq -d)
[ -z "$dups" ] || { echo "FAIL: listed more than once: $dups"; exit 1; }
echo "setup_packages: 1 passed, 0 failed"
