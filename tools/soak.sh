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
# (default out/soak): rss.csv, report.txt, and the demo's own outputs.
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

python3 - "$out" "$status" "$warmup" <<'PY' | tee "$out/report.txt"
import csv, json, sys
out, status, warmup = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
rows = list(csv.DictReader(open(out + "/rss.csv")))
by = {}
for r in rows:
    by.setdefault((r["name"], r["pid"]), []).append((float(r["t_s"]), int(r["rss_kb"])))
print("process (pid)                     samples  span_s  rss_after_warmup_kB  rss_end_kB  growth_kB  kB/min")
for (name, pid), s in sorted(by.items()):
    w = [x for x in s if x[0] >= warmup] or s
    span = w[-1][0] - w[0][0]
    growth = w[-1][1] - w[0][1]
    rate = growth / (span / 60.0) if span > 0 else 0.0
    print(f"{name + ' (' + pid + ')':33s} {len(s):7d} {span:7.0f} {w[0][1]:20d} {w[-1][1]:11d} {growth:10d} {rate:7.1f}")
try:
    m = json.load(open(out + "/demo/metrics.json"))
except Exception as e:
    print("no metrics.json:", e); sys.exit(1)
bad = [f for f in m.get("faults", []) if not f.get("pass")]
print(f"launcher exit status {status}; end: {m['end_reason']}; success {m['success']}")
print(f"legs driven per robot: {m.get('patrol_legs')}; e-stops {m['estops']} {json.dumps(m['estops_by_reason'])}; "
      f"operator resets {m['resets_requested']}; wall collisions {m['wall_collisions']}")
gap = lambda g: "none" if g is None else f"{g:.3f} m"
print(f"robot-robot contacts {m.get('robot_contacts')} (smallest gap {gap(m.get('min_robot_gap_m'))}); "
      f"robot-pedestrian contacts {m.get('pedestrian_contacts')} (smallest gap {gap(m.get('min_pedestrian_gap_m'))})")
print(f"faults: {len(m.get('faults', []))} injected, {len(bad)} without recovery" + ("".join("\n  " + json.dumps(f) for f in bad)))
unclean = [p["name"] for p in m["processes"] if not p["clean_exit"]]
print("processes that did not exit cleanly at the end:", unclean or "none")
sys.exit(0 if status == 0 and not bad and not unclean else 1)
PY
