#!/usr/bin/env python3
"""same_fleet.py RUN_A RUN_B [--min-vehicles N]: two fleet runs (README "Fleets") drove the
same: the same vehicles in vehicles.csv, and each vehicle's steps.csv and summary.json the
same but for timings (same_physics.py on every DIR/vehicles/ID/)."""
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import same_physics  # noqa: E402


def ids(run):
    with open(os.path.join(run, "vehicles.csv"), newline="") as f:
        return [row["id"] for row in csv.DictReader(f)]


def main(argv):
    a, b = argv[1], argv[2]
    min_vehicles = int(argv[argv.index("--min-vehicles") + 1]) if "--min-vehicles" in argv else 1
    ids_a, ids_b = ids(a), ids(b)
    if ids_a != ids_b:
        sys.exit(f"vehicles.csv lists other vehicles: {ids_a} vs {ids_b}")
    if len(ids_a) < min_vehicles:
        sys.exit(f"{len(ids_a)} vehicles, expected at least {min_vehicles}")
    for vehicle in ids_a:
        same_physics.main(["", os.path.join(a, "vehicles", vehicle), os.path.join(b, "vehicles", vehicle)])
    print(f"same fleet: {len(ids_a)} vehicles")


if __name__ == "__main__":
    main(sys.argv)
