#!/usr/bin/env python3
"""The report of a tools/soak.sh run (report.txt), from its rss.csv and the
demo's metrics.json. Also usable on its own:

    tools/soak_report.py OUT_DIR [--status N] [--warmup S] [--plot PNG] [--windows S]

Prints per process life the RSS after its warm-up, at the end, the growth and
the least-squares slope (the end samples swing with the heap's peaks); the
launcher's verdict; e-stops, resets, collisions and contacts; every fault and
whether it recovered, with the recovery times per kind (central restarts:
every robot driving again, and every robot in control again: driving, held
by its stop zone or the King layer with the new central's plan, or given
no path by it; onboard kills: that robot moving again) and how many within 10 s (issue 21 item 6),
next to the same measure at fault-free moments of the run (world poses:
how often a busy fleet has a robot waiting anyway); the onboard RSS at the ends of its lives
against 16 MiB. --plot draws the RSS of every process life over time (needs
python3-matplotlib). --windows S adds, for every process life of at least
two windows, the least-squares slope in each S-second window from the
life's first sample, and from each window's start to the end (does the
growth level off?). Exit status 1 if the launcher failed, a fault did not
recover or a process did not exit cleanly."""
import argparse
import csv
import json
import sys

RECOVERY_GOAL_S = 10.0
ONBOARD_RSS_GOAL_KB = 16 * 1024


def slope(samples):
    """Least-squares RSS slope [kB/min] of (t_s, rss_kB) samples: the two
    end samples alone swing by a few MB with the heap's short peaks."""
    n = len(samples)
    if n < 2:
        return 0.0
    mt = sum(t for t, _ in samples) / n
    mr = sum(r for _, r in samples) / n
    var = sum((t - mt) ** 2 for t, _ in samples)
    return 60.0 * sum((t - mt) * (r - mr) for t, r in samples) / var if var > 0 else 0.0


def rss_table(out, warmup):
    rows = list(csv.DictReader(open(out + "/rss.csv")))
    by = {}
    for r in rows:
        by.setdefault((r["name"], r["pid"]), []).append((float(r["t_s"]), int(r["rss_kb"])))
    print("process (pid)                     samples  span_s  rss_after_warmup_kB  rss_end_kB  growth_kB  kB/min"
          "  fit_kB/min")
    ends = {}
    for (name, pid), s in sorted(by.items()):
        w = [x for x in s if x[0] - s[0][0] >= warmup] or s
        span = w[-1][0] - w[0][0]
        growth = w[-1][1] - w[0][1]
        rate = growth / (span / 60.0) if span > 0 else 0.0
        print(f"{name + ' (' + pid + ')':33s} {len(s):7d} {span:7.0f} {w[0][1]:20d} {w[-1][1]:11d} {growth:10d} {rate:7.1f}"
              f" {slope(w):11.1f}")
        ends.setdefault(name.split(":")[0], []).append(max(x[1] for x in s))
    return ends


def windows(out, width):
    """Per process life: slopes per `width`-second window and from each window start on."""
    by = {}
    for r in csv.DictReader(open(out + "/rss.csv")):
        by.setdefault((r["name"], r["pid"]), []).append((float(r["t_s"]), int(r["rss_kb"])))
    for (name, pid), s in sorted(by.items()):
        t0, span = s[0][0], s[-1][0] - s[0][0]
        k = int(span // width)
        if k < 2:
            continue
        per = [slope([x for x in s if i * width <= x[0] - t0 < (i + 1) * width]) for i in range(k)]
        on = [slope([x for x in s if x[0] - t0 >= i * width]) for i in range(1, k)]
        print(f"{name} ({pid}) kB/min per {width:.0f} s window: " + ", ".join(f"{v:.1f}" for v in per) +
              f"; from {width:.0f}, {2 * width:.0f}, ... s to the end: " + ", ".join(f"{v:.1f}" for v in on))


def plot(out, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = list(csv.DictReader(open(out + "/rss.csv")))
    lives = {}
    for r in rows:
        lives.setdefault((r["name"], r["pid"]), []).append((float(r["t_s"]) / 60.0, int(r["rss_kb"]) / 1024.0))
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    colours = {}
    for (name, pid), s in sorted(lives.items()):
        kind = name.split(":")[0]
        if kind not in ("pecman-central", "pecman-onboard", "pecman-world"):
            continue
        ax = axes[1] if kind == "pecman-onboard" else axes[0]
        c = colours.setdefault(name, "C%d" % (len(colours) % 10))
        label = name if name not in [h.get_label() for h in ax.get_lines()] else None
        ax.plot([x for x, _ in s], [y for _, y in s], color=c, lw=1, label=label)
    axes[0].set_title("pecman-central (one line per life) and pecman-world")
    axes[1].set_title("pecman-onboard (one line per life)")
    axes[1].axhline(16.0, color="k", ls="--", lw=0.8, label="16 MiB")
    for ax in axes:
        ax.set_xlabel("minutes since start")
        ax.set_ylabel("RSS [MiB]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def recovery(faults):
    kinds = [("restart-central", "fleet_resumed_after_s", ""),
             ("restart-central", "fleet_in_control_after_s", " in control (driving, or held by its stop zone, the King or no path)"),
             ("kill-onboard", "moving_again_after_s", "")]
    for kind, key, what in kinds:
        fs = [f for f in faults if f.get("fault", "").startswith(kind)]
        if not fs:
            continue
        times = [f[key] for f in fs if key in f and (f.get("pass") or what)]
        if what and not times:
            continue  # a run from before the in-control measure
        fast = [t for t in times if t <= RECOVERY_GOAL_S]
        print(f"{kind}{what}: {len(fs)}; recovered {len(times)}, within {RECOVERY_GOAL_S:.0f} s {len(fast)} "
              f"({100.0 * len(fast) / len(fs):.0f} %); times [s] " + ", ".join(f"{t:.1f}" for t in times))


def baseline(poses_csv, faults, settle=1.5, moved=0.3, step=5.0, horizon=60.0):
    """The restart criterion (every robot >= `moved` m from where it stood
    `settle` s after a moment) applied to fault-free moments, every `step` s,
    away from every fault (12 s before to 45 s after): how long a busy fleet
    takes to have every robot drive anyway. None without poses."""
    try:
        rows = csv.DictReader(open(poses_csv))
        pos = {}
        for r in rows:
            pos.setdefault(round(float(r["t"]) * 10), {})[r["robot"]] = (float(r["x"]), float(r["y"]))
    except (OSError, KeyError, ValueError):
        return None
    if not pos:
        return None
    ticks = sorted(pos)
    robots = set().union(*pos.values())
    at = [float(f["fault"].rsplit("@", 1)[1]) for f in faults if "@" in f.get("fault", "")]
    out = []
    t = ticks[0] / 10.0 + 60.0
    while t + horizon <= ticks[-1] / 10.0:
        if not any(a - 12.0 <= t < a + 45.0 for a in at):
            base = pos.get(round((t + settle) * 10))
            if base and set(base) == robots:
                done, gone = None, set()
                for k in range(round((t + settle) * 10), round((t + horizon) * 10)):
                    for r, p in pos.get(k, {}).items():
                        if (p[0] - base[r][0]) ** 2 + (p[1] - base[r][1]) ** 2 >= moved * moved:
                            gone.add(r)
                    if gone == robots:
                        done = k / 10.0 - t
                        break
                out.append(done)
        t += step
    return out


def print_baseline(out, faults):
    b = baseline(out + "/demo/world/poses.csv", faults)
    if not b:
        return
    ok = sorted(x for x in b if x is not None)
    fast = sum(1 for x in ok if x <= RECOVERY_GOAL_S)
    med = f"{ok[len(ok) // 2]:.1f} s" if ok else "none"
    print(f"fault-free baseline of the restart measure: {len(b)} moments; every robot driving within "
          f"{RECOVERY_GOAL_S:.0f} s at {fast} ({100.0 * fast / len(b):.0f} %); median {med}; "
          f"{len(b) - len(ok)} not within 60 s")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--status", type=int, default=0)
    ap.add_argument("--warmup", type=float, default=60.0)
    ap.add_argument("--plot", help="write the RSS plot to this PNG")
    ap.add_argument("--windows", type=float, help="slopes per window of this many seconds")
    a = ap.parse_args()
    if a.plot:
        plot(a.out, a.plot)
    ends = rss_table(a.out, a.warmup)
    if a.windows:
        windows(a.out, a.windows)
    onboard = ends.get("pecman-onboard", [])
    if onboard:
        over = sum(1 for k in onboard if k > ONBOARD_RSS_GOAL_KB)
        print(f"pecman-onboard peak RSS per life: {min(onboard)}-{max(onboard)} kB, "
              f"{over} of {len(onboard)} lives above 16 MiB")
    try:
        m = json.load(open(a.out + "/demo/metrics.json"))
    except (OSError, ValueError) as e:
        print("no metrics.json:", e)
        return 1
    faults = m.get("faults", [])
    bad = [f for f in faults if not f.get("pass")]
    print(f"launcher exit status {a.status}; end: {m['end_reason']}; success {m['success']}")
    print(f"legs driven per robot: {m.get('patrol_legs')}; e-stops {m['estops']} {json.dumps(m['estops_by_reason'])}; "
          f"operator resets {m['resets_requested']}; wall collisions {m['wall_collisions']}")
    gap = lambda g: "none" if g is None else f"{g:.3f} m"
    print(f"robot-robot contacts {m.get('robot_contacts')} (smallest gap {gap(m.get('min_robot_gap_m'))}); "
          f"robot-pedestrian contacts {m.get('pedestrian_contacts')}, the robot driving towards the pedestrian in "
          f"{m.get('pedestrian_contacts_driving', '?')} (smallest gap {gap(m.get('min_pedestrian_gap_m'))})")
    print(f"faults: {len(faults)} injected, {len(bad)} without recovery" + "".join("\n  " + json.dumps(f) for f in bad))
    recovery(faults)
    print_baseline(a.out, faults)
    unclean = [p["name"] for p in m["processes"] if not p["clean_exit"]]
    print("processes that did not exit cleanly at the end:", unclean or "none")
    return 0 if a.status == 0 and not bad and not unclean else 1


if __name__ == "__main__":
    sys.exit(main())
