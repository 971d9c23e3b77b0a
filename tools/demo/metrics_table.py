#!/usr/bin/env python3
"""Markdown table of pecman-demo runs (docs/DEMO.md), from their metrics.json.

usage: metrics_table.py [LABEL=]OUT_DIR ...

One row per run directory (or metrics.json path): the label (default: the
directory), the result, team time, e-stops, replans, wall collisions,
robot-robot contacts with the smallest robot gap, robot-pedestrian contacts,
and the settings (shipped, or the overrides given).
"""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
import md_table  # noqa: E402


def load(arg):
    label, _, path = arg.rpartition("=")
    if os.path.isdir(path):
        path = os.path.join(path, "metrics.json")
    return (label or os.path.dirname(path) or path), json.load(open(path))


def row(label, m):
    reached = sum(1 for v in m["reached_goal"].values() if v)
    n = len(m["reached_goal"])
    result = "success" if m["success"] else f"{reached} of {n} arrived ({m['end_reason']})"
    team = f"{m['team_time_s']:.1f} s" if m.get("team_time_s") is not None else "—"
    gap = m.get("min_robot_gap_m")
    contacts = f"{m.get('robot_contacts', '?')}" + (f" (smallest gap {gap:.2f} m)" if gap is not None else "")
    r = m.get("run", {})
    settings = []
    if r.get("clearance_override") is not None:
        settings.append(f"clearance {r['clearance_override']:g}")
    if r.get("zone_estops_override") is not None:
        settings.append("zone stops " + ("on" if r["zone_estops_override"] else "off"))
    return (f"| {label} | {', '.join(settings) or 'shipped'} | {result} | {team} | {m['estops']} | "
            f"{m['replans']} | {m['wall_collisions']} | {contacts} | {m.get('pedestrian_contacts', '?')} |")


HEADER = ['run', 'settings', 'result', 'team time', 'e-stops', 'replans', 'wall coll.', 'robot contacts', 'pedestrian contacts']


def main(argv):
    return md_table.run(argv, __doc__, HEADER, lambda a: row(*load(a)))


if __name__ == "__main__":
    sys.exit(main(sys.argv))
