#!/usr/bin/python3
"""Do two `inlane sweep` folders hold the same results? (e.g. one run by Slurm, one locally)

usage: compare_sweeps.py SWEEP_A SWEEP_B

Compares summary.csv row by row: the same runs (index, scenario, controller, preset,
seed, run folder), every run complete, and every column identical except the timing
ones (solve_ms_*, solver_ms_*, budget_overruns, guide_line_ms_max, wall_s,
realtime_factor: the machine's, not the simulation's). Then report.md line by line,
leaving out the solve-time rows. Prints what differs; exit 0 when nothing does.
"""
import csv
import os
import sys

TIMING_PREFIXES = ("solve_ms", "solver_ms")
TIMING_KEYS = {"budget_overruns", "guide_line_ms_max", "wall_s", "realtime_factor"}


def timing(column):
    return column.startswith(TIMING_PREFIXES) or column in TIMING_KEYS


def rows_of(sweep):
    with open(os.path.join(sweep, "summary.csv"), newline="") as f:
        reader = csv.DictReader(f)
        return reader.fieldnames, list(reader)


def report_lines(sweep):
    with open(os.path.join(sweep, "report.md")) as f:
        return [line for line in f if not line.startswith("| solve p99")]


def main(a, b):
    problems = []
    columns_a, rows_a = rows_of(a)
    columns_b, rows_b = rows_of(b)
    if columns_a != columns_b:
        problems.append(f"summary.csv columns differ:\n  {columns_a}\n  {columns_b}")
    if len(rows_a) != len(rows_b):
        problems.append(f"summary.csv: {len(rows_a)} rows vs {len(rows_b)}")
    physics = [c for c in columns_a if not timing(c)]
    compared = 0
    for ra, rb in zip(rows_a, rows_b):
        for row, where in ((ra, a), (rb, b)):
            if row["status"] != "complete":
                problems.append(f"{where}: run {row['index']} is {row['status']}: {row['reason']}")
        for column in physics:
            compared += 1
            if ra.get(column) != rb.get(column):
                problems.append(f"run {ra['index']} ({ra['run_dir']}): {column} {ra.get(column)!r} vs {rb.get(column)!r}")
    lines_a, lines_b = report_lines(a), report_lines(b)
    for number, (la, lb) in enumerate(zip(lines_a, lines_b), 1):
        if la != lb:
            problems.append(f"report.md line {number} differs:\n  {la.rstrip()}\n  {lb.rstrip()}")
    if len(lines_a) != len(lines_b):
        problems.append(f"report.md: {len(lines_a)} lines vs {len(lines_b)}")
    if problems:
        print("compare_sweeps: " + "\ncompare_sweeps: ".join(problems), file=sys.stderr)
        return 1
    print(f"compare_sweeps: {len(rows_a)} runs, {len(physics)} physics columns ({compared} values) identical, "
          f"report.md identical but for solve times")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: compare_sweeps.py SWEEP_A SWEEP_B")
    sys.exit(main(sys.argv[1], sys.argv[2]))
