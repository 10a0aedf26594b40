#!/usr/bin/env python3
"""check_fleet.py OUT MIN_VEHICLES [--skip-ac] [--shared-plans]: a fleet run's files (README "Fleets"): vehicles.csv with
one row per controlled vehicle, each vehicle's own folder with its steps.csv and
summary.json, and the fleet's summary.json agreeing with them; every vehicle under the
lateral limit on the guide line and on the lanes (+0.05), no collision, no stall.
--skip-ac judges the lateral limit only once a vehicle is within it (the settled maxima):
vehicles SUMO inserts at full speed in a bend (scenario prefill, departSpeed max at random
positions) start over it, whoever drives.
--shared-plans: some controlled vehicle predicted a controlled neighbour by its plan."""
import csv
import json
import os
import sys


def main(out, min_vehicles, check_ac, check_shared):
    with open(os.path.join(out, "vehicles.csv")) as f:
        rows = list(csv.DictReader(f))
    summary = json.load(open(os.path.join(out, "summary.json")))
    problems = []
    if len(rows) < min_vehicles:
        problems.append(f"{len(rows)} vehicles controlled, expected at least {min_vehicles}")
    if summary["vehicles"] != len(rows):
        problems.append(f"summary.json says {summary['vehicles']} vehicles, vehicles.csv has {len(rows)}")
    limit = summary["ac_limit_mps2"] + 0.05
    shared = 0
    for row in rows:
        folder = os.path.join(out, "vehicles", row["id"])
        with open(os.path.join(folder, "steps.csv")) as f:
            steps = sum(1 for _ in f) - 1
        own = json.load(open(os.path.join(folder, "summary.json")))
        shared += own.get("shared_plan_predictions", 0)
        if own["ego"] != row["id"]:
            problems.append(f"{folder}/summary.json is about {own['ego']}")
        if steps < 10:
            problems.append(f"{row['id']}: {steps} steps")
        keys = ("max_abs_ac", "max_abs_ac_lane") if check_ac else ()
        for key in keys + ("max_abs_ac_settled", "max_abs_ac_lane_settled"):
            if float(row[key]) > limit:
                problems.append(f"{row['id']}: {key} {row[key]} > {limit}")
        if int(row["collisions"]) != 0:
            problems.append(f"{row['id']}: {row['collisions']} collision steps")
        if float(row["stalled"]) > 0.0:
            problems.append(f"{row['id']}: stalled {row['stalled']} s")
    if check_shared and shared == 0:
        problems.append("no controlled neighbour was predicted by its shared plan")
    if problems:
        sys.exit("; ".join(problems))
    print(f"fleet ok: {len(rows)} vehicles, {summary['vehicles_complete']} complete, "
          f"max |a_c| {summary['max_abs_ac']:.2f} / {summary['max_abs_ac_lane']:.2f}, "
          f"{shared} predictions from shared plans, {summary['inserted_over_limit']} inserted over the limit, "
          f"settled max |a_c| {summary['max_abs_ac_settled']:.2f} / {summary['max_abs_ac_lane_settled']:.2f}")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]), "--skip-ac" not in sys.argv[3:], "--shared-plans" in sys.argv[3:])
