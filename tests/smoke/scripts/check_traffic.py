#!/usr/bin/env python3
"""check_traffic.py OUT END_S [--alone]: a fleet run's traffic level (README "Traffic level and
penetration studies"): DIR/traffic.csv with one row per vehicle SUMO drove, its controlled
ones exactly vehicles.csv's (and their lane a_c, travel time and jerk agreeing with
vehicles.csv: the same definitions on the same lane shapes), and summary.json's "traffic"
with both groups (comfort from traffic.csv, trips from SUMO's tripinfo.xml) holding
plausible numbers; vehicles.csv's time_loss filled. --alone: a run with no controlled
vehicle (--ego '' --penetration 0), the controlled groups empty."""
import csv
import json
import math
import os
import sys


def close(a, b, rel, abs_):
    return abs(a - b) <= abs_ + rel * max(abs(a), abs(b))


def main(out, end_s, alone):
    problems = []
    traffic = {r["id"]: r for r in csv.DictReader(open(os.path.join(out, "traffic.csv")))}
    vehicles = list(csv.DictReader(open(os.path.join(out, "vehicles.csv"))))
    summary = json.load(open(os.path.join(out, "summary.json")))
    controlled = {r["id"] for r in traffic.values() if r["controlled"] == "1"}
    departed = {r["id"] for r in vehicles if r["id"] in traffic}
    if controlled != departed:
        problems.append(f"traffic.csv's controlled {sorted(controlled)} != vehicles.csv's {sorted(departed)}")
    for row in vehicles:
        mine = traffic.get(row["id"])
        if mine is None:
            continue
        for key, rel, abs_ in (("travel_time", 0.0, 0.051), ("rms_ac_lane", 0.05, 0.02),
                               ("max_abs_ac_lane", 0.10, 0.05), ("seconds_over_ac_lane", 0.0, 0.31),
                               ("rms_jerk", 0.02, 0.01), ("distance", 0.02, 1.0)):
            if not close(float(row[key]), float(mine[key]), rel, abs_):
                problems.append(f"{row['id']}: {key} vehicles.csv {row[key]} vs traffic.csv {mine[key]}")
        if row["time_loss"] == "" or not 0.0 <= float(row["time_loss"]) <= end_s:
            problems.append(f"{row['id']}: time_loss '{row['time_loss']}'")
    t = summary.get("traffic")
    if not t or "trips" not in t:
        sys.exit(f"summary.json has no traffic level with trips: {list((t or {}).keys())}")
    groups = ("sumo_driven",) if alone else ("controlled", "sumo_driven")
    for group in groups:
        comfort, trips = t["comfort"][group], t["trips"][group]
        if comfort["vehicles"] < 1 or trips["trips"] < 1:
            problems.append(f"{group}: {comfort['vehicles']} vehicles, {trips['trips']} trips")
            continue
        if not 0.0 <= comfort["share_over_ac_lane"] <= 1.0:
            problems.append(f"{group}: share over the limit {comfort['share_over_ac_lane']}")
        if not 0.0 < comfort["rms_jerk"]["mean"] < 100.0:
            problems.append(f"{group}: mean RMS jerk {comfort['rms_jerk']['mean']}")
        if not 0.0 <= trips["time_loss_s"]["mean"] <= trips["duration_s"]["mean"] <= end_s:
            problems.append(f"{group}: time loss {trips['time_loss_s']['mean']}, duration {trips['duration_s']['mean']}")
        if trips["time_loss_s"]["p50"] > trips["time_loss_s"]["p95"]:
            problems.append(f"{group}: time loss p50 > p95")
        fuel = trips["fuel_g_per_km"]
        if fuel is None or not 20.0 < fuel < 500.0:  # petrol cars, HBEFA3: ~40-150 g/km
            problems.append(f"{group}: fuel {fuel} g/km")
    if alone and (t["comfort"]["controlled"]["vehicles"] != 0 or t["trips"]["controlled"]["trips"] != 0):
        problems.append("a run with no controlled vehicle has controlled trips")
    if t["comfort"]["all"]["vehicles"] != len(traffic) or t["trips"]["all"]["trips"] != len(traffic):
        problems.append(f"{len(traffic)} vehicles in traffic.csv, summary says {t['comfort']['all']['vehicles']} "
                        f"/ tripinfo {t['trips']['all']['trips']}")
    if not t["emission_classes"]:
        problems.append("no emission class recorded")
    if not math.isfinite(t["trips"]["throughput"]["arrived_per_hour"]):
        problems.append("throughput not finite")
    if problems:
        sys.exit("; ".join(problems))
    c = t["comfort"]["all"]
    print(f"traffic ok: {len(traffic)} vehicles ({len(controlled)} controlled), share over a_c,max "
          f"{c['share_over_ac_lane']:.3f}, mean time loss {t['trips']['all']['time_loss_s']['mean']:.1f} s, "
          f"{t['trips']['all']['fuel_g_per_km']:.0f} g/km fuel, classes {sorted(set(t['emission_classes'].values()))}")


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]), "--alone" in sys.argv[3:])
