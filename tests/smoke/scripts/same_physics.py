#!/usr/bin/env python3
"""same_physics.py RUN_A RUN_B [--min-rows N]: two runs of the same scenario and seed
drove the same. steps.csv must match row for row in every column but solve_ms (wall
time), and summary.json in every key but timings and how the run was started. Exit 1
with the first difference."""
import csv
import json
import sys

TIMING_KEYS = {"wall_s", "realtime_factor", "solve_ms_p50", "solve_ms_p99", "solve_ms_max", "solver_ms_p50",
               "solver_ms_p99", "guide_line_ms_max", "command", "config"}


def steps(run):
    with open(f"{run}/steps.csv", newline="") as f:
        rows = list(csv.reader(f))
    keep = [i for i, name in enumerate(rows[0]) if name != "solve_ms"]
    return rows[0], [[row[i] for i in keep] for row in rows[1:]]


def main(argv):
    a, b = argv[1], argv[2]
    min_rows = int(argv[argv.index("--min-rows") + 1]) if "--min-rows" in argv else 1
    header_a, rows_a = steps(a)
    header_b, rows_b = steps(b)
    if header_a != header_b:
        sys.exit(f"steps.csv headers differ: {header_a} vs {header_b}")
    if len(rows_a) < min_rows:
        sys.exit(f"{a}/steps.csv: {len(rows_a)} rows, expected at least {min_rows}")
    for n, (ra, rb) in enumerate(zip(rows_a, rows_b), start=1):
        if ra != rb:
            sys.exit(f"steps.csv row {n} differs:\n  {a}: {ra}\n  {b}: {rb}")
    if len(rows_a) != len(rows_b):
        sys.exit(f"steps.csv: {len(rows_a)} rows in {a}, {len(rows_b)} in {b}")
    sa, sb = (json.load(open(f"{run}/summary.json")) for run in (a, b))
    for key in sorted((set(sa) | set(sb)) - TIMING_KEYS):
        if sa.get(key) != sb.get(key):
            sys.exit(f"summary.json '{key}' differs: {sa.get(key)!r} vs {sb.get(key)!r}")
    print(f"same physics: {len(rows_a)} steps, summary complete={sa['complete']} ({sa['reason']})")


if __name__ == "__main__":
    main(sys.argv)
