#!/usr/bin/env python3
"""Runs every case of bad_inputs.tsv against the inlane CLI and checks the contract.

usage: bad_inputs.py INLANE WORK_DIR [--table bad_inputs.tsv] [--only REGEX] [--summary FILE.md]

Each row: name, exits (allowed exit codes, e.g. "2" or "1|2"; "0" for an input that must
be accepted), the regular expression the error line must match (it names the input),
the output's file name (the case's {OUT}), environment changes (VAR=VALUE or -VAR to
unset) and the arguments (shell words; {D} is the folder of generated inputs, {OUT} the
case's output path, {ROUTES} the repository's routes/).

A failing case (exit != 0) must: exit with one of its codes (never >= 128: a signal,
never the timeout: a hang), print exactly one line on stderr (SUMO's own "Warning:"
lines may precede it) that starts with "inlane SUBCOMMAND: " and matches the row's
expression, and leave no output that looks complete: no {OUT} file, no summary.json
saying complete, no report.md. An accepted case must exit 0 and leave its output, with
no NaN or inf in a CSV it wrote.
"""
import argparse
import json
import math
import os
import random
import re
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path

TIMEOUT_S = 90
HERE = Path(__file__).resolve().parent


def write(path, text, mode="w"):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, mode) as f:
        f.write(text)


def uturn_points(step_m=5.0):
    """A 50 m straight, a 10 m-radius half circle, 50 m back: the paper's road, coarsely."""
    pts = [(x, 0.0) for x in range(0, 50, int(step_m))]
    for k in range(0, 13):
        phi = math.pi * k / 12
        pts.append((50.0 + 10.0 * math.sin(phi), 10.0 - 10.0 * math.cos(phi)))
    pts += [(50.0 - x, 20.0) for x in range(int(step_m), 51, int(step_m))]
    return pts


def csv_of(points):
    return "x,y\n" + "".join(f"{x:.6f},{y:.6f}\n" for x, y in points)


def make_inputs(d, routes, nets):
    """The inputs the table refers to as {D}/NAME: each the smallest file showing one problem."""
    rng = random.Random(15)
    good = csv_of(uturn_points())
    write(d / "good.csv", good)
    write(d / "sp ace é" / "knöts ü.csv", good)
    write(d / "empty.csv", "")
    write(d / "blank.csv", "\n  \n\t\n")
    write(d / "header_only.csv", "x,y\n")
    write(d / "no_xy.csv", "a,b\n1,2\n3,4\n")
    write(d / "truncated.csv", good[: len(good) // 2 - 3])
    write(d / "truncated_mid_number.csv", "x,y\n0,0\n10,0\n20,")
    write(d / "binary.csv", bytes(rng.randrange(256) for _ in range(4096)), "wb")
    write(d / "nul.csv", "x,y\n0,0\n1\x00,0\n2,0\n")
    write(d / "types.csv", "x,y\n0,0\nten,0\n20,0\n")
    write(d / "nan.csv", "x,y\n0,0\nnan,1\n20,0\n")
    write(d / "inf.csv", "x,y\n0,0\ninf,1\n20,0\n")
    write(d / "huge.csv", "x,y\n0,0\n1e308,0\n")
    write(d / "overflow.csv", "x,y\n0,0\n1e400,0\n")
    write(d / "far.csv", "x,y\n0,0\n3e7,0\n")
    write(d / "ragged.csv", "x,y\n0,0\n10\n20,0\n")
    write(d / "single.csv", "x,y\n3,4\n")
    write(d / "all_duplicates.csv", "x,y\n3,4\n3,4\n3,4\n")
    write(d / "some_duplicates.csv", "x,y\n0,0\n0,0\n10,0\n20,1\n20,1\n30,3\n")
    write(d / "collinear.csv", "x,y\n" + "".join(f"{5 * i},0\n" for i in range(20)))
    write(d / "long_line.csv", "x,y\n0,0\n" + "1" * 10_000_000 + ",0\n")
    write(d / "million.csv", "x,y\n" + "".join(f"{0.5 * i:.1f},{50 * math.sin(0.001 * i):.4f}\n" for i in range(1_000_000)))
    (d / "folder.csv").mkdir(exist_ok=True)
    write(d / "a_file", "not a folder\n")

    header = "id,t,x,y,heading,length,width\n"
    lead = "".join(f"lead,{t},{42.5 + 3 * t},0,0,5,1.8\n" for t in range(11))
    write(d / "obstacles_good.csv", header + lead)
    write(d / "obstacles_header_only.csv", header)
    write(d / "obstacles_empty.csv", "")
    write(d / "obstacles_truncated.csv", (header + lead)[:-9])
    write(d / "obstacles_binary.csv", bytes(rng.randrange(256) for _ in range(4096)), "wb")
    write(d / "obstacles_nan.csv", header + "lead,0,nan,0,0,5,1.8\n")
    write(d / "obstacles_inf.csv", header + "lead,0,1,inf,0,5,1.8\n")
    write(d / "obstacles_huge.csv", header + "lead,0,1e308,0,0,5,1.8\nlead,1,-1e308,0,0,5,1.8\n")
    write(d / "obstacles_huge_time.csv", header + "lead,0,40,0,0,5,1.8\nlead,1e308,43,0,0,5,1.8\n")
    write(d / "obstacles_negative_length.csv", header + "lead,0,40,0,0,-5,1.8\n")
    write(d / "obstacles_zero_width.csv", header + "lead,0,40,0,0,5,0\n")
    write(d / "obstacles_huge_size.csv", header + "lead,0,40,0,0,1e308,1e308\n")
    write(d / "obstacles_degrees.csv", header + "lead,0,40,0,90,5,1.8\n")
    write(d / "obstacles_same_time.csv", header + "lead,0,40,0,0,5,1.8\nlead,0,41,0,0,5,1.8\n")
    write(d / "obstacles_backwards_time.csv", header + "lead,1,40,0,0,5,1.8\nlead,0,41,0,0,5,1.8\n")
    write(d / "obstacles_unknown_column.csv", "id,t,x,y,heading,length,width,colour\nlead,0,40,0,0,5,1.8,red\n")
    write(d / "obstacles_missing_column.csv", "id,t,x,y,heading,length\nlead,0,40,0,0,5\n")
    write(d / "obstacles_empty_id.csv", header + ",0,40,0,0,5,1.8\n")
    write(d / "obstacles_ragged.csv", header + "lead,0,40,0,0,5\n")
    write(d / "obstacles_many.csv", header + "".join(
        f"v{i % 1000},{i // 1000 * 0.1:.1f},{rng.uniform(-200, 200):.2f},{rng.uniform(-200, 200):.2f},0,4.5,1.8\n"
        for i in range(100_000)))

    config = (routes / "uturn.sumocfg").read_text()
    def sumocfg(name, net=None, route=None):
        text = config.replace("../nets/uturn.net.xml", str(net or nets / "uturn.net.xml"))
        text = text.replace('"uturn.rou.xml"', '"' + str(route or routes / "uturn.rou.xml") + '"')
        write(d / name, text)
    sumocfg("good.sumocfg")
    sumocfg("sp ace é/scénario ü.sumocfg")
    net_text = (nets / "uturn.net.xml").read_text()
    route_text = (routes / "uturn.rou.xml").read_text()
    write(d / "truncated.net.xml", net_text[: len(net_text) // 3])
    write(d / "truncated.rou.xml", route_text[: len(route_text) // 2])
    write(d / "empty.xml", "")
    write(d / "no_ego.rou.xml", '<routes>\n</routes>\n')
    sumocfg("missing_net.sumocfg", net=d / "does_not_exist.net.xml")
    sumocfg("truncated_net.sumocfg", net=d / "truncated.net.xml")
    sumocfg("binary_net.sumocfg", net=d / "binary.csv")
    sumocfg("empty_net.sumocfg", net=d / "empty.xml")
    sumocfg("folder_net.sumocfg", net=d / "folder.csv")
    sumocfg("missing_route.sumocfg", route=d / "does_not_exist.rou.xml")
    sumocfg("truncated_route.sumocfg", route=d / "truncated.rou.xml")
    sumocfg("binary_route.sumocfg", route=d / "binary.csv")
    sumocfg("no_ego.sumocfg", route=d / "no_ego.rou.xml")
    write(d / "truncated.sumocfg", config[: len(config) // 2])
    write(d / "empty.sumocfg", "")
    write(d / "binary.sumocfg", bytes(rng.randrange(256) for _ in range(2048)), "wb")
    write(d / "not_a_config.sumocfg", "<routes/>\n")
    # Sweep folders whose runs.csv is damaged.
    for name, text in [("sweep_empty", ""), ("sweep_binary", None), ("sweep_truncated", "index,scenario,contr")]:
        if text is None:
            write(d / name / "runs.csv", bytes(rng.randrange(256) for _ in range(2048)), "wb")
        else:
            write(d / name / "runs.csv", text)
    routes_copy = d / "routes_one"
    routes_copy.mkdir(exist_ok=True)
    shutil.copy(d / "good.sumocfg", routes_copy / "uturn.sumocfg")


def read_table(path):
    rows = []
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        cols = line.split("\t")
        if cols[0] == "name":
            continue
        if len(cols) != 6:
            sys.exit(f"{path}:{number}: expected 6 tab-separated columns, got {len(cols)}")
        row = dict(zip(["name", "exits", "message", "out", "env", "args"], cols), line=number)
        rows.append({k: ("" if v == "-" else v) for k, v in row.items()})
    return rows


def looks_complete(out):
    """Why the output left behind by a failed run could pass for a result, or ''."""
    if out.is_file():
        return f"{out} was left behind"
    if out.is_dir():
        for summary in out.rglob("summary.json"):
            try:
                if json.loads(summary.read_text()).get("complete", False):
                    return f"{summary} says complete"
            except (ValueError, UnicodeDecodeError):
                return f"{summary} is not JSON"
        for report in out.rglob("report.md"):
            return f"{report} was written"
    return ""


def non_finite_csv(out):
    files = [out] if out.is_file() else list(out.rglob("*.csv")) if out.is_dir() else []
    for f in files:
        for n, row in enumerate(f.read_text(errors="replace").splitlines(), 1):
            if re.search(r"(^|,)(-?nan|-?inf)(,|$)", row):
                return f"{f}:{n}: {row[:80]}"
    return ""


def run_case(inlane, case, d, work, routes):
    out = work / case["name"] / (case["out"] or "out.csv")
    shutil.rmtree(out.parent, ignore_errors=True)
    out.parent.mkdir(parents=True)
    words = [w.replace("{D}", str(d)).replace("{OUT}", str(out)).replace("{ROUTES}", str(routes))
             for w in shlex.split(case["args"])]
    env = dict(os.environ)
    for change in case["env"].split():
        if change.startswith("-"):
            env.pop(change[1:], None)
        else:
            key, _, value = change.partition("=")
            env[key] = value
    sub = words[0]
    started = time.monotonic()
    try:
        done = subprocess.run([inlane] + words, env=env, stdin=subprocess.DEVNULL, capture_output=True,
                              timeout=TIMEOUT_S, cwd=out.parent)
    except subprocess.TimeoutExpired:
        return f"hung: no exit within {TIMEOUT_S} s", None, TIMEOUT_S
    wall = time.monotonic() - started
    code = done.returncode
    err = done.stderr.decode("utf-8", errors="replace")
    allowed = [int(c) for c in case["exits"].split("|")]
    if code < 0 or code >= 128:
        return f"crashed: exit {code} (signal)", code, wall
    if code not in allowed:
        return f"exit {code}, expected {case['exits']}: {err.strip()[-300:]}", code, wall
    if code == 0:
        if not out.exists():
            return f"exit 0 but no output {out}", code, wall
        # A run folder's CSVs use inf by design (no leader: gap inf; free path-time bounds).
        if out.is_file() and (bad := non_finite_csv(out)):
            return f"non-finite value in the output: {bad}", code, wall
        if out.is_dir() and not json.loads((out / "summary.json").read_text()).get("complete"):
            return f"exit 0 but {out}/summary.json does not say complete", code, wall
        return "", code, wall
    lines = [l for l in err.splitlines() if l.strip()]
    own = [l for l in lines if not l.startswith("Warning:")]
    if len(own) != 1:
        return f"expected one line on stderr, got {len(own)}: {err[:300]!r}", code, wall
    if len(own[0]) > 400:
        return f"the message is {len(own[0])} characters long: {own[0][:100]!r}...", code, wall
    if not own[0].startswith(f"inlane {sub}: "):
        return f"the message does not start with 'inlane {sub}: ': {own[0]!r}", code, wall
    if case["message"] and not re.search(case["message"], own[0]):
        return f"the message does not match /{case['message']}/: {own[0]!r}", code, wall
    if why := looks_complete(out):
        return f"a failed run left a complete-looking output: {why}", code, wall
    return "", code, wall


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("inlane")
    parser.add_argument("work")
    parser.add_argument("--table", default=str(HERE / "bad_inputs.tsv"))
    parser.add_argument("--only", default="")
    parser.add_argument("--summary", default="")
    args = parser.parse_args()
    root = HERE.parent.parent
    work = Path(args.work).resolve()
    d = work / "inputs"
    d.mkdir(parents=True, exist_ok=True)
    make_inputs(d, root / "routes", root / "nets")
    cases = [c for c in read_table(Path(args.table)) if re.search(args.only, c["name"])]
    failures, by_exit, started = [], {}, time.monotonic()
    for case in cases:
        why, code, wall = run_case(str(Path(args.inlane).resolve()), case, d, work, root / "routes")
        by_exit[code] = by_exit.get(code, 0) + 1
        status = "FAIL" if why else "ok"
        print(f"{status:4} {case['name']:45} exit {code} {wall:5.1f} s {why}", flush=True)
        if why:
            failures.append(f"{case['name']} (line {case['line']}): {why}")
    total = time.monotonic() - started
    counts = ", ".join(f"exit {k}: {v}" for k, v in sorted(by_exit.items(), key=lambda kv: str(kv[0])))
    print(f"\n{len(cases)} cases in {total:.0f} s ({counts})")
    if args.summary:
        write(Path(args.summary), f"{len(cases)} cases, {len(failures)} failed, {counts}, {total:.0f} s\n")
    for f in failures:
        print("FAILED: " + f)
    print(f"{len(cases) - len(failures)} passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
