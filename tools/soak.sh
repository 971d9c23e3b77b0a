#!/usr/bin/env bash
# tools/soak.sh: a long run of the full-system demo topology (NOT in CI).
#
#   tools/soak.sh [--minutes M] [--robots N] [--restart-every S] [--out DIR] [--bin-dir DIR] [-- DEMO-OPTIONS]
#
# Runs pecman-demo --patrol (every robot shuttles between its start and its
# goal, pedestrians on) for M minutes (default 60) with periodic faults: every
# S seconds (default 60) alternately a robot's pecman-onboard is killed
# (SIGKILL, restarted at once; robots in turn) and pecman-central is
# restarted (SIGTERM, started again). Every 10 s it samples the RSS of every
# process of the run (ps), and at the end reports per process the RSS after
# the warm-up, at the end and the growth, plus the launcher's verdict, the
# faults that did not recover, legs driven, e-stops. Outputs in DIR
# (default out/soak): rss.csv, report.txt (tools/soak_report.py), rss.png, and
# the demo's own outputs.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
minutes=60 robots=4 every=60 out="$ROOT/out/soak" bin="$ROOT/build/host/bin" warmup=60
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --minutes) minutes=$2; shift 2 ;;
    --robots) robots=$2; shift 2 ;;
    --restart-every) every=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --bin-dir) bin=$2; shift 2 ;;
    --warmup) warmup=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) sed -n 2,16p "$0"; exit 0 ;;
    *) echo "soak.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
[ -x "$bin/pecman-demo" ] || { echo "soak.sh: $bin/pecman-demo not found (./tools/pecman build, or --bin-dir)" >&2; exit 2; }
mkdir -p "$out"
seconds=$((minutes * 60))

# Fault schedule: at k*every, alternately kill-onboard:robotJ and restart-central.
faults=() k=1 j=1
while [ $((k * every)) -lt $((seconds - 20)) ]; do
  t=$((k * every))
  if [ $((k % 2)) -eq 1 ]; then
    faults+=("kill-onboard:robot$j@$t"); j=$((j % robots + 1))
  else
    faults+=("restart-central@$t")
  fi
  k=$((k + 1))
done
fault_arg=()
[ ${#faults[@]} -gt 0 ] && fault_arg=(--fault "$(IFS=,; echo "${faults[*]}")")

echo "soak: $minutes min, $robots robots, ${#faults[@]} faults (every $every s), outputs in $out"
"$bin/pecman-demo" --repo "$ROOT" --out "$out/demo" --headless --patrol --robots "$robots" \
  --time-limit "$seconds" "${fault_arg[@]}" "${extra[@]}" > "$out/demo.txt" 2>&1 &
demo=$!
trap 'kill -INT $demo 2>/dev/null || true; wait $demo 2>/dev/null || true' INT TERM

echo "t_s,pid,name,rss_kb" > "$out/rss.csv"
t0=$(date +%s)
set +e  # ps exits 1 while no child matches
while kill -0 "$demo" 2>/dev/null; do
  now=$(( $(date +%s) - t0 ))
  ps -o pid=,rss=,args= --ppid "$demo" 2>/dev/null | while read -r pid rss exe rest; do
    name=$(basename "$exe")
    case "$rest" in *--robot\ *) name="$name:$(sed -E 's/.*--robot ([^ ]+).*/\1/' <<<"$rest")" ;; esac
    case "$rest" in *--bus\ *) name="$name:$(sed -E 's/.*\/([^/ ]+)-can.*/\1/' <<<"$rest")" ;; esac
    echo "$now,$pid,$name,$rss"
  done >> "$out/rss.csv"
  ps -o rss= -p "$demo" 2>/dev/null | sed "s/^ */$now,$demo,pecman-demo,/" >> "$out/rss.csv"
  sleep 10
done
wait "$demo"; status=$?

# The report (tools/soak_report.py): RSS per process life, verdict, e-stops,
# contacts, every fault and the recovery times; rss.png if matplotlib is there.
plot=()
python3 -c 'import matplotlib' 2>/dev/null && plot=(--plot "$out/rss.png")
python3 "$ROOT/tools/soak_report.py" "$out" --status "$status" --warmup "$warmup" "${plot[@]}" | tee "$out/report.txt"
exit "${PIPESTATUS[0]}"
