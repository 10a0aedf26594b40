#!/usr/bin/env python3
"""same_physics.py RUN_A RUN_B [--min-rows N]: two runs of the same scenario and seed
drove the same. steps.csv must match row for row in every column but solve_ms (wall
time), and summary.json in every key but timings and how the run was started. Exit 1
with the first difference. same_physics.py --self-test: fabricated runs, every kind of
difference caught and timings ignored."""
import csv
import json
import os
import subprocess
import sys
import tempfile

TIMING_KEYS = {"wall_s", "realtime_factor", "solve_ms_p50", "solve_ms_p99", "solve_ms_max", "solver_ms_p50",
               "solver_ms_p99", "solve_cpu_ms_p50", "solve_cpu_ms_p99", "solve_cpu_ms_p99_worst",
               "guide_line_ms_max", "command", "config"}
TIMING_COLUMNS = {"solve_ms", "solve_cpu_ms"}


def steps(run):
    with open(f"{run}/steps.csv", newline="") as f:
        rows = list(csv.reader(f))
    keep = [i for i, name in enumerate(rows[0]) if name not in TIMING_COLUMNS]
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


def write_run(folder, rows, summary):
    os.makedirs(folder, exist_ok=True)
    with open(f"{folder}/steps.csv", "w") as f:
        f.write("t,v,rung,solve_ms\n" + "".join(",".join(row) + "\n" for row in rows))
    with open(f"{folder}/summary.json", "w") as f:
        json.dump(summary, f)


def self_test():
    rows = [["0.1", "5", "ipopt", "3.2"], ["0.2", "5.1", "ipopt", "2.9"]]
    summary = {"complete": True, "reason": "end time reached", "steps": 2, "wall_s": 1.0, "command": "a"}
    variants = {  # name: (rows, summary, expected to pass)
        "same": (rows, summary, True),
        "timings only": ([r[:3] + ["9.9"] for r in rows], dict(summary, wall_s=7.0, command="b"), True),
        "a speed": ([rows[0], ["0.2", "5.2", "ipopt", "2.9"]], summary, False),
        "a rung": ([rows[0], ["0.2", "5.1", "slsqp", "2.9"]], summary, False),
        "a row less": (rows[:1], summary, False),
        "a summary key": (rows, dict(summary, steps=3), False),
        "the reason": (rows, dict(summary, reason="ego arrived"), False),
    }
    with tempfile.TemporaryDirectory() as tmp:
        write_run(f"{tmp}/a", rows, summary)
        for name, (other_rows, other_summary, passes) in variants.items():
            write_run(f"{tmp}/{name}", other_rows, other_summary)
            code = subprocess.run([sys.executable, __file__, f"{tmp}/a", f"{tmp}/{name}"],
                                  capture_output=True).returncode
            if (code == 0) != passes:
                sys.exit(f"self-test: '{name}' {'failed' if passes else 'passed'} (exit {code})")
        if subprocess.run([sys.executable, __file__, f"{tmp}/a", f"{tmp}/a", "--min-rows", "3"],
                          capture_output=True).returncode == 0:
            sys.exit("self-test: --min-rows 3 passed on 2 rows")
    print(f"same_physics self-test: {len(variants) + 1} cases")


if __name__ == "__main__":
    self_test() if sys.argv[1:] == ["--self-test"] else main(sys.argv)
