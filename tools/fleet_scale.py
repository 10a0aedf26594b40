#!/usr/bin/env python3
"""fleet_scale.py RUN [RUN ...]: one line per fleet run (`inlane sim ... --ego '' --penetration P`,
README "Fleets"): vehicles controlled, how many drove at once (mean and most, from the
vehicles' steps.csv), real-time factor, per-vehicle planning p99 (median and worst over
vehicles), collisions, stalled seconds, vehicles SUMO inserted over the lateral limit and
the worst |a_c| once settled (guide line / lanes); and what shared plans change (run it
with and without --shared-plans): the smallest and the median per-vehicle min gap, mean
RMS jerk, vehicles that arrived (throughput) and their mean travel time."""
import collections
import csv
import json
import os
import statistics
import sys


def describe(run):
    summary = json.load(open(os.path.join(run, "summary.json")))
    with open(os.path.join(run, "vehicles.csv"), newline="") as f:
        vehicles = list(csv.DictReader(f))
    at_once = collections.Counter()
    for v in vehicles:
        with open(os.path.join(run, "vehicles", v["id"], "steps.csv"), newline="") as f:
            for row in csv.DictReader(f):
                if row["rung"] != "sumo":
                    at_once[row["t"]] += 1
    p99 = [float(v["solve_ms_p99"]) for v in vehicles if v["solve_ms_p99"]]
    cpu_p99 = [float(v["solve_cpu_ms_p99"]) for v in vehicles if v.get("solve_cpu_ms_p99")]
    cpu = (f" (CPU {statistics.median(cpu_p99):.1f} / {max(cpu_p99):.1f} ms, {sum(p > 25 for p in cpu_p99)} "
           f"vehicles over 25)" if cpu_p99 else "")
    gaps = [float(v["min_gap"]) for v in vehicles if v["min_gap"]]
    arrived = [v for v in vehicles if "arrived" in v["reason"]]
    jerk = statistics.mean(float(v["rms_jerk"]) for v in vehicles) if vehicles else float("nan")
    steps = sum(at_once.values())
    return (f"{run}: {len(vehicles)} vehicles, at once mean {steps / max(1, len(at_once)):.1f} "
            f"max {max(at_once.values(), default=0)}, sim {summary['sim_time_s']:.0f} s, "
            f"real-time factor {summary['realtime_factor']:.2f}, planning p99 per vehicle median "
            f"{statistics.median(p99) if p99 else float('nan'):.1f} worst {max(p99, default=float('nan')):.1f} ms{cpu}, "
            f"collisions {summary['collisions']}, stalled {summary['stalled_s']:.1f} s, "
            f"inserted over the limit {summary.get('inserted_over_limit', '?')}, settled max |a_c| "
            f"{summary.get('max_abs_ac_settled', float('nan')):.2f} / {summary.get('max_abs_ac_lane_settled', float('nan')):.2f}; "
            f"min gap {min(gaps, default=float('nan')):.2f} m (median {statistics.median(gaps) if gaps else float('nan'):.2f}), "
            f"mean RMS jerk {jerk:.2f} m/s^3, arrived {len(arrived)} (mean travel time "
            f"{statistics.mean(float(v['travel_time']) for v in arrived) if arrived else float('nan'):.1f} s)")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for run in sys.argv[1:]:
        print(describe(run))
