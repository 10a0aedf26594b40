#!/usr/bin/python3
"""Smoke test of `inlane suite` and tools/report.py.

usage: check_suite.py INLANE_EXE SOURCE_DIR WORK_DIR

Runs a short suite over `uturn` plus a deliberately broken scenario (a .sumocfg whose
net file does not exist) and checks: the broken run is reported as failed without
stopping the others, every run folder has steps.csv and summary.json, summary.csv has
one row per scenario x controller x preset, report.md has a table per scenario, and the
report script wrote non-empty PNG files. Runs two at once (--jobs 2): summary.csv and
report.md say so.
"""
import csv
import json
import os
import shutil
import subprocess
import sys

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def fail(message):
    print("check_suite: " + message, file=sys.stderr)
    sys.exit(1)


def main(exe, source_dir, work):
    shutil.rmtree(work, ignore_errors=True)
    routes = os.path.join(work, "routes")
    os.makedirs(routes)
    for name in os.listdir(os.path.join(source_dir, "routes")):
        if name.startswith("uturn."):
            shutil.copy(os.path.join(source_dir, "routes", name), routes)
    # Relative paths in the copied config must still find the committed net.
    config = os.path.join(routes, "uturn.sumocfg")
    text = open(config).read().replace('value="../nets/', 'value="' + os.path.join(source_dir, "nets") + "/")
    open(config, "w").write(text)
    with open(os.path.join(routes, "broken.sumocfg"), "w") as f:
        f.write('<configuration><input><net-file value="no-such.net.xml"/></input></configuration>\n')

    out = os.path.join(work, "suite")
    result = subprocess.run([exe, "suite", "--routes-dir", routes, "--scenarios", "uturn,broken",
                             "--presets", "comfort,sport", "--end", "8", "--jobs", "2", "--out", out,
                             "--planner-options=--replan-iterations 7"],
                            stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=600)
    if result.returncode != 3:
        fail(f"expected exit 3 (one scenario broken), got {result.returncode}: {result.stderr[-500:]}")

    with open(os.path.join(out, "summary.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    labels = sorted((r["scenario"], r["controller"], r["preset"]) for r in rows)
    expected = sorted((s, c, p) for s in ("uturn", "broken")
                      for c, p in (("planner", "comfort"), ("planner", "sport"), ("sumo", "")))
    if labels != expected:
        fail(f"summary.csv rows {labels}, expected {expected}")
    for r in rows:
        if r["jobs"] != "2":
            fail(f"row {r['run_dir']}: jobs {r['jobs']!r}, expected 2 (--jobs 2)")
        good = r["scenario"] == "uturn"
        if good != (r["complete"] == "1"):
            fail(f"row {r['scenario']}/{r['controller']}/{r['preset']}: complete={r['complete']} reason={r['reason']}")
        if good:
            for name in ("steps.csv", "summary.json"):
                if not os.path.getsize(os.path.join(out, r["run_dir"], name)):
                    fail(f"{r['run_dir']}/{name} is empty")
            if not r["max_abs_ac"]:
                fail(f"{r['run_dir']}: no max_abs_ac in summary.csv")
            with open(os.path.join(out, r["run_dir"], "summary.json")) as f:
                command = json.load(f)["command"]
            if ("--replan-iterations 7" in command) != (r["controller"] == "planner"):
                fail(f"{r['run_dir']}: --planner-options not passed to planner runs only: {command}")
            if r["controller"] == "planner":
                p50, p99 = float(r["solve_ms_p50"]), float(r["solve_ms_p99"])
                if not 0 < p50 <= p99:
                    fail(f"{r['run_dir']}: solve p50 {p50} / p99 {p99} in summary.csv")
                if not 0 <= float(r["not_optimal_pct"]) <= 100 or int(r["sumo_clipped_steps"]) < 0:
                    fail(f"{r['run_dir']}: not_optimal_pct / sumo_clipped_steps out of range")

    report = open(os.path.join(out, "report.md")).read()
    for heading in ("## uturn", "## broken", "FAILED", "runs at once: 2"):
        if heading not in report:
            fail(f"report.md lacks {heading!r}")
    for kind in ("speed", "dynamics", "path_time", "guide_line"):
        for scenario in ("uturn", "broken"):
            png = os.path.join(out, "plots", f"{scenario}_{kind}.png")
            if not os.path.exists(png) or open(png, "rb").read(8) != PNG_MAGIC:
                fail(f"{png} missing or not a PNG")
    print("check_suite: ok")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        fail("usage: check_suite.py INLANE_EXE SOURCE_DIR WORK_DIR")
    main(*sys.argv[1:])
