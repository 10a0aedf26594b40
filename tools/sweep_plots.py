#!/usr/bin/python3
"""Box plots across seeds for an `inlane sweep` folder (Debian's python3-matplotlib).

usage: /usr/bin/python3 tools/sweep_plots.py SWEEP_DIR

Reads SWEEP_DIR/summary.csv (one row per run) and writes SWEEP_DIR/plots/<scenario>.png:
one panel per metric of report.md (travel time, distance, max |a_c|, RMS jerk, min gap, collisions,
solve p99, and max |a_c| on the lanes / stalled time when the runs report them), one box
per controller and preset over the seeds of its complete runs, each seed a dot on it.
A group without complete runs is an empty slot labelled n=0, never a crash.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

METRICS = [
    ("travel_time_s", "travel time [s]"),
    ("distance_m", "distance [m]"),
    ("max_abs_ac", "max |a_c| [m/s²]"),
    ("max_abs_ac_lane", "max |a_c| on the lanes [m/s²]"),
    ("rms_jerk", "RMS jerk [m/s³]"),
    ("min_gap_m", "min gap [m]"),
    ("collisions", "collisions"),
    ("stalled_s", "stalled [s]"),
    ("solve_ms_p99", "solve p99 [ms]"),
]


def number(text):
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return value if value == value and abs(value) != float("inf") else None


def label(row):
    return row["controller"] + ("-" + row["preset"] if row["preset"] else "")


def ordered(values):
    seen = []
    for v in values:
        if v not in seen:
            seen.append(v)
    return seen


def draw_scenario(rows, scenario, metrics, path):
    mine = [r for r in rows if r["scenario"] == scenario]
    groups = ordered(label(r) for r in mine)
    columns = 4 if len(metrics) > 6 else min(3, len(metrics))
    lines = (len(metrics) + columns - 1) // columns
    fig, axes = plt.subplots(lines, columns, figsize=(4.2 * columns, 3.4 * lines), squeeze=False)
    for ax, (key, title) in zip(axes.flat, metrics):
        data = []
        for group in groups:
            # SUMO's own driver plans nothing: it has no solve time.
            values = [number(r.get(key)) for r in mine if label(r) == group and r["status"] == "complete"
                      and not (key.startswith("solve_ms") and r["controller"] == "sumo")]
            data.append([v for v in values if v is not None])
        positions = list(range(1, len(groups) + 1))
        filled = [(p, d) for p, d in zip(positions, data) if d]
        if filled:
            ax.boxplot([d for _, d in filled], positions=[p for p, _ in filled], widths=0.5, showfliers=False)
            for p, d in filled:
                # Seeds spread a little sideways (deterministic) so that equal values stay visible.
                offsets = [((i % 7) - 3) * 0.04 for i in range(len(d))]
                ax.plot([p + o for o in offsets], d, "o", markersize=3, alpha=0.6, color="tab:blue")
        else:
            ax.text(0.5, 0.5, "no values", transform=ax.transAxes, ha="center", va="center", color="gray")
        ax.set_xticks(positions)
        ax.set_xticklabels([f"{g}\nn={len(d)}" for g, d in zip(groups, data)], fontsize=8)
        ax.set_xlim(0.5, len(groups) + 0.5)
        ax.set_title(title, fontsize=10)
        ax.grid(True, axis="y", alpha=0.3)
    for ax in list(axes.flat)[len(metrics):]:
        ax.axis("off")
    seeds = len(ordered(r["seed"] for r in mine))
    fig.suptitle(f"{scenario}: {seeds} seeds, box = quartiles, whiskers 1.5 IQR, dots = seeds")
    fig.tight_layout()
    temporary = path + ".tmp.png"
    fig.savefig(temporary, dpi=100)
    plt.close(fig)
    os.replace(temporary, path)


def main(sweep_dir):
    summary = os.path.join(sweep_dir, "summary.csv")
    with open(summary, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"sweep_plots: {summary}: no runs")
    present = set(rows[0].keys())
    metrics = [(k, t) for k, t in METRICS if k in present]
    plots = os.path.join(sweep_dir, "plots")
    os.makedirs(plots, exist_ok=True)
    for scenario in ordered(r["scenario"] for r in rows):
        draw_scenario(rows, scenario, metrics, os.path.join(plots, scenario + ".png"))
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: sweep_plots.py SWEEP_DIR")
    sys.exit(main(sys.argv[1]))
