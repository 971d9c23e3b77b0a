#!/usr/bin/env bash
# tools/demo/metrics_table.py: the docs/DEMO.md rows come from metrics.json.
# Two runs written here (one successful with shipped settings, one that hit
# the time limit with an override) and a missing one.
set -euo pipefail
script=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
mkdir -p "$dir/ok" "$dir/limit"
cat > "$dir/ok/metrics.json" <<'JSON'
{"success": true, "end_reason": "all reached", "team_time_s": 98.94, "estops": 0, "replans": 694,
 "wall_collisions": 0, "robot_contacts": 0, "pedestrian_contacts": 31, "min_robot_gap_m": 0.1638,
 "reached_goal": {"robot1": true, "robot2": true}, "run": {"clearance_override": null, "zone_estops_override": null}}
JSON
cat > "$dir/limit/metrics.json" <<'JSON'
{"success": false, "end_reason": "time limit", "team_time_s": null, "estops": 3, "replans": 12,
 "wall_collisions": 5, "robot_contacts": 1, "pedestrian_contacts": 0, "min_robot_gap_m": -0.05,
 "reached_goal": {"robot1": true, "robot2": false}, "run": {"clearance_override": 0.5, "zone_estops_override": false}}
JSON
out=$("$script" "first=$dir/ok" "second=$dir/limit")
echo "$out"
expect() { grep -qxF -- "$1" <<<"$out" || { echo "missing row: $1" >&2; exit 1; }; }
expect "| first | shipped | success | 98.9 s | 0 | 694 | 0 | 0 (smallest gap 0.16 m) | 31 |"
expect "| second | clearance 0.5, zone stops off | 1 of 2 arrived (time limit) | — | 3 | 12 | 5 | 1 (smallest gap -0.05 m) | 0 |"
if "$script" "$dir/missing" 2>/dev/null; then echo "a missing run must fail" >&2; exit 1; fi
echo ok
