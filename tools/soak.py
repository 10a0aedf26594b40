#!/usr/bin/env python3
"""Soak run (issue 15 section 5): a fleet of planner-driven vehicles on a real-world
net for a long stretch of simulated time, with what an unattended run must not do
measured: crashes, NaN in the outputs, collisions of planner-driven vehicles, memory
growth and planning-time drift.

    tools/soak.py --out runs/soak                      # one hour on osm-town (README)
    tools/soak.py --duration 120 --out runs/soak-short # the 2-minute smoke version
    tools/soak.py --period 3 --planner-options "--solver stagewise" --out runs/soak-sw
    tools/soak.py --planner-options "--controller sumo" ...  # the same traffic, SUMO drives

It writes OUT/traffic.rou.xml (randomTrips, seeded: the scenario's own traffic ends at
900 s, so a soak generates its own for the whole duration, one car a second as the
scenario), runs `inlane sim --ego '' --penetration P` (a share P of the departing cars,
so that planner-driven vehicles keep departing all along), samples the process's RSS
(/proc/PID/status VmRSS) every few wall seconds together with the simulated time it
has reached (the newest steps.csv row), and writes OUT/report.json and OUT/report.md:
the exit code, steps and files with NaN or inf, collisions (SUMO's collision output)
and teleports (SUMO's warnings) with a planner-driven vehicle in them, RSS and SUMO's
vehicles in the net (its summary output) per simulated minute, the RSS growth over the
last 30 minutes (a least-squares line through those samples, end against start), and
the planning time p50/p99 of planner-commanded steps in the first and last 10 minutes,
in the planning thread's CPU time (steps.csv solve_cpu_ms: on a shared machine wall time
measures the load, not the planner) and in wall time (solve_ms). Exit 0 when every
check passes, 1 when one fails, 2 on bad usage.
"""
import argparse
import csv
import glob
import json
import math
import os
import re
import shlex
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SUMO_HOME = os.environ.get("SUMO_HOME", "/usr/share/sumo")
# randomTrips and duarouter need it too (unset, duarouter fails to read the trips).
os.environ["SUMO_HOME"] = SUMO_HOME

SCENARIOS = {
    # config, net, route files kept from the config (the ego's file and the prefill)
    "osm-town": ("routes/osm-town.sumocfg", "nets/sumo-tools/osm-town.net.xml",
                 ["routes/osm-town.rou.xml", "routes/generated/osm-town.prefill.rou.xml"], 1.0),
}


def generate_traffic(net, out_file, duration, period, seed):
    scratch = out_file + ".d"
    os.makedirs(scratch, exist_ok=True)
    cmd = [sys.executable, os.path.join(SUMO_HOME, "tools", "randomTrips.py"), "--net-file", net,
           "--route-file", out_file, "--output-trip-file", os.path.join(scratch, "trips.xml"),
           "--seed", str(seed), "--begin", "1", "--end", str(duration), "--period", str(period),
           "--min-distance", "300", "--prefix", "soak", "--vehicle-class", "passenger",
           "--trip-attributes", 'departLane="best" departSpeed="max"']
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, cwd=scratch)


def rss_kb(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        return None
    return None


def last_sim_time(run_dir):
    """The largest t in the last rows of the newest steps.csv files (the fleet's
    vehicles write as they go)."""
    files = glob.glob(os.path.join(run_dir, "vehicles", "*", "steps.csv"))
    files += glob.glob(os.path.join(run_dir, "steps.csv"))
    best = None
    files.sort(key=lambda p: os.path.getmtime(p) if os.path.exists(p) else 0, reverse=True)
    for path in files[:3]:
        try:
            with open(path, "rb") as f:
                f.seek(0, os.SEEK_END)
                size = f.tell()
                f.seek(max(0, size - 400))
                lines = f.read().decode("utf-8", "replace").splitlines()
            for line in reversed(lines):
                field = line.split(",")[0]
                try:
                    t = float(field)
                    best = t if best is None else max(best, t)
                    break
                except ValueError:
                    continue
        except OSError:
            continue
    return best


def percentile(values, q):
    if not values:
        return None
    v = sorted(values)
    k = (len(v) - 1) * q
    lo, hi = math.floor(k), math.ceil(k)
    return v[lo] + (v[hi] - v[lo]) * (k - lo)


def fit_growth_percent(points):
    """Least-squares line through (t, rss); its growth from the first to the last t, %."""
    if len(points) < 2:
        return None
    n = len(points)
    mt = sum(t for t, _ in points) / n
    mr = sum(r for _, r in points) / n
    stt = sum((t - mt) ** 2 for t, _ in points)
    if stt == 0:
        return None
    slope = sum((t - mt) * (r - mr) for t, r in points) / stt
    t0, t1 = points[0][0], points[-1][0]
    start = mr + slope * (t0 - mt)
    return 100.0 * slope * (t1 - t0) / start, slope


def scan_outputs(run_dir, duration):
    """NaN/inf cells and planning times of every vehicle's steps.csv: per window
    (first, last) the lists of solve_ms (wall) and solve_cpu_ms (CPU)."""
    bad_cells, files, rows = [], 0, 0
    first, last = {"wall": [], "cpu": []}, {"wall": [], "cpu": []}
    per_window = {}  # window index -> CPU times, for the drift across the whole run
    driven_seconds = set()  # whole simulated seconds with a planner-driven vehicle in them
    window = min(600.0, duration / 3.0)
    for path in sorted(glob.glob(os.path.join(run_dir, "vehicles", "*", "steps.csv"))):
        files += 1
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            for row in reader:
                rows += 1
                for key, value in row.items():
                    if value is None or key in ("rung",):
                        continue
                    low = value.strip().lower()
                    # inf is steps.csv's "none" in gap, ttc and v_envelope (step_row.hpp)
                    infinite_ok = key in ("gap", "ttc", "v_envelope") and low == "inf"
                    if "nan" in low or ("inf" in low and not infinite_ok):
                        bad_cells.append(f"{path}: t={row.get('t')} {key}={value}")
                if row.get("rung", "sumo") == "sumo" or not row.get("solve_ms"):
                    continue
                try:
                    driven_seconds.add(int(float(row["t"])))
                except ValueError:
                    pass
                try:
                    t, ms = float(row["t"]), float(row["solve_ms"])
                    cpu_ms = float(row.get("solve_cpu_ms") or "nan")
                except ValueError:
                    continue
                if math.isfinite(cpu_ms):
                    # the end time's own step belongs to the last window
                    per_window.setdefault(min(int(t // window), max(0, math.ceil(duration / window) - 1)),
                                          []).append(cpu_ms)
                target = first if t < window else last if t >= duration - window else None
                if target is not None:
                    target["wall"].append(ms)
                    if math.isfinite(cpu_ms):
                        target["cpu"].append(cpu_ms)
    return bad_cells, files, rows, first, last, window, len(driven_seconds), per_window


def controlled_ids(run_dir):
    return {os.path.basename(p) for p in glob.glob(os.path.join(run_dir, "vehicles", "*"))}


def controlled_windows(run_dir):
    """id -> (first t, last t) of its steps.csv rows: when inlane had it (after a
    teleport SUMO drives it on, and its later collisions and teleports are SUMO's)."""
    out = {}
    for vid in controlled_ids(run_dir):
        times = []
        try:
            with open(os.path.join(run_dir, "vehicles", vid, "steps.csv")) as f:
                for line in f:
                    try:
                        times.append(float(line.split(",", 1)[0]))
                    except ValueError:
                        continue
        except OSError:
            pass
        if times:
            out[vid] = (times[0], times[-1])
    return out


def while_controlled(windows, vid, t):
    """vid is planner-driven at SUMO time t (one step of slack either side); no windows
    given: every id counts."""
    if windows is None:
        return True
    w = windows.get(vid)
    return w is not None and w[0] - 0.1 <= t <= w[1] + 0.1


def collisions_with(path, ids, windows=None):
    if not os.path.exists(path):
        return None, []
    found = []
    total = 0
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        return None, [f"collision output unreadable: {e}"]
    for c in root.iter("collision"):
        total += 1
        pair = (c.get("collider"), c.get("victim"))
        t = float(c.get("time", "nan"))
        if any(v in ids and while_controlled(windows, v, t) for v in pair):
            found.append(f"t={c.get('time')} {pair[0]} -> {pair[1]} ({c.get('type')}, {c.get('lane')} at {c.get('pos')} m)")
    return total, found


def teleports_of(path, ids, windows=None):
    """SUMO's teleports (its warnings), all and those of the given ids."""
    if not os.path.exists(path):
        return None, []
    total, found = 0, []
    pattern = re.compile(r"Teleporting vehicle '([^']*)'; (.*)")
    with open(path, errors="replace") as f:
        for line in f:
            m = pattern.search(line)
            if m:
                total += 1
                at = re.search(r"time=([0-9.]+)", m.group(2))
                t = float(at.group(1).rstrip(".")) if at else float("nan")
                if m.group(1) in ids and while_controlled(windows, m.group(1), t):
                    found.append(f"{m.group(1)}: {m.group(2).strip()}")
    return total, found


def sumo_summary(path):
    """SUMO's summary output: {t: (running, waiting, inserted)} at each period."""
    out = {}
    if not os.path.exists(path):
        return out
    try:
        for _, el in ET.iterparse(path):
            if el.tag == "step":
                out[float(el.get("time"))] = (int(el.get("running")), int(el.get("waiting")), int(el.get("inserted")))
                el.clear()
    except ET.ParseError:
        pass  # a run cut short leaves the file open: what it has so far
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scenario", default="osm-town", choices=sorted(SCENARIOS))
    p.add_argument("--duration", type=float, default=3600.0, help="simulated seconds")
    p.add_argument("--penetration", type=float, default=0.02)
    p.add_argument("--period", type=float, default=None,
                   help="seconds between departures of the random traffic (default: the scenario's)")
    p.add_argument("--planner-options", default="",
                   help="more options of inlane sim, e.g. \"--solver stagewise\" or \"--controller sumo\"")
    p.add_argument("--seed", type=int, default=42)
    p.add_argument("--inlane", default=os.path.join(ROOT, "build", "sim", "inlane"))
    p.add_argument("--sample-s", type=float, default=5.0, help="wall seconds between RSS samples")
    p.add_argument("--out", required=True)
    p.add_argument("--analyse-only", action="store_true",
                   help="no run: the report of OUT's run so far (e.g. one stopped early), "
                        "its --duration the simulated time it reached")
    args = p.parse_args()
    if not (args.duration >= 60 and math.isfinite(args.duration)):
        print("soak.py: --duration: expected at least 60 s", file=sys.stderr)
        return 2
    if not (0 < args.penetration <= 1):
        print("soak.py: --penetration: expected a share in (0, 1]", file=sys.stderr)
        return 2
    if args.period is not None and not (args.period > 0 and math.isfinite(args.period)):
        print("soak.py: --period: expected seconds > 0", file=sys.stderr)
        return 2
    try:
        planner_options = shlex.split(args.planner_options)
    except ValueError as e:
        print(f"soak.py: --planner-options: {e}", file=sys.stderr)
        return 2
    if not os.access(args.inlane, os.X_OK):
        print(f"soak.py: --inlane: '{args.inlane}' is not an executable (build first)", file=sys.stderr)
        return 2

    out = os.path.abspath(args.out)
    if args.analyse_only:
        return analyse(args, out, read_samples(out), None, None, None)
    os.makedirs(out, exist_ok=True)
    config, net, kept_routes, period = SCENARIOS[args.scenario]
    period = args.period if args.period is not None else period
    traffic = os.path.join(out, "traffic.rou.xml")
    generate_traffic(os.path.join(ROOT, net), traffic, args.duration, period, args.seed)
    routes = ",".join([os.path.join(ROOT, r) for r in kept_routes] + [traffic])
    run_dir = os.path.join(out, "run")
    collisions_xml = os.path.join(out, "collisions.xml")
    cmd = [args.inlane, "sim", "--config", os.path.join(ROOT, config), "--ego", "", "--penetration",
           str(args.penetration), "--seed", str(args.seed), "--end", str(args.duration), "--out", run_dir,
           *planner_options,
           "--", "--route-files", routes, "--collision-output", collisions_xml,
           "--summary-output", os.path.join(out, "sumo-summary.xml"), "--summary-output.period", "60",
           "--error-log", os.path.join(out, "sumo-warnings.log")]
    started = time.time()
    with open(os.path.join(out, "inlane.log"), "w") as log:
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
        samples = []  # (wall s, sim t, rss kB)
        while proc.poll() is None:
            rss = rss_kb(proc.pid)
            sim_t = last_sim_time(run_dir)
            if rss is not None and sim_t is not None:
                samples.append((time.time() - started, sim_t, rss))
            time.sleep(args.sample_s)
        rc = proc.returncode
    wall = time.time() - started
    with open(os.path.join(out, "rss.csv"), "w") as f:
        f.write("wall_s,sim_t,rss_kb\n")
        for w, t, r in samples:
            f.write(f"{w:.1f},{t:.1f},{r}\n")
    return analyse(args, out, samples, cmd, rc, wall)


def period_used(args):
    return args.period if args.period is not None else SCENARIOS[args.scenario][3]


def read_samples(out):
    samples = []
    try:
        with open(os.path.join(out, "rss.csv")) as f:
            for row in csv.DictReader(f):
                samples.append((float(row["wall_s"]), float(row["sim_t"]), int(row["rss_kb"])))
    except OSError:
        pass
    return samples


def analyse(args, out, samples, cmd, rc, wall):
    run_dir = os.path.join(out, "run")
    collisions_xml = os.path.join(out, "collisions.xml")
    if cmd is None:  # --analyse-only: what the earlier run left
        try:
            with open(os.path.join(out, "report.json")) as f:
                earlier = json.load(f)
        except (OSError, ValueError):
            earlier = {}
        cmd = [earlier.get("command", "?")]
        rc = earlier.get("exit_code", 0)
        wall = earlier.get("wall_s", samples[-1][0] if samples else 0.0)

    # RSS at each simulated minute: the first sample at or after it; with SUMO's
    # vehicles running in the net then (its summary output each 60 s).
    net = sumo_summary(os.path.join(out, "sumo-summary.xml"))
    per_minute = []
    for minute in range(int(args.duration // 60) + 1):
        later = [(t, r) for _, t, r in samples if t >= minute * 60.0]
        if later:
            counts = net.get(minute * 60.0)
            per_minute.append((minute * 60.0, later[0][1], counts[0] if counts else None))
    tail = [(t, r) for t, r, _ in per_minute if t >= args.duration - 1800.0]
    growth = fit_growth_percent(tail)
    bad_cells, files, rows, first, last, window, driven_s, per_window = scan_outputs(run_dir, args.duration)
    ids = controlled_ids(run_dir)
    windows = controlled_windows(run_dir)
    total_collisions, ours = collisions_with(collisions_xml, ids, windows)
    total_teleports, our_teleports = teleports_of(os.path.join(out, "sumo-warnings.log"), ids, windows)
    _, ours_any_time = collisions_with(collisions_xml, ids)  # with those after SUMO took over
    _, our_teleports_any_time = teleports_of(os.path.join(out, "sumo-warnings.log"), ids)
    inserted = max((c[2] for c in net.values()), default=None)
    running = [c[0] for c in net.values()]
    summary = {}
    try:
        with open(os.path.join(run_dir, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        summary = {"error": str(e)}

    p99_first, p99_last = percentile(first["cpu"], 0.99), percentile(last["cpu"], 0.99)
    report = {
        "command": cmd[0] if len(cmd) == 1 else " ".join(f"'{c}'" if (not c or " " in c) else c for c in cmd),
        "scenario": args.scenario, "duration_s": args.duration, "penetration": args.penetration,
        "period_s": period_used(args), "planner_options": args.planner_options,
        "seed": args.seed, "wall_s": round(wall, 1), "exit_code": rc,
        "crashed": rc < 0 or rc >= 128, "run_complete": summary.get("complete"),
        "reason": summary.get("reason"),
        "controlled_vehicles": len(ids), "steps_rows": rows, "steps_files": files,
        "seconds_with_a_planner_driven_vehicle": driven_s,
        "nan_or_inf_cells": len(bad_cells), "nan_examples": bad_cells[:5],
        "collisions_total": total_collisions, "collisions_planner_driven": len(ours),
        "collision_examples": ours[:5],
        "collisions_of_these_ids_any_time": len(ours_any_time),
        "teleports_total": total_teleports, "teleports_planner_driven": len(our_teleports),
        "teleports_of_these_ids_any_time": len(our_teleports_any_time),
        "teleport_examples": our_teleports[:5],
        "vehicles_inserted": inserted,
        "vehicles_in_net_max": max(running, default=None),
        "rss_kb_per_minute": [[t, r] for t, r, _ in per_minute],
        "minutes": [{"t": t, "rss_kb": r, "vehicles_in_net": n} for t, r, n in per_minute],
        "rss_growth_last_30min_percent": None if growth is None else round(growth[0], 3),
        "rss_slope_last_30min_kb_per_min": None if growth is None else round(growth[1] * 60.0, 2),
        "rss_kb_first": per_minute[0][1] if per_minute else None,
        "rss_kb_last": per_minute[-1][1] if per_minute else None,
        "window_s": window,
        "plan_steps_first": len(first["wall"]), "plan_steps_last": len(last["wall"]),
        "plan_cpu_ms_p50_first": percentile(first["cpu"], 0.5), "plan_cpu_ms_p50_last": percentile(last["cpu"], 0.5),
        "plan_cpu_ms_p99_first": p99_first, "plan_cpu_ms_p99_last": p99_last,
        "plan_cpu_ms_p99_last_over_first": None if not (p99_first and p99_last) else round(p99_last / p99_first, 3),
        "plan_wall_ms_p50_first": percentile(first["wall"], 0.5), "plan_wall_ms_p50_last": percentile(last["wall"], 0.5),
        "plan_wall_ms_p99_first": percentile(first["wall"], 0.99),
        "plan_wall_ms_p99_last": percentile(last["wall"], 0.99),
        "plan_cpu_ms_p99_per_window": [[k * window, len(v), round(percentile(v, 0.99), 3)]
                                       for k, v in sorted(per_window.items())],
        "machine": os.uname().nodename + f", {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f} at the end",
    }
    checks = {
        "no crash": not report["crashed"] and rc in (0, 1),
        "run complete": summary.get("complete") is True,
        "no NaN/inf": not bad_cells,
        "no collision of a planner-driven vehicle": total_collisions is not None and not ours,
        "no teleport of a planner-driven vehicle": total_teleports is not None and not our_teleports,
        "RSS growth over the last 30 min < 1 %": growth is not None and growth[0] < 1.0,
        # No drift: the last window's CPU p99 at most 20 % above the first's (lower is no
        # drift either: the first minutes carry the scenario's prefill burst).
        "planning p99 (CPU) last 10 min <= 1.2 x first 10 min":
            report["plan_cpu_ms_p99_last_over_first"] is not None
            and report["plan_cpu_ms_p99_last_over_first"] <= 1.2,
    }
    report["checks"] = checks
    with open(os.path.join(out, "report.json"), "w") as f:
        json.dump(report, f, indent=1)
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write(f"# Soak: {args.scenario}, {args.duration:.0f} s simulated, penetration {args.penetration}\n\n")
        f.write(f"    {report['command']}\n\n")
        for key in ("wall_s", "exit_code", "run_complete", "reason", "controlled_vehicles",
                    "seconds_with_a_planner_driven_vehicle", "steps_rows",
                    "nan_or_inf_cells", "collisions_total", "collisions_planner_driven", "collision_examples",
                    "collisions_of_these_ids_any_time", "teleports_total", "teleports_planner_driven",
                    "teleport_examples", "teleports_of_these_ids_any_time", "vehicles_inserted",
                    "vehicles_in_net_max", "rss_kb_first", "rss_kb_last", "rss_growth_last_30min_percent",
                    "rss_slope_last_30min_kb_per_min", "plan_steps_first", "plan_steps_last",
                    "plan_cpu_ms_p50_first", "plan_cpu_ms_p50_last", "plan_cpu_ms_p99_first",
                    "plan_cpu_ms_p99_last", "plan_cpu_ms_p99_last_over_first", "plan_wall_ms_p50_first",
                    "plan_wall_ms_p50_last", "plan_wall_ms_p99_first", "plan_wall_ms_p99_last", "machine"):
            f.write(f"- {key}: {report[key]}\n")
        f.write("\n")
        for name, ok in checks.items():
            f.write(f"- [{'x' if ok else ' '}] {name}\n")
        f.write("\n| window from [s] | planned steps | planning p99 CPU [ms] |\n|---|---|---|\n")
        for t0, n, p99 in report["plan_cpu_ms_p99_per_window"]:
            f.write(f"| {t0:.0f} | {n} | {p99} |\n")
        f.write("\n| sim t [s] | RSS [kB] | vehicles in the net |\n|---|---|---|\n")
        for t, r, n in per_minute:
            f.write(f"| {t:.0f} | {r} | {'' if n is None else n} |\n")
    print(json.dumps({k: report[k] for k in ("exit_code", "run_complete", "controlled_vehicles", "nan_or_inf_cells",
                                             "collisions_planner_driven", "rss_growth_last_30min_percent",
                                             "teleports_planner_driven", "vehicles_inserted",
                                             "plan_cpu_ms_p99_first", "plan_cpu_ms_p99_last", "wall_s")}))
    return 0 if all(checks.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
