#!/usr/bin/python3
"""Campaign figures like the PECMAN paper's Fig. 3 and Fig. 4.

usage: plots.py SUMMARY.json OUTDIR
Writes OUTDIR/fig3_strategies.png (Lazy Eager vs Swift: median team completion
time and mean rebuilds per scenario, shared perception) and
OUTDIR/fig4_perception.png (shared vs independent, Lazy Eager: median team
completion time and fairness gap).
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ORDER = ["building", "office", "warehouse", "hospital", "airport", "campus", "university"]


def groups(summary):
    return {(g["scenario"], g["strategy"], g["mode"]): g for g in summary["groups"]}


def bars(ax, scenarios, series, ylabel, title):
    width = 0.38
    xs = range(len(scenarios))
    for k, (label, values, colour) in enumerate(series):
        ax.bar([x + (k - 0.5) * width for x in xs], values, width, label=label, color=colour)
    ax.set_xticks(list(xs))
    ax.set_xticklabels(scenarios, rotation=28, ha="right", fontsize=8)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(axis="y", linestyle="--", alpha=0.3)
    ax.legend(fontsize=8, frameon=False)


def figure(path, scenarios, panels):
    fig, axes = plt.subplots(len(panels), 1, figsize=(6, 3.2 * len(panels)))
    for ax, panel in zip(axes, panels):
        bars(ax, scenarios, *panel)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(sys.argv[1]) as f:
        summary = json.load(f)
    g = groups(summary)
    names = sorted({k[0] for k in g}, key=lambda s: ORDER.index(s) if s in ORDER else 99)
    blue, orange, green, grey = "#3b82f6", "#f59e0b", "#10b981", "#6b7280"

    def col(sc_list, strategy, mode, field):
        return [g.get((s, strategy, mode), {}).get(field, 0.0) for s in sc_list]

    s3 = [s for s in names if (s, "lazy-eager", "shared") in g and (s, "swift", "shared") in g]
    if s3:
        figure(sys.argv[2] + "/fig3_strategies.png", s3, [
            ([("Lazy Eager", col(s3, "lazy-eager", "shared", "team_time_median_s"), blue),
              ("Swift", col(s3, "swift", "shared", "team_time_median_s"), orange)],
             "median team completion [s]", "(a) Median completion time"),
            ([("Lazy Eager", col(s3, "lazy-eager", "shared", "rebuilds_mean"), blue),
              ("Swift", col(s3, "swift", "shared", "rebuilds_mean"), orange)],
             "mean full rebuilds per trial", "(b) Average number of rebuilds"),
        ])
    s4 = [s for s in names if (s, "lazy-eager", "shared") in g and (s, "lazy-eager", "independent") in g]
    if s4:
        figure(sys.argv[2] + "/fig4_perception.png", s4, [
            ([("Shared", col(s4, "lazy-eager", "shared", "team_time_median_s"), green),
              ("Independent", col(s4, "lazy-eager", "independent", "team_time_median_s"), grey)],
             "median team completion [s]", "(a) Median completion time"),
            ([("Shared", col(s4, "lazy-eager", "shared", "fairness_gap_s"), green),
              ("Independent", col(s4, "lazy-eager", "independent", "fairness_gap_s"), grey)],
             "slowest - fastest agent median [s]", "(b) Fairness gap"),
        ])
    return 0


if __name__ == "__main__":
    sys.exit(main())
