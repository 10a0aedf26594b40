#!/usr/bin/env python3
"""same_fleet.py RUN_A RUN_B [--min-vehicles N]: two fleet runs (README
"Fleets") drove the same: the same vehicles in vehicles.csv, and each vehicle's steps.csv
row by row and summary.json key by key the same but for timings (same_physics.py's rules),
bitwise (README "Fleets": why inlane loads the reference BLAS)."""
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import same_physics  # noqa: E402


def ids(run):
    with open(os.path.join(run, "vehicles.csv"), newline="") as f:
        return [row["id"] for row in csv.DictReader(f)]


def compare_vehicle(a, b):
    """Exits at the first difference; returns the number of rows compared."""
    header_a, rows_a = same_physics.steps(a)
    header_b, rows_b = same_physics.steps(b)
    if header_a != header_b or len(rows_a) != len(rows_b):
        sys.exit(f"{a} vs {b}: steps.csv headers or row counts differ ({len(rows_a)} vs {len(rows_b)})")
    for n, (ra, rb) in enumerate(zip(rows_a, rows_b), start=1):
        if ra != rb:
            sys.exit(f"steps.csv row {n} differs:\n  {a}: {ra}\n  {b}: {rb}")
    sa, sb = (json.load(open(os.path.join(run, "summary.json"))) for run in (a, b))
    for key in sorted((set(sa) | set(sb)) - same_physics.TIMING_KEYS):
        if sa.get(key) != sb.get(key):
            sys.exit(f"{a}/summary.json '{key}' differs: {sa.get(key)!r} vs {sb.get(key)!r}")
    return len(rows_a)


def main(argv):
    a, b = argv[1], argv[2]
    min_vehicles = int(argv[argv.index("--min-vehicles") + 1]) if "--min-vehicles" in argv else 1
    ids_a, ids_b = ids(a), ids(b)
    if ids_a != ids_b:
        sys.exit(f"vehicles.csv lists other vehicles: {ids_a} vs {ids_b}")
    if len(ids_a) < min_vehicles:
        sys.exit(f"{len(ids_a)} vehicles, expected at least {min_vehicles}")
    rows = sum(compare_vehicle(os.path.join(a, "vehicles", v), os.path.join(b, "vehicles", v)) for v in ids_a)
    print(f"same fleet: {len(ids_a)} vehicles, {rows} of {rows} rows bitwise identical")


if __name__ == "__main__":
    main(sys.argv)
