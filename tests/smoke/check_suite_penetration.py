#!/usr/bin/env python3
"""check_suite_penetration.py INLANE OUT: `inlane suite --penetration 0,0.2` on a short
scurve-traffic (random traffic, prefill in the bends): one fleet run per share, the largest
first, penetration.csv with one complete row per share whose numbers come from the runs'
summary.json (the traffic level), report.md's table and the plot tools/penetration_report.py
draws; a second call with --resume keeps both runs (their summary.json untouched). Bad
shares are a usage error (exit 2)."""
import csv
import json
import os
import shutil
import subprocess
import sys


def run(inlane, out, *extra):
    cmd = [inlane, "suite", "--scenarios", "scurve-traffic", "--penetration", "0,0.2", "--end", "8", "--jobs", "2",
           "--out", out, *extra]
    return subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, "SUMO_HOME": "/usr/share/sumo"})


def main(inlane, out):
    shutil.rmtree(out, ignore_errors=True)
    first = run(inlane, out)
    if first.returncode != 0:
        sys.exit(f"suite exit {first.returncode}: {first.stderr[-2000:]}")
    problems = []
    rows = list(csv.DictReader(open(os.path.join(out, "penetration.csv"))))
    if [r["penetration"] for r in rows] != ["0.20", "0.00"]:
        problems.append(f"rows {[r['penetration'] for r in rows]}, expected 0.20 then 0.00 (largest first)")
    for r in rows:
        summary = json.load(open(os.path.join(out, r["run_dir"], "summary.json")))
        t = summary["traffic"]
        if r["complete"] != "1":
            problems.append(f"P {r['penetration']}: {r['reason']}")
        if int(r["vehicles"]) != t["comfort"]["all"]["vehicles"] or int(r["vehicles"]) < 20:
            problems.append(f"P {r['penetration']}: {r['vehicles']} vehicles")
        expected_controlled = 0 if r["penetration"] == "0.00" else 1
        if (int(r["controlled_vehicles"]) > 0) != bool(expected_controlled):
            problems.append(f"P {r['penetration']}: {r['controlled_vehicles']} controlled")
        if abs(float(r["time_loss_s"]) - t["trips"]["all"]["time_loss_s"]["mean"]) > 1e-3:
            problems.append(f"P {r['penetration']}: time loss {r['time_loss_s']} vs summary.json")
        if abs(float(r["share_over_ac_lane"]) - t["comfort"]["all"]["share_over_ac_lane"]) > 1e-5:
            problems.append(f"P {r['penetration']}: share over {r['share_over_ac_lane']} vs summary.json")
    report = open(os.path.join(out, "report.md")).read()
    if "| [0.00](scurve-traffic/p-0.00)" not in report or "| [0.20](scurve-traffic/p-0.20)" not in report:
        problems.append("report.md lacks the two rows")
    if not os.path.getsize(os.path.join(out, "plots", "scurve-traffic_penetration.png")) > 10000:
        problems.append("no penetration plot")
    before = os.path.getmtime(os.path.join(out, "scurve-traffic", "p-0.20", "summary.json"))
    again = run(inlane, out, "--resume", "--no-plots")
    if again.returncode != 0 or again.stderr.count("(complete, --resume)") != 2:
        problems.append(f"--resume: exit {again.returncode}, {again.stderr[-500:]}")
    if os.path.getmtime(os.path.join(out, "scurve-traffic", "p-0.20", "summary.json")) != before:
        problems.append("--resume ran p-0.20 again")
    bad = subprocess.run([inlane, "suite", "--penetration", "0,1.5", "--out", out + "-bad"], capture_output=True, text=True)
    if bad.returncode != 2 or "--penetration" not in bad.stderr:
        problems.append(f"--penetration 0,1.5: exit {bad.returncode}, {bad.stderr.strip()}")
    if problems:
        sys.exit("; ".join(problems))
    print(f"penetration study ok: {len(rows)} runs")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
