#!/usr/bin/python3
"""Smoke test of `inlane sweep --engine local`.

usage: check_sweep.py INLANE_EXE SOURCE_DIR WORK_DIR

A short sweep over `uturn` and a scenario that cannot load (its net file is missing):
the broken runs fail with their reason while the others complete; started again, the
sweep runs nothing (complete runs are skipped, failed ones too); once the scenario is
repaired, --rerun-failed runs just the failed ones; --status and --collect agree with
that and --collect gives the same bytes twice; Ctrl-C leaves the killed run pending.
"""
import csv
import os
import shutil
import signal
import subprocess
import sys
import time

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def fail(message):
    print("check_sweep: " + message, file=sys.stderr)
    sys.exit(1)


def run(args, expect):
    result = subprocess.run(args, stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=600)
    if result.returncode != expect:
        fail(f"{' '.join(args[1:4])}...: expected exit {expect}, got {result.returncode}:\n{result.stderr[-1500:]}")
    return result


def read(path, mode="r"):
    with open(path, mode) as f:
        return f.read()


def summary_rows(out):
    with open(os.path.join(out, "summary.csv"), newline="") as f:
        return list(csv.DictReader(f))


def summary_mtimes(out):
    times = {}
    for top, _, files in os.walk(os.path.join(out, "runs")):
        if "summary.json" in files:
            times[top] = os.stat(os.path.join(top, "summary.json")).st_mtime_ns
    return times


def make_routes(source_dir, routes):
    os.makedirs(routes)
    for name in os.listdir(os.path.join(source_dir, "routes")):
        if name.startswith("uturn."):
            shutil.copy(os.path.join(source_dir, "routes", name), routes)
    config = os.path.join(routes, "uturn.sumocfg")
    text = read(config).replace('value="../nets/', 'value="' + os.path.join(source_dir, "nets") + "/")
    with open(config, "w") as f:
        f.write(text)
    with open(os.path.join(routes, "broken.sumocfg"), "w") as f:
        f.write('<configuration><input><net-file value="no-such.net.xml"/></input></configuration>\n')
    return config


def check_first_pass(exe, routes, out):
    args = [exe, "sweep", "--routes-dir", routes, "--scenarios", "uturn,broken", "--presets", "comfort",
            "--controllers", "planner,sumo", "--seeds", "1-2", "--end", "5", "--jobs", "2", "--out", out]
    run(args, 3)
    runs = list(csv.DictReader(open(os.path.join(out, "runs.csv"), newline="")))
    if len(runs) != 8 or [r["index"] for r in runs] != [str(i) for i in range(8)]:
        fail(f"runs.csv: expected rows 0..7, got {[r['index'] for r in runs]}")
    if not all(r["command"].endswith("-- --seed " + r["seed"]) for r in runs):
        fail("runs.csv: a command does not end with its seed")
    rows = summary_rows(out)
    for row in rows:
        want = "complete" if row["scenario"] == "uturn" else "failed"
        if row["status"] != want:
            fail(f"summary.csv run {row['index']}: {row['status']} ({row['reason']}), expected {want}")
        if want == "failed" and not row["reason"].startswith("exit "):
            fail(f"summary.csv run {row['index']}: reason {row['reason']!r} is not the exit and sim.log's line")
        if want == "complete" and not float(row["travel_time_s"]) > 0:
            fail(f"summary.csv run {row['index']}: no travel time")
    status = run([exe, "sweep", "--status", out], 3).stdout
    if "4 complete, 4 failed, 0 started, 0 pending" not in status or status.count("broken ") != 4:
        fail("--status after the first pass:\n" + status)
    report = read(os.path.join(out, "report.md"))
    for needle in ("## uturn", "## broken", "| travel time [s] | planner-comfort | 2 |", "## Failed runs"):
        if needle not in report:
            fail(f"report.md lacks {needle!r}")
    png = os.path.join(out, "plots", "uturn.png")
    if not os.path.exists(png) or read(png, "rb")[:8] != PNG_MAGIC:
        fail("plots/uturn.png is missing or not a PNG")
    return args


def check_restart_and_rerun(exe, args, out, config, routes):
    before = summary_mtimes(out)
    again = run(args, 3)
    if "0 to run" not in again.stderr or summary_mtimes(out) != before:
        fail("started again, the sweep ran something:\n" + again.stderr[-800:])
    shutil.copy(config, os.path.join(routes, "broken.sumocfg"))  # repaired: now a U-turn too
    rerun = run([exe, "sweep", "--out", out, "--rerun-failed", "--jobs", "2"], 0)
    if "4 to run" not in rerun.stderr:
        fail("--rerun-failed did not run the 4 failed runs:\n" + rerun.stderr[-800:])
    after = summary_mtimes(out)
    if any(after[d] != t for d, t in before.items() if "/uturn/" in d):
        fail("--rerun-failed ran a complete run again")
    run([exe, "sweep", "--status", out], 0)
    summary, report = read(os.path.join(out, "summary.csv")), read(os.path.join(out, "report.md"))
    run([exe, "sweep", "--collect", out, "--no-plots"], 0)
    if read(os.path.join(out, "summary.csv")) != summary or read(os.path.join(out, "report.md")) != report:
        fail("--collect of the same runs wrote different summary.csv or report.md")


def check_interrupt(exe, routes, out):
    args = [exe, "sweep", "--routes-dir", routes, "--scenarios", "uturn", "--controllers", "planner",
            "--presets", "comfort", "--seeds", "1-3", "--end", "60", "--jobs", "1", "--out", out]
    child = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    started = os.path.join(out, "runs", "uturn", "planner-comfort", "seed-1", "outcome.json")
    deadline = time.time() + 60
    while not os.path.exists(started) and time.time() < deadline:
        time.sleep(0.1)
    time.sleep(1.0)
    child.send_signal(signal.SIGINT)
    _, stderr = child.communicate(timeout=60)
    if child.returncode != 128 + signal.SIGINT:
        fail(f"interrupted sweep: expected exit 130, got {child.returncode}:\n{stderr[-800:]}")
    status = run([exe, "sweep", "--status", out], 4).stdout
    if "0 complete, 0 failed, 0 started, 3 pending" not in status:
        fail("after Ctrl-C the killed run should be pending again:\n" + status)


def main(exe, source_dir, work):
    shutil.rmtree(work, ignore_errors=True)
    routes = os.path.join(work, "routes")
    config = make_routes(source_dir, routes)
    out = os.path.join(work, "sweep")
    args = check_first_pass(exe, routes, out)
    check_restart_and_rerun(exe, args, out, config, routes)
    check_interrupt(exe, routes, os.path.join(work, "interrupted"))
    print("check_sweep: ok")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit("usage: check_sweep.py INLANE_EXE SOURCE_DIR WORK_DIR")
    main(*sys.argv[1:])
