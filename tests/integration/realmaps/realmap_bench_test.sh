#!/usr/bin/env bash
# realmap_bench.py end to end: a real map (every robot arrives: exit 0, one
# row, REPORT "met"), a map with no free space (the run is a failure, exit 1,
# the picker's reason in REPORT), --resume (nothing run again) and bad input.
set -euo pipefail
tool=$1 bin=$2 root=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

python3 "$tool" --bin-dir "$bin" --out "$work/ok" --seeds 1 --agents 2 --jobs 1 --no-render \
  --map "$root/tests/data/maps/bench/avz/avz.yaml" > "$work/ok.txt" || fail "avz run exit $? ($(cat "$work/ok.txt"))"
[ "$(wc -l < "$work/ok/trials.csv")" -eq 2 ] || fail "trials.csv: $(cat "$work/ok/trials.csv")"
grep -q '^avz,1,ok,1,' "$work/ok/trials.csv" || fail "avz row: $(cat "$work/ok/trials.csv")"
grep -q '| avz | 1 | 1 (100.0 %) | 0 |' "$work/ok/REPORT.md" || fail "REPORT row: $(cat "$work/ok/REPORT.md")"
grep -q 'target >= 99 %): met' "$work/ok/REPORT.md" || fail "REPORT verdict"
[ -f "$work/ok/runs/avz-1/summary.json" ] || fail "no summary.json"

# --report-only rebuilds the same REPORT.md from trials.csv.
cp "$work/ok/REPORT.md" "$work/report1.md"
python3 "$tool" --out "$work/ok" --agents 2 --report-only || fail "--report-only exit $?"
cmp -s "$work/ok/REPORT.md" "$work/report1.md" || fail "--report-only differs: $(diff "$work/report1.md" "$work/ok/REPORT.md")"

# The same again with --resume: nothing to run, the same report.
python3 "$tool" --bin-dir "$bin" --out "$work/ok" --seeds 1 --agents 2 --jobs 1 --no-render --resume \
  --map "$root/tests/data/maps/bench/avz/avz.yaml" > "$work/resume.txt" || fail "resume exit $?"
grep -q '0 runs to do (1 kept)' "$work/resume.txt" || fail "resume: $(cat "$work/resume.txt")"
[ "$(wc -l < "$work/ok/trials.csv")" -eq 2 ] || fail "resume duplicated rows: $(cat "$work/ok/trials.csv")"

# A 2 x 2 m map, every cell occupied: no start/goal pairs.
mkdir -p "$work/solid"
python3 - "$work/solid" <<'PY'
import sys
d = sys.argv[1]
open(f"{d}/solid.pgm", "wb").write(b"P5\n20 20\n255\n" + bytes(400))
open(f"{d}/solid.yaml", "w").write("image: solid.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                   "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
PY
set +e
python3 "$tool" --bin-dir "$bin" --out "$work/bad" --seeds 1 --jobs 1 --map "$work/solid/solid.yaml" > "$work/bad.txt"
rc=$?
set -e
[ $rc -eq 1 ] || fail "an unplaceable map gave exit $rc, not 1"
grep -q '^solid,1,no-start,0,' "$work/bad/trials.csv" || fail "solid row: $(cat "$work/bad/trials.csv")"
grep -q 'no start/goal pairs (pecman-sim run: the map has no known-free space' "$work/bad/REPORT.md" \
  || fail "REPORT reason: $(cat "$work/bad/REPORT.md")"
grep -q 'target >= 99 %): missed' "$work/bad/REPORT.md" || fail "REPORT verdict (missed)"

# Bad input: exit 2 with a message.
set +e
python3 "$tool" --bin-dir "$bin" --out "$work/x" --seeds 0 2> "$work/e1.txt"; rc1=$?
python3 "$tool" --bin-dir "$bin" --out "$work/x" --map "$work/none.yaml" 2> "$work/e2.txt"; rc2=$?
set -e
[ $rc1 -eq 2 ] && grep -q -- '--seeds' "$work/e1.txt" || fail "--seeds 0: exit $rc1 $(cat "$work/e1.txt")"
[ $rc2 -eq 2 ] && grep -q 'no such map YAML' "$work/e2.txt" || fail "missing map: exit $rc2 $(cat "$work/e2.txt")"
# docs/realmaps/REPORT.md is what --report-only makes of docs/realmaps/trials.csv.
if [ -f "$root/docs/realmaps/trials.csv" ]; then
  cp -r "$root/docs/realmaps" "$work/docs"
  python3 "$tool" --out "$work/docs" --report-only > /dev/null || true
  cmp -s "$work/docs/REPORT.md" "$root/docs/realmaps/REPORT.md" \
    || fail "docs/realmaps/REPORT.md is not generated from its trials.csv: $(diff "$root/docs/realmaps/REPORT.md" "$work/docs/REPORT.md" | head -20)"
fi
echo "realmap_bench: ok"
