#!/usr/bin/python3
"""Runs `inlane sim` with a test-only fault (INLANE_FAULT, planner/solvers/fault_injection.hpp)
and checks that the run survived it (issue 15 section 4):

    check_fault_run.py --fault ipopt_fail@t=5 --at 5 [checks] DIR -- INLANE SIM ARGS...

- the exit code is the expected one (0; 1 for a run that cannot finish, e.g. sim_end);
- summary.json is complete JSON, lists the fault in "injected_faults", says complete or
  not as expected, and its steps and rung counts agree with steps.csv;
- steps.csv has its header and one row per SUMO step, without gaps, up to the end (or
  the fault's end of the run), no NaN anywhere, no inf outside gap/ttc/v_envelope;
- the vehicle is commanded every step (no row with rung "sumo"), and from the fault's
  time (to --until) the rungs are what the fallback must give (--rung-after: at least one of these;
  --no-rung-after: none of these), without emergency braking (a >= --min-a).
Prints "fault run ok" when every check passes; exit 1 otherwise, 2 on usage errors.
"""
import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys

STEP_COLUMNS = ["t", "s", "x", "y", "v", "a", "jerk", "kappa", "ac", "ac_lane", "speed_limit", "v_envelope",
                "gap", "ttc", "rung", "solve_ms", "solve_cpu_ms"]
INF_OK = {"gap", "ttc", "v_envelope"}  # inf: no leader / not closing / no envelope


def main():
    if "--" not in sys.argv:
        print("check_fault_run.py: expected -- INLANE SIM ARGS...", file=sys.stderr)
        return 2
    cut = sys.argv.index("--")
    p = argparse.ArgumentParser()
    p.add_argument("dir")
    p.add_argument("--fault", required=True, help="the INLANE_FAULT value")
    p.add_argument("--at", type=float, required=True, help="SUMO time the fault starts")
    p.add_argument("--end", type=float, required=True, help="the run's --end")
    p.add_argument("--exit", type=int, default=0, help="expected exit code")
    p.add_argument("--incomplete", action="store_true", help="the run must end incomplete")
    p.add_argument("--reason", default="", help="a text the summary's reason must contain")
    p.add_argument("--ends-at", type=float, help="the last steps.csv row's t (default --end)")
    p.add_argument("--until", type=float, default=math.inf, help="the rung checks end here (the fault's end)")
    p.add_argument("--rung-after", default="", help="comma-separated: one of these rungs appears from --at on")
    p.add_argument("--no-rung-after", default="", help="comma-separated: none of these rungs from --at on")
    p.add_argument("--status", default="", help="a status_counts key the summary must have")
    p.add_argument("--guide-failures", action="store_true", help="summary guide_line_failures > 0")
    p.add_argument("--min-a", type=float, default=-8.0, help="no row's a below this (emergency braking)")
    p.add_argument("--step", type=float, default=0.1)
    args = p.parse_args(sys.argv[1:cut])
    command = sys.argv[cut + 1:]
    if os.path.isdir(args.dir):
        shutil.rmtree(args.dir)
    env = dict(os.environ, INLANE_FAULT=args.fault, SUMO_HOME=os.environ.get("SUMO_HOME", "/usr/share/sumo"))
    proc = subprocess.run(command, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    failures = []
    if proc.returncode != args.exit:
        failures.append(f"exit code {proc.returncode}, expected {args.exit}: {proc.stderr.strip()[-300:]}")

    try:
        with open(os.path.join(args.dir, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        print(f"summary.json: {e}")
        return 1
    name = args.fault.split("@")[0]
    injected = summary.get("injected_faults") or []
    if not any(line.startswith(name + ":") for line in injected):
        failures.append(f"summary injected_faults {injected} does not list {name}")
    if summary.get("complete") is not (not args.incomplete):
        failures.append(f"summary complete = {summary.get('complete')} ({summary.get('reason')})")
    if args.reason and args.reason not in (summary.get("reason") or ""):
        failures.append(f"summary reason '{summary.get('reason')}' does not say '{args.reason}'")
    if args.status and args.status not in (summary.get("status_counts") or {}):
        failures.append(f"summary status_counts {summary.get('status_counts')} has no '{args.status}'")
    if args.guide_failures and not summary.get("guide_line_failures"):
        failures.append("summary guide_line_failures is 0")

    with open(os.path.join(args.dir, "steps.csv"), newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        rows = [dict(zip(header or [], r)) for r in reader]
    if header != STEP_COLUMNS:
        failures.append(f"steps.csv header {header}")
    if not rows:
        failures.append("steps.csv has no rows")
    times = []
    for i, row in enumerate(rows):
        if len(row) != len(STEP_COLUMNS):
            failures.append(f"steps.csv row {i + 2}: {len(row)} cells")
            break
        for key, value in row.items():
            if key == "rung":
                continue
            try:
                x = float(value)
            except ValueError:
                failures.append(f"steps.csv row {i + 2} {key} = '{value}'")
                continue
            if math.isnan(x) or (math.isinf(x) and key not in INF_OK):
                failures.append(f"steps.csv row {i + 2} {key} = {value}")
        times.append(float(row["t"]))
    for a, b in zip(times, times[1:]):
        if abs(b - a - args.step) > 1e-6:
            failures.append(f"steps.csv: a gap from t = {a} to {b}")
            break
    ends_at = args.ends_at if args.ends_at is not None else args.end
    if times and abs(times[-1] - ends_at) > args.step + 1e-6:
        failures.append(f"steps.csv ends at t = {times[-1]}, expected {ends_at}")
    if summary.get("steps") != len(rows):
        failures.append(f"summary steps {summary.get('steps')} != {len(rows)} steps.csv rows")
    counts = summary.get("rung_counts") or {}
    if sum(counts.values()) != len(rows):
        failures.append(f"summary rung_counts {counts} do not add up to {len(rows)} rows")
    sumo_rows = [r["t"] for r in rows if r["rung"] == "sumo"]
    if sumo_rows:
        failures.append(f"not commanded (rung sumo) at t = {sumo_rows[:5]}")
    after = [r for r in rows if args.at - 1e-9 <= float(r["t"]) < args.until - 1e-9]
    rungs_after = {r["rung"] for r in after}
    wanted = {x for x in args.rung_after.split(",") if x}
    if wanted and not wanted & rungs_after:
        failures.append(f"rungs from t = {args.at}: {sorted(rungs_after)}, none of {sorted(wanted)}")
    banned = {x for x in args.no_rung_after.split(",") if x} & rungs_after
    if banned:
        failures.append(f"rungs from t = {args.at} include {sorted(banned)}")
    hard = [(r["t"], r["a"]) for r in rows if float(r["a"]) < args.min_a]
    if hard:
        failures.append(f"emergency braking: a < {args.min_a} at {hard[:3]}")
    for line in failures:
        print(line)
    if failures:
        return 1
    print(f"fault run ok: {name}, {len(rows)} steps, rungs from t = {args.at}: {sorted(rungs_after)}, "
          f"injected {injected}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
