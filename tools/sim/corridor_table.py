#!/usr/bin/env python3
"""Markdown table of `pecman-sim corridor` results (docs/COORDINATION.md).

usage: corridor_table.py SUMMARY.json [SUMMARY.json ...]

One row per summary (its policy from the file's config): trials, success,
deadlock and timeout rates, the time of the successful trials (median, max),
robot contacts (and in how many trials, with the deepest overlap), wall
collisions, pushes, scatters, follower standoffs resolved, smallest gap. Everything comes from the summary files.
"""
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
import md_table  # noqa: E402

NAMES = {"king": "King (Phase 4)", "orca": "ORCA baseline", "none": "planners alone"}


def row(path):
    d = json.load(open(path))
    a, trials = d["aggregate"], d["trials"]
    n = a["trials"]
    times = [t["time_s"] for t in trials if t["success"]]
    touched = [t for t in trials if t["robot_contacts"] > 0]
    contacts = f"{a['robot_contacts_total']}"
    if touched:
        deepest = -min(t["min_gap_m"] for t in touched)
        contacts += f" (in {len(touched)} trials, overlap ≤ {deepest:.2f} m)"
    pct = lambda x: f"{100.0 * x:.0f} %"
    med = f"{statistics.median(times):.1f} s" if times else "—"
    mx = f"{max(times):.1f} s" if times else "—"
    return (f"| {NAMES.get(d['config']['policy'], d['config']['policy'])} | {n} | {pct(a['success_rate'])} | "
            f"{pct(a['deadlock_rate'])} | {a['timeouts']} | {med} | {mx} | {contacts} | "
            f"{a['wall_collisions_total']} | {sum(t['pushes'] for t in trials)} | "
            f"{sum(t['scatters'] for t in trials)} | {sum(t.get('standoffs', 0) for t in trials)} | "
            f"{a['min_gap_m']:.3f} m |")


HEADER = ['policy', 'trials', 'success', 'deadlock', 'timeout', 'median time (successes)', 'max', 'robot contacts', 'wall collisions', 'pushes', 'scatters', 'standoffs', 'smallest gap']


def main(argv):
    return md_table.run(argv, __doc__, HEADER, lambda a: row(a))


if __name__ == "__main__":
    sys.exit(main(sys.argv))
