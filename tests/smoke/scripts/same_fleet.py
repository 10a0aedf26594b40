#!/usr/bin/env python3
"""same_fleet.py RUN_A RUN_B [--min-vehicles N] [--tolerance REL]: two fleet runs (README
"Fleets") drove the same: the same vehicles in vehicles.csv, and each vehicle's steps.csv
row by row and summary.json key by key the same but for timings (same_physics.py's rules).
With --tolerance, numbers may differ by that much relative (1e-9 absolute near 0) and the
rows that are not bitwise identical are counted; fleet_threads_same asks for bitwise
(README "Fleets": why inlane loads the reference BLAS)."""
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import same_physics  # noqa: E402


def ids(run):
    with open(os.path.join(run, "vehicles.csv"), newline="") as f:
        return [row["id"] for row in csv.DictReader(f)]


def same_value(a, b, tolerance):
    if a == b:
        return True
    try:
        x, y = float(a), float(b)
    except ValueError:
        return False
    if math.isnan(x) or math.isnan(y):
        return False
    return abs(x - y) <= max(1e-9, tolerance * max(abs(x), abs(y)))


def compare_vehicle(a, b, tolerance):
    """Rows that differ at all (within the tolerance); exits at a difference beyond it."""
    header_a, rows_a = same_physics.steps(a)
    header_b, rows_b = same_physics.steps(b)
    if header_a != header_b or len(rows_a) != len(rows_b):
        sys.exit(f"{a} vs {b}: steps.csv headers or row counts differ ({len(rows_a)} vs {len(rows_b)})")
    inexact = 0
    for n, (ra, rb) in enumerate(zip(rows_a, rows_b), start=1):
        if ra == rb:
            continue
        if not all(same_value(x, y, tolerance) for x, y in zip(ra, rb)):
            sys.exit(f"steps.csv row {n} differs:\n  {a}: {ra}\n  {b}: {rb}")
        inexact += 1
    sa, sb = (json.load(open(os.path.join(run, "summary.json"))) for run in (a, b))
    for key in sorted((set(sa) | set(sb)) - same_physics.TIMING_KEYS):
        va, vb = sa.get(key), sb.get(key)
        if va != vb and not (isinstance(va, (int, float)) and isinstance(vb, (int, float)) and
                             same_value(va, vb, tolerance)):
            sys.exit(f"{a}/summary.json '{key}' differs: {va!r} vs {vb!r}")
    return inexact, len(rows_a)


def main(argv):
    a, b = argv[1], argv[2]
    min_vehicles = int(argv[argv.index("--min-vehicles") + 1]) if "--min-vehicles" in argv else 1
    tolerance = float(argv[argv.index("--tolerance") + 1]) if "--tolerance" in argv else 0.0
    ids_a, ids_b = ids(a), ids(b)
    if ids_a != ids_b:
        sys.exit(f"vehicles.csv lists other vehicles: {ids_a} vs {ids_b}")
    if len(ids_a) < min_vehicles:
        sys.exit(f"{len(ids_a)} vehicles, expected at least {min_vehicles}")
    inexact = rows = 0
    for vehicle in ids_a:
        d, n = compare_vehicle(os.path.join(a, "vehicles", vehicle), os.path.join(b, "vehicles", vehicle), tolerance)
        inexact += d
        rows += n
    print(f"same fleet: {len(ids_a)} vehicles, {rows - inexact} of {rows} rows bitwise identical, "
          f"{inexact} within {tolerance:g}")


if __name__ == "__main__":
    main(sys.argv)
