#!/usr/bin/env bash
# corridor_table.py turns pecman-sim corridor summaries into the rows of
# docs/COORDINATION.md's results table: run two short trials and check the
# row against the summary it came from.
set -euo pipefail
sim=$1 script=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$sim" corridor --agents 2 --trials 2 --policy king --seed 3 --out "$dir" --quiet >/dev/null
table=$("$script" "$dir/summary.json")
echo "$table"
row=$(echo "$table" | sed -n 3p)
want=$(python3 - "$dir/summary.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
a = d["aggregate"]
print(f"| King (Phase 4) | {a['trials']} | {100 * a['success_rate']:.0f} % | {100 * a['deadlock_rate']:.0f} % | {a['timeouts']} |")
PY
)
case "$row" in
  "$want"*) ;;
  *) echo "row '$row' does not start with '$want'" >&2; exit 1 ;;
esac
[ "$(echo "$table" | wc -l)" -eq 3 ] || { echo "expected header, rule and one row" >&2; exit 1; }
if "$script" "$dir/missing.json" 2>/dev/null; then echo "a missing summary must fail" >&2; exit 1; fi
echo ok
