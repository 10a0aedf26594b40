#!/usr/bin/python3
"""Plot an `inlane suite --penetration ...` folder against P (Debian's python3-matplotlib).

usage: /usr/bin/python3 tools/penetration_report.py SUITE_DIR [SCENARIO ...]

Reads SUITE_DIR/penetration.csv and writes SUITE_DIR/plots/<scenario>_penetration.png:
six panels against the share P of planner-driven vehicles: share of vehicle-seconds over
the lateral limit, mean RMS jerk, mean time loss (all / controlled / SUMO-driven), throughput
(arrivals and vehicle-km per hour), fuel per km, collisions. Runs that failed are left out
(their P has no point); a scenario with no complete run gives a plot that says so.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

GROUPS = (("", "all", "k", "o"), ("_controlled", "controlled", "tab:blue", "s"), ("_sumo", "SUMO-driven", "tab:orange", "^"))


def number(text):
    try:
        value = float(text)
    except (TypeError, ValueError):
        return math.nan
    return value if math.isfinite(value) else math.nan


def read_rows(suite_dir):
    path = os.path.join(suite_dir, "penetration.csv")
    if not os.path.exists(path):
        sys.exit(f"{path}: no such file (run inlane suite --penetration first)")
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def grouped(ax, rows, key, scale=1.0):
    p = [number(r["penetration"]) for r in rows]
    for suffix, label, colour, marker in GROUPS:
        values = [number(r.get(key + suffix)) * scale for r in rows]
        if any(not math.isnan(v) for v in values):
            ax.plot(p, values, marker=marker, color=colour, label=label)
    ax.legend(fontsize=7)


def plot(suite_dir, scenario, rows):
    rows = sorted((r for r in rows if r["scenario"] == scenario and r["complete"] == "1"),
                  key=lambda r: number(r["penetration"]))
    fig, axes = plt.subplots(2, 3, figsize=(14, 7.5))
    fig.suptitle(f"{scenario}: traffic level against the share P of planner-driven vehicles")
    if not rows:
        for ax in axes.flat:
            ax.text(0.5, 0.5, "no complete run", ha="center", va="center", transform=ax.transAxes)
    else:
        p = [number(r["penetration"]) for r in rows]
        grouped(axes[0][0], rows, "share_over_ac_lane", 100.0)
        axes[0][0].set_ylabel("vehicle-seconds over a_c,max [%]")
        grouped(axes[0][1], rows, "rms_jerk")
        axes[0][1].set_ylabel("mean RMS jerk [m/s³]")
        grouped(axes[0][2], rows, "time_loss_s")
        axes[0][2].set_ylabel("mean time loss [s]")
        ax = axes[1][0]
        ax.plot(p, [number(r["arrived_per_hour"]) for r in rows], marker="o", color="k", label="arrived / h")
        ax.set_ylabel("arrivals per hour")
        twin = ax.twinx()
        twin.plot(p, [number(r["vehicle_km_per_hour"]) for r in rows], marker="s", color="tab:green",
                  label="vehicle-km / h")
        twin.set_ylabel("vehicle-km per hour", color="tab:green")
        ax.legend(fontsize=7, loc="upper left")
        twin.legend(fontsize=7, loc="lower right")
        grouped(axes[1][1], rows, "fuel_g_per_km")
        axes[1][1].set_ylabel("fuel [g/km]")
        ax = axes[1][2]
        ax.plot(p, [number(r["collisions"]) for r in rows], marker="o", color="k", label="all")
        ax.plot(p, [number(r["collisions_with_controlled"]) for r in rows], marker="s", color="tab:blue",
                label="with a controlled vehicle")
        ax.set_ylabel("collisions (distinct pairs)")
        ax.legend(fontsize=7)
    for ax in axes.flat:
        ax.set_xlabel("P (share of planner-driven vehicles)")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    os.makedirs(os.path.join(suite_dir, "plots"), exist_ok=True)
    out = os.path.join(suite_dir, "plots", f"{scenario}_penetration.png")
    fig.savefig(out, dpi=90)
    plt.close(fig)
    print(out)


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    suite_dir = argv[1]
    rows = read_rows(suite_dir)
    scenarios = argv[2:] or sorted({r["scenario"] for r in rows})
    for scenario in scenarios:
        plot(suite_dir, scenario, rows)


if __name__ == "__main__":
    main(sys.argv)
