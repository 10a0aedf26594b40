#!/usr/bin/python3
"""`inlane suite --jobs 1` and `--jobs 2` give the same physics.

usage: check_suite_jobs.py INLANE_EXE WORK_DIR

Runs the same short suite (uturn, uturn-stop; both presets and SUMO's driver) one run
at a time and two at once, into two folders, and compares every column of summary.csv
except the timings (solve times, real-time factor) and the `jobs` column itself, which
must say 1 and 2. report.md must say how many runs ran at once.
"""
import csv
import os
import shutil
import subprocess
import sys

TIMING_COLUMNS = {"solve_ms_p50", "solve_ms_p99", "realtime_factor", "jobs"}


def fail(message):
    print("check_suite_jobs: " + message, file=sys.stderr)
    sys.exit(1)


def run_suite(exe, out, jobs):
    result = subprocess.run([exe, "suite", "--scenarios", "uturn,uturn-stop", "--end", "15", "--seed", "42",
                             "--no-plots", "--jobs", str(jobs), "--out", out],
                            stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=900)
    if result.returncode != 0:
        fail(f"--jobs {jobs}: exit {result.returncode}: {result.stderr[-800:]}")
    if f"{jobs} at once" not in result.stderr:
        fail(f"--jobs {jobs}: progress does not say how many run at once: {result.stderr[:300]}")
    if "\r" in result.stderr:
        fail(f"--jobs {jobs}: progress redraws lines (\\r) although stderr is not a terminal")
    with open(os.path.join(out, "summary.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    report = open(os.path.join(out, "report.md")).read()
    if f"runs at once: {jobs}" not in report or f"real-time factor, {jobs} at once" not in report:
        fail(f"--jobs {jobs}: report.md does not say that {jobs} ran at once")
    return rows


def main(exe, work):
    shutil.rmtree(work, ignore_errors=True)
    serial = run_suite(exe, os.path.join(work, "jobs1"), 1)
    parallel = run_suite(exe, os.path.join(work, "jobs2"), 2)
    if len(serial) != 6 or len(parallel) != 6:
        fail(f"expected 6 rows (2 scenarios x 3 controllers), got {len(serial)} and {len(parallel)}")
    compared = [c for c in serial[0] if c not in TIMING_COLUMNS]
    for one, two in zip(serial, parallel):
        name = one["run_dir"]
        if one["complete"] != "1":
            fail(f"{name}: did not complete: {one['reason']}")
        if one["jobs"] != "1" or two["jobs"] != "2":
            fail(f"{name}: jobs column {one['jobs']} / {two['jobs']}, expected 1 / 2")
        for c in compared:
            if one[c] != two[c]:
                fail(f"{name}: {c} is {one[c]!r} with --jobs 1 but {two[c]!r} with --jobs 2")
    print(f"check_suite_jobs: ok ({len(compared)} columns x {len(serial)} runs identical)")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        fail("usage: check_suite_jobs.py INLANE_EXE WORK_DIR")
    main(*sys.argv[1:])
