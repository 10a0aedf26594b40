#!/usr/bin/python3
"""The README's Results table from a suite's summary.csv.

    tools/results_table.py runs/study/summary.csv [--scenarios a10kw,braunschweig]

One Markdown row per scenario x controller x preset, in the file's order: arrival,
distance, travel time, max |a_c| on the guide line / on the lanes, seconds over the
limit, jerk, min gap, collisions, stalled seconds, solve p50 / p99, not optimal,
SUMO-clipped steps and real-time factor. Standard library only.
"""
import argparse
import csv
import math
import sys

COLUMNS = [
    "scenario", "controller", "arrived", "distance [m]", "travel time [s]",
    "max \\|a_c\\| guide / lanes [m/s²]", "over limit [s]", "RMS jerk [m/s³]",
    "max \\|jerk\\| [m/s³]", "min gap [m]", "collisions", "stalled [s]",
    "solve p50 / p99 [ms]", "not optimal [%]", "SUMO clipped [steps]", "real-time factor",
]


def number(text, digits):
    try:
        value = float(text)
    except (TypeError, ValueError):
        return "–"
    if not math.isfinite(value):
        return "–"
    return f"{value:.{digits}f}"


def row(r):
    controller = r["controller"] + (f"/{r['preset']}" if r.get("preset") else "")
    planner = r["controller"] == "planner"
    arrived = "yes" if "arrived" in r.get("reason", "") else "no"
    solve = f"{number(r['solve_ms_p50'], 1)} / {number(r['solve_ms_p99'], 1)}" if planner else "–"
    return [
        r["scenario"], controller, arrived, number(r["distance_m"], 0), number(r["travel_time_s"], 1),
        f"{number(r['max_abs_ac'], 2)} / {number(r['max_abs_ac_lane'], 2)}", number(r["seconds_over_ac"], 1),
        number(r["rms_jerk"], 2), number(r["max_abs_jerk"], 1), number(r["min_gap_m"], 2), r["collisions"],
        number(r["stalled_s"], 1), solve, number(r["not_optimal_pct"], 1) if planner else "–",
        r["sumo_clipped_steps"] if planner else "–", number(r["realtime_factor"], 1),
    ]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("summary_csv")
    parser.add_argument("--scenarios", default="", help="comma-separated; default: all")
    args = parser.parse_args()
    wanted = {s for s in args.scenarios.split(",") if s}
    try:
        with open(args.summary_csv, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"results_table.py: {args.summary_csv}: {e.strerror}")
    missing = {"scenario", "controller", "reason", "distance_m", "max_abs_ac_lane"} - set(rows[0] if rows else {})
    if not rows or missing:
        sys.exit(f"results_table.py: {args.summary_csv}: expected a suite summary.csv, missing {sorted(missing) or 'rows'}")
    print("| " + " | ".join(COLUMNS) + " |")
    print("|" + "---|" * len(COLUMNS))
    for r in rows:
        if not wanted or r["scenario"] in wanted:
            print("| " + " | ".join(row(r)) + " |")


if __name__ == "__main__":
    main()
