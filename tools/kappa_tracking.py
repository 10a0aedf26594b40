#!/usr/bin/env python3
"""kappa_tracking.py RUN_DIR [RUN_DIR...]: how closely the guide line's curvature tracks
the lanes' as SUMO draws them (issue 11, section 3: within 5 % inside arcs), measured along
the path the ego drove, from steps.csv: kappa (guide line) and kappa_lane = ac_lane / v^2
(the lane shapes' curvature, each vertex's turn spread over its half segments).

An arc is a stretch where |kappa_lane| >= --min-kappa (default 0.02 1/m, R <= 50 m) with one
sign; inside it, --edge metres (default 5) are left off at each end (where a continuous-
curvature line must ramp while the lane's curvature steps), and the rest is cut into
--window metre windows (default 5). Each window compares the mean curvatures; it is within
tolerance when |mean guide - mean lane| <= --tolerance (default 0.05) x |mean lane|."""
import argparse
import csv
import math
import os


def profile(run_dir):
    """(s, kappa_guide, kappa_lane) where the ego moved (v > 1 m/s, so ac_lane / v^2 is sound)."""
    out = []
    last_s = None
    with open(os.path.join(run_dir, "steps.csv")) as f:
        for row in csv.DictReader(f):
            v = float(row["v"])
            s = float(row["s"])
            if v <= 1.0 or (last_s is not None and s - last_s < 0.05):
                continue
            out.append((s, float(row["kappa"]), float(row["ac_lane"]) / (v * v)))
            last_s = s
    return out


def arcs(points, min_kappa):
    current = []
    for p in points:
        sign = math.copysign(1.0, p[2])
        if abs(p[2]) >= min_kappa and (not current or math.copysign(1.0, current[-1][2]) == sign):
            current.append(p)
            continue
        if current:
            yield current
        current = [p] if abs(p[2]) >= min_kappa else []
    if current:
        yield current


def windows(arc, edge, width):
    start, end = arc[0][0] + edge, arc[-1][0] - edge
    w = start
    while w + width <= end:
        inside = [p for p in arc if w <= p[0] < w + width]
        if len(inside) >= 3:
            guide = sum(p[1] for p in inside) / len(inside)
            lane = sum(p[2] for p in inside) / len(inside)
            yield w, guide, lane
        w += width


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--min-kappa", type=float, default=0.02)
    parser.add_argument("--edge", type=float, default=5.0)
    parser.add_argument("--window", type=float, default=5.0)
    parser.add_argument("--tolerance", type=float, default=0.05)
    args = parser.parse_args()
    print("| run | arcs | windows | within tolerance | worst window (s, rel. error) | median rel. error |")
    print("|---|---|---|---|---|---|")
    for run in args.runs:
        errors = []
        n_arcs = 0
        for arc in arcs(profile(run), args.min_kappa):
            n_arcs += 1
            for w, guide, lane in windows(arc, args.edge, args.window):
                errors.append((abs(guide - lane) / abs(lane), w))
        if not errors:
            print(f"| {run} | {n_arcs} | 0 | – | – | – |")
            continue
        within = sum(1 for e, _ in errors if e <= args.tolerance)
        worst = max(errors)
        median = sorted(e for e, _ in errors)[len(errors) // 2]
        print(f"| {run} | {n_arcs} | {len(errors)} | {within} ({100.0 * within / len(errors):.0f} %) | "
              f"s = {worst[1]:.0f} m: {100.0 * worst[0]:.1f} % | {100.0 * median:.1f} % |")


if __name__ == "__main__":
    main()
