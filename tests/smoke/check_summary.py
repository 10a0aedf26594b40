#!/usr/bin/python3
"""Checks one `inlane sim` run folder (summary.json, steps.csv) against smoke criteria.

    check_summary.py [CHECKS] DIR [-- COMMAND ...]
    check_summary.py --self-test

With a COMMAND after `--` (e.g. `inlane sim ... --out DIR -- --seed 42`), DIR's outputs
are removed, the command is run first, and its exit status is part of the verdict; so one
ctest test is one run plus its check. Prints one line per failed check; exit 0 when all
pass, 1 when a check fails, 2 on usage errors. Python standard library only.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

# Contract of issue 7: summary keys and the per-step columns, in order.
SUMMARY_KEYS = [
    "complete", "reason", "travel_time_s", "distance_m", "max_abs_a", "rms_a",
    "max_abs_jerk", "rms_jerk", "max_abs_ac", "rms_ac", "seconds_over_ac",
    "max_abs_ac_lane", "rms_ac_lane", "seconds_over_ac_lane", "min_gap_m",
    "min_ttc_s", "collisions", "rung_counts", "solve_ms_p50", "solve_ms_p99",
    "solve_ms_max", "steps", "wall_s", "realtime_factor",
]
STEP_COLUMNS = [
    "t", "s", "x", "y", "v", "a", "jerk", "kappa", "ac", "ac_lane", "speed_limit", "v_envelope",
    "gap", "ttc", "rung", "solve_ms", "solve_cpu_ms",
]
# Without a leader there is no gap or time to collision: these may be null.
NULLABLE_KEYS = {"min_gap_m", "min_ttc_s"}
# Columns that may be empty or non-finite in a row (no leader, no plan in sumo mode).
OPTIONAL_COLUMNS = {"gap", "ttc", "rung", "solve_ms", "solve_cpu_ms", "v_envelope"}
# Printed values are rounded; a recomputed maximum may differ by this much.
CSV_TOLERANCE = 0.01
# "At rest at the stop": slower than this, this close to the stop point.
STOP_SPEED = 0.1
STOP_RADIUS_M = 1.0


def parse_args(argv):
    parser = argparse.ArgumentParser(
        description="Check an `inlane sim` run folder (summary.json, steps.csv).")
    parser.add_argument("dir", help="the run folder given to inlane sim --out")
    parser.add_argument("--end", type=float,
                        help="the --end of the run: reaching it counts as completing")
    parser.add_argument("--step-length", type=float, default=0.1,
                        help="SUMO step length in s (tolerance for --end), default 0.1")
    parser.add_argument("--max-abs-ac", type=float,
                        help="fail unless summary max_abs_ac <= this (m/s^2)")
    parser.add_argument("--max-abs-ac-lane", type=float,
                        help="fail unless summary max_abs_ac_lane (a_c on the lane shapes "
                             "as SUMO draws them) <= this (m/s^2)")
    parser.add_argument("--exceeds-ac", type=float,
                        help="fail unless summary max_abs_ac > this (m/s^2)")
    parser.add_argument("--no-collisions", action="store_true",
                        help="fail if SUMO reported a collision of the ego")
    parser.add_argument("--min-distance", type=float,
                        help="fail unless summary distance_m >= this (m): the ego got past "
                             "the scenario's obstacle (e.g. a red light that turned green)")
    parser.add_argument("--max-min-gap", type=float,
                        help="fail unless summary min_gap_m <= this (m): the ego really met "
                             "the scenario's traffic (a leader, a cut-in)")
    parser.add_argument("--stops-near", type=point_arg, metavar="X,Y",
                        help="fail unless some step has v <= %g m/s within %g m of X,Y "
                             "(the ego came to rest at a stop)" % (STOP_SPEED, STOP_RADIUS_M))
    parser.add_argument("--max-stalled", type=float, metavar="S",
                        help="fail unless summary stalled_s <= S (seconds the ego stood with "
                             "nothing to wait for; DIR/stalls.csv lists them)")
    args = parser.parse_args(argv)
    return args


def point_arg(text):
    try:
        x, y = (float(part) for part in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected X,Y in metres, got '{text}'") from None
    return x, y


def reject_constant(name):
    raise ValueError(f"non-standard JSON constant {name}")


def load_summary(path, failures):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f, parse_constant=reject_constant)
    except FileNotFoundError:
        failures.append(f"{path}: missing")
    except (ValueError, UnicodeDecodeError) as error:
        failures.append(f"{path}: not valid JSON ({error})")
    return None


def check_summary_fields(path, summary, failures):
    if not isinstance(summary, dict):
        failures.append(f"{path}: expected a JSON object")
        return
    for key in SUMMARY_KEYS:
        if key not in summary:
            failures.append(f"{path}: key '{key}' missing")
            continue
        value = summary[key]
        if value is None and key not in NULLABLE_KEYS:
            failures.append(f"{path}: '{key}' is null")
    for key in ("complete",):
        if key in summary and not isinstance(summary[key], bool):
            failures.append(f"{path}: 'complete' must be true or false")


def collision_count(value):
    if isinstance(value, bool):
        return int(value)
    if isinstance(value, (int, float)):
        return int(value)
    if isinstance(value, (list, dict)):
        return len(value)
    return None


def read_steps(path, failures, stop_point=None):
    """Returns (last t, max |ac|, rows, closest distance to stop_point while at rest,
    max |ac_lane|) from steps.csv, or None when unreadable."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                failures.append(f"{path}: empty (no header row)")
                return None
            header = [name.strip() for name in header]
            if header[:len(STEP_COLUMNS)] != STEP_COLUMNS:
                failures.append(f"{path}: header {','.join(header)} does not start with "
                                f"{','.join(STEP_COLUMNS)}")
                return None
            last_t, max_ac, rows, rest_m, max_ac_lane = None, 0.0, 0, math.inf, 0.0
            for line_number, row in enumerate(reader, start=2):
                if len(row) != len(header):
                    failures.append(f"{path}:{line_number}: {len(row)} fields, "
                                    f"header has {len(header)}")
                    return None
                rows += 1
                values = {}
                for name, text in zip(header, row):
                    if name in OPTIONAL_COLUMNS or name not in STEP_COLUMNS:
                        continue
                    try:
                        value = float(text)
                    except ValueError:
                        value = math.nan
                    if not math.isfinite(value):
                        failures.append(f"{path}:{line_number}: column '{name}' is "
                                        f"'{text}', expected a finite number")
                        return None
                    values[name] = value
                    if name == "t":
                        last_t = value
                    elif name == "ac":
                        max_ac = max(max_ac, abs(value))
                    elif name == "ac_lane":
                        max_ac_lane = max(max_ac_lane, abs(value))
                cells = dict(zip(header, row))
                if cells.get("rung", "sumo") not in ("sumo", "") and "solve_cpu_ms" in cells:
                    # One thread's CPU time for the planning step cannot exceed its wall time.
                    cpu, wall = float(cells["solve_cpu_ms"]), float(cells["solve_ms"])
                    if not (0.0 < cpu <= wall + 0.5):
                        failures.append(f"{path}:{line_number}: solve_cpu_ms {cpu} outside (0, "
                                        f"solve_ms {wall} + 0.5]")
                        return None
                if stop_point is not None and values["v"] <= STOP_SPEED:
                    rest_m = min(rest_m, math.dist(stop_point, (values["x"], values["y"])))
            return last_t, max_ac, rows, rest_m, max_ac_lane
    except FileNotFoundError:
        failures.append(f"{path}: missing")
    except UnicodeDecodeError as error:
        failures.append(f"{path}: not UTF-8 text ({error})")
    return None


def run_command(command, out_dir):
    for name in ("summary.json", "steps.csv"):
        try:
            os.remove(os.path.join(out_dir, name))
        except FileNotFoundError:
            pass
    print("running:", " ".join(command), flush=True)
    try:
        return subprocess.run(command, stdin=subprocess.DEVNULL, check=False).returncode
    except OSError as error:
        print(f"check_summary.py: cannot run {command[0]}: {error}", file=sys.stderr)
        return 127


def check(args, exit_status):
    failures = []
    if exit_status is not None and exit_status != 0:
        failures.append(f"the run exited with status {exit_status}")
    summary_path = os.path.join(args.dir, "summary.json")
    steps_path = os.path.join(args.dir, "steps.csv")
    summary = load_summary(summary_path, failures)
    if summary is not None:
        check_summary_fields(summary_path, summary, failures)
    steps = read_steps(steps_path, failures, args.stops_near)
    if not isinstance(summary, dict):
        return failures

    complete = summary.get("complete") is True
    reached_end = (args.end is not None and steps is not None and steps[0] is not None
                   and steps[0] >= args.end - 1.5 * args.step_length)
    if not complete and not reached_end:
        where = "no rows" if steps is None or steps[0] is None else f"last t = {steps[0]:g} s"
        failures.append(f"run incomplete ({where}, reason: {summary.get('reason')!r})")

    max_ac = summary.get("max_abs_ac")
    if not isinstance(max_ac, (int, float)) or isinstance(max_ac, bool):
        failures.append(f"{summary_path}: 'max_abs_ac' is {max_ac!r}, expected a number")
    else:
        if steps is not None and steps[2] > 0 and \
                abs(steps[1] - max_ac) > CSV_TOLERANCE + 1e-3 * abs(max_ac):
            failures.append(f"max_abs_ac = {max_ac:g} in summary.json but max |ac| = "
                            f"{steps[1]:g} in steps.csv")
        if args.max_abs_ac is not None and not max_ac <= args.max_abs_ac:
            failures.append(f"max_abs_ac = {max_ac:g} m/s^2 exceeds {args.max_abs_ac:g}")
        if args.exceeds_ac is not None and not max_ac > args.exceeds_ac:
            failures.append(f"max_abs_ac = {max_ac:g} m/s^2 does not exceed "
                            f"{args.exceeds_ac:g} (the comparison shows nothing)")
    check_ac_lane(args, summary, summary_path, steps, failures)
    if args.min_distance is not None:
        distance = summary.get("distance_m")
        if not isinstance(distance, (int, float)) or not distance >= args.min_distance:
            failures.append(f"distance_m = {distance!r}, expected >= {args.min_distance:g} m")
    if args.max_min_gap is not None:
        gap = summary.get("min_gap_m")
        if not isinstance(gap, (int, float)) or not gap <= args.max_min_gap:
            failures.append(f"min_gap_m = {gap!r}, expected <= {args.max_min_gap:g} m "
                            "(the ego never got close to the traffic)")
    if args.stops_near is not None and steps is not None and \
            not steps[3] <= STOP_RADIUS_M:
        x, y = args.stops_near
        closest = "never at rest" if math.isinf(steps[3]) else \
            f"closest rest {steps[3]:.2f} m away"
        failures.append(f"the ego never came to rest within {STOP_RADIUS_M:g} m of "
                        f"({x:g}, {y:g}) ({closest})")
    if args.max_stalled is not None:
        stalled = summary.get("stalled_s")
        if not isinstance(stalled, (int, float)) or isinstance(stalled, bool):
            failures.append(f"{summary_path}: 'stalled_s' is {stalled!r}, expected seconds")
        elif not stalled <= args.max_stalled:
            failures.append(f"the ego stalled for {stalled:g} s (at most {args.max_stalled:g}; "
                            f"see {os.path.join(args.dir, 'stalls.csv')})")
    if args.no_collisions and "collisions" in summary:
        count = collision_count(summary["collisions"])
        if count is None:
            failures.append(f"{summary_path}: 'collisions' is {summary['collisions']!r}, "
                            "expected a count")
        elif count > 0:
            failures.append(f"{count} collision(s) reported by SUMO")
    return failures


def check_ac_lane(args, summary, summary_path, steps, failures):
    """max_abs_ac_lane: a number, agreeing with steps.csv, within --max-abs-ac-lane."""
    value = summary.get("max_abs_ac_lane")
    if not isinstance(value, (int, float)) or isinstance(value, bool):
        failures.append(f"{summary_path}: 'max_abs_ac_lane' is {value!r}, expected a number")
        return
    if steps is not None and steps[2] > 0 and \
            abs(steps[4] - value) > CSV_TOLERANCE + 1e-3 * abs(value):
        failures.append(f"max_abs_ac_lane = {value:g} in summary.json but max |ac_lane| = "
                        f"{steps[4]:g} in steps.csv")
    if args.max_abs_ac_lane is not None and not value <= args.max_abs_ac_lane:
        failures.append(f"max_abs_ac_lane = {value:g} m/s^2 exceeds {args.max_abs_ac_lane:g} "
                        "(lateral acceleration on the lane shapes)")


def self_test():
    """Checks the checker on fabricated runs: a good one passes, each defect is caught."""
    import tempfile
    good_summary = {key: 1.0 for key in SUMMARY_KEYS}
    good_summary.update(complete=False, reason="end time reached", max_abs_ac=1.9,
                        max_abs_ac_lane=1.95,
                        collisions=0, rung_counts={"ipopt": 200}, min_gap_m=None)
    good_summary.update(distance_m=200.0, stalled_s=0.0)
    # 10 m/s for 20 s along the x axis, s = x; one row to edit at t = 10 s (x = 100 m).
    rows = [f"{i / 10:.1f},{i:.1f},{i:.1f},0,10,0,0,0.01,{1.9 if i == 7 else 1.0},"
            f"{1.95 if i == 8 else 1.0},30,20,,,"
            f"ipopt,2.5,2.1" for i in range(201)]

    def rest_at_100(r):
        return r[:100] + [r[100].replace(",0,10,0,0,", ",0,0.05,0,0,")] + r[101:]

    cases = [  # name, summary text edit, rows edit, extra args, should pass
        ("good", None, None, ["--max-abs-ac", "2.05", "--max-abs-ac-lane", "2.05",
                              "--no-collisions"], True),
        ("planning CPU time above its wall time", None,
         lambda r: r[:9] + [r[9].rsplit(",", 1)[0] + ",3.5"] + r[10:], [], False),
        ("ac on the lanes over the bound", None, None, ["--max-abs-ac", "2.05",
                                                         "--max-abs-ac-lane", "1.9"], False),
        ("ac_lane disagrees with steps", lambda s: s.replace('"max_abs_ac_lane": 1.95',
                                                             '"max_abs_ac_lane": 1.0'), None,
         [], False),
        ("ac_lane missing", lambda s: s.replace('"max_abs_ac_lane"', '"max_ac_lane"'), None,
         [], False),
        ("end not reached", None, lambda r: r[:150], [], False),
        ("complete though short", lambda s: s.replace('"complete": false', '"complete": true'),
         lambda r: r[:150], [], True),
        ("ac over the bound", None, None, ["--max-abs-ac", "1.5"], False),
        ("baseline not over", None, None, ["--exceeds-ac", "2.0"], False),
        ("collision", lambda s: s.replace('"collisions": 0', '"collisions": 2'), None,
         ["--no-collisions"], False),
        ("NaN in summary", lambda s: s.replace('"rms_a": 1.0', '"rms_a": NaN'), None, [], False),
        ("nan in steps", None, lambda r: [r[0].replace(",0.01,", ",nan,")] + r[1:], [], False),
        ("key missing", lambda s: s.replace('"solve_ms_p99"', '"solve_p99"'), None, [], False),
        ("no leader seen", None, None, ["--max-min-gap", "30"], False),
        ("leader seen", lambda s: s.replace('"min_gap_m": null', '"min_gap_m": 12.5'), None,
         ["--max-min-gap", "30"], True),
        ("far enough", None, None, ["--min-distance", "150"], True),
        ("not far enough", None, None, ["--min-distance", "250"], False),
        ("stops at the point", None, rest_at_100, ["--stops-near", "100.5,0"], True),
        ("never stops", None, None, ["--stops-near", "100,0"], False),
        ("stops elsewhere", None, rest_at_100, ["--stops-near", "105,0"], False),
        ("never stalled", None, None, ["--max-stalled", "0"], True),
        ("stalled", lambda s: s.replace('"stalled_s": 0.0', '"stalled_s": 37.5'), None,
         ["--max-stalled", "0"], False),
        ("stall count missing", lambda s: s.replace('"stalled_s"', '"stalled"'), None,
         ["--max-stalled", "0"], False),
        ("summary disagrees with steps", lambda s: s.replace('"max_abs_ac": 1.9',
                                                             '"max_abs_ac": 1.2'), None, [],
         False),
    ]
    header = ",".join(STEP_COLUMNS)
    wrong = []
    with tempfile.TemporaryDirectory() as root:
        for name, edit_summary, edit_rows, extra, should_pass in cases:
            run_dir = os.path.join(root, name.replace(" ", "_"))
            os.mkdir(run_dir)
            text = json.dumps(good_summary)
            with open(os.path.join(run_dir, "summary.json"), "w", encoding="utf-8") as f:
                f.write(edit_summary(text) if edit_summary else text)
            with open(os.path.join(run_dir, "steps.csv"), "w", encoding="utf-8") as f:
                f.write("\n".join([header] + (edit_rows(rows) if edit_rows else rows)) + "\n")
            failures = check(parse_args([run_dir, "--end", "20"] + extra), None)
            if (not failures) != should_pass:
                wrong.append(f"{name}: expected {'pass' if should_pass else 'failure'}, "
                             f"got {failures or 'pass'}")
    for line in wrong:
        print(f"check_summary.py --self-test: {line}", file=sys.stderr)
    print(f"check_summary.py --self-test: {len(cases) - len(wrong)}/{len(cases)} cases right")
    return 1 if wrong else 0


def main(argv):
    if argv == ["--self-test"]:
        return self_test()
    command = None
    if "--" in argv:
        split = argv.index("--")
        argv, command = argv[:split], argv[split + 1:]
        if not command:
            print("check_summary.py: nothing to run after --", file=sys.stderr)
            return 2
    args = parse_args(argv)
    exit_status = run_command(command, args.dir) if command else None
    failures = check(args, exit_status)
    for failure in failures:
        print(f"check_summary.py: {args.dir}: {failure}", file=sys.stderr)
    if failures:
        return 1
    print(f"check_summary.py: {args.dir}: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
