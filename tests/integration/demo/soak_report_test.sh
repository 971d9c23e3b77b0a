#!/usr/bin/env bash
# tools/soak_report.py: the soak report's numbers (docs/RELIABILITY.md
# "Soak") from a run directory written here: RSS per life and growth, the
# onboard lives above 16 MiB, e-stops, contacts, and the recovery times per
# fault kind with the share within 10 s; a fault without recovery fails.
set -euo pipefail
script=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
mkdir -p "$dir/demo"
cat > "$dir/rss.csv" <<'CSV'
t_s,pid,name,rss_kb
0,10,pecman-central,60000
60,10,pecman-central,61000
120,10,pecman-central,61100
200,11,pecman-central,50000
260,11,pecman-central,60000
320,11,pecman-central,61000
380,11,pecman-central,62000
440,11,pecman-central,60500
0,20,pecman-onboard:robot1,15000
60,20,pecman-onboard:robot1,16000
120,20,pecman-onboard:robot1,17000
60,21,pecman-onboard:robot2,11000
120,21,pecman-onboard:robot2,11500
CSV
cat > "$dir/demo/metrics.json" <<'JSON'
{"end_reason": "patrol done", "success": true, "patrol_legs": [3, 2], "estops": 1,
 "estops_by_reason": {"motor controller heartbeat lost": 1}, "resets_requested": 1, "wall_collisions": 0,
 "robot_contacts": 0, "min_robot_gap_m": 0.08, "pedestrian_contacts": 5, "pedestrian_contacts_driving": 1,
 "min_pedestrian_gap_m": -0.2,
 "faults": [{"fault": "kill-onboard:robot1@60", "pass": true, "moving_again_after_s": 4.2},
            {"fault": "restart-central@120", "pass": true, "fleet_resumed_after_s": 6.5, "fleet_in_control_after_s": 3.0},
            {"fault": "restart-central@240", "pass": true, "fleet_resumed_after_s": 12.0, "fleet_in_control_after_s": 8.0}],
 "processes": [{"name": "central", "clean_exit": true}]}
JSON
# World poses at 10 Hz for 400 s: robot1 always drives (1 m/s), robot2 too
# but stands from 170 to 190 s. Fault-free moments every 5 s from 60 s (a
# minute of horizon left) away from the faults (12 s before, 45 s after):
# 105, 165..225, 285..340 = 26; those at 170..180 wait for robot2 (about
# 20, 15 and 10.4 s), the others take 1.8 s (settle 1.5 s, then 0.3 m).
mkdir -p "$dir/demo/world"
awk 'BEGIN { print "t,robot,x,y,yaw,v,w,blocked";
  for (k = 0; k <= 4000; k++) { t = k / 10; x2 = t < 170 ? t : (t < 190 ? 170 : t - 20);
    printf "%.3f,robot1,%.3f,0,0,1,0,0\n%.3f,robot2,%.3f,5,0,1,0,0\n", t, t, t, x2 } }' > "$dir/demo/world/poses.csv"
out=$("$script" "$dir" --warmup 60)
echo "$out"
expect() { grep -qF -- "$1" <<<"$out" || { echo "missing: $1" >&2; exit 1; }; }
expect "pecman-central (10)                     3      60                61000       61100        100   100.0       100.0"
# A life's warm-up counts from its own first sample (the restarted central
# at 200 s: from 260 s); the fit sees through the last sample's dip.
expect "pecman-central (11)                     5     180                60000       60500        500   166.7       250.0"
expect "pecman-onboard peak RSS per life: 11500-17000 kB, 1 of 2 lives above 16 MiB"
expect "e-stops 1 {\"motor controller heartbeat lost\": 1}; operator resets 1; wall collisions 0"
expect "robot-pedestrian contacts 5, the robot driving towards the pedestrian in 1 (smallest gap -0.200 m)"
expect "restart-central: 2; recovered 2, within 10 s 1 (50 %); times [s] 6.5, 12.0"
expect "restart-central in control (driving, or held by its stop zone, the King or no path): 2; recovered 2, within 10 s 2 (100 %); times [s] 3.0, 8.0"
expect "fault-free baseline of the restart measure: 26 moments; every robot driving within 10 s at 23 (88 %); median 1.8 s; 0 not within 60 s"
expect "kill-onboard: 1; recovered 1, within 10 s 1 (100 %); times [s] 4.2"
# --windows: per-window slopes of the lives that span two windows or more
# (central 11: 200-260 s, 320-380 s; then 320-440 s with the dip).
win=$("$script" "$dir" --windows 100)
grep -qF "pecman-central (11) kB/min per 100 s window: 10000.0, 1000.0; from 100, 200, ... s to the end: -250.0" <<<"$win" \
  || { echo "--windows: $win" >&2; exit 1; }
if grep -q "pecman-central (10) kB/min" <<<"$win"; then echo "a life shorter than two windows got slopes" >&2; exit 1; fi
# A fault that did not recover fails the report.
sed -i 's/"pass": true, "fleet_resumed_after_s": 12.0/"pass": false, "timed_out_s": 40.0/' "$dir/demo/metrics.json"
if "$script" "$dir" >/dev/null; then echo "a fault without recovery must fail" >&2; exit 1; fi
echo ok
