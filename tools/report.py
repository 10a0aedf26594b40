#!/usr/bin/python3
"""Draw the plots of an `inlane suite` folder (Debian's python3-matplotlib).

usage: /usr/bin/python3 tools/report.py SUITE_DIR [SCENARIO ...]

For each scenario in SUITE_DIR/summary.csv (or only those named; `inlane suite` runs
one process per scenario, several at once) it writes, into SUITE_DIR/plots/:
  <scenario>_speed.png       v(s) per run with the speed limit and the curvature envelope
  <scenario>_dynamics.png    a(t), jerk(t), ac(t) with their bounds, all runs overlaid
  <scenario>_path_time.png   blocked regions of the path-time graph and planned s(t)
  <scenario>_guide_line.png  the guide line like the paper's Fig. 2: x-y with knots, theta(s), kappa(s)
Missing inputs (a failed run, no obstacles) give a plot that says so, never a crash.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# The paper's limits, used when a run's summary.json does not state its own.
DEFAULT_LIMITS = {"a_min": -4.0, "a_max": 2.0, "jerk_min": -4.0, "jerk_max": 4.0, "ac_max": 2.0}


def read_csv(path):
    """Rows of a CSV with a header as dicts of floats (non-numbers kept as text)."""
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        rows = []
        for row in csv.DictReader(f):
            parsed = {}
            for key, value in row.items():
                try:
                    parsed[key] = float(value)
                except (TypeError, ValueError):
                    parsed[key] = value
            rows.append(parsed)
        return rows


def column(rows, name):
    return [r[name] if isinstance(r.get(name), float) else math.nan for r in rows]


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def limits_of(summary):
    limits = dict(DEFAULT_LIMITS)
    for key, value in (summary.get("limits") or {}).items():
        if isinstance(value, (int, float)):
            limits[key] = float(value)
    return limits


def driven_builds(guide):
    """The guide_line.csv rows of each Phase I build, each cut where the next build takes
    over (a later build supersedes earlier ones from its first s on)."""
    builds = sorted({r.get("build", 1.0) for r in guide})
    starts = [min(r["s"] for r in guide if r.get("build", 1.0) == b) for b in builds]
    parts = []
    for i, build in enumerate(builds):
        until = starts[i + 1] if i + 1 < len(builds) else math.inf
        parts.append([r for r in guide if r.get("build", 1.0) == build and r["s"] <= until])
    return parts


def say_missing(ax, text):
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes, color="gray")


class Run:
    def __init__(self, suite_dir, row):
        self.label = row["controller"] + ("/" + row["preset"] if row.get("preset") else "")
        self.controller = row["controller"]
        self.dir = os.path.join(suite_dir, row["run_dir"])
        self.steps = read_csv(os.path.join(self.dir, "steps.csv"))
        self.summary = read_json(os.path.join(self.dir, "summary.json"))
        self.limits = limits_of(self.summary)


def plot_speed(scenario, runs, out):
    fig, ax = plt.subplots(figsize=(9, 4.5))
    drawn_envelope = False
    for run in runs:
        if not run.steps:
            continue
        s, v = column(run.steps, "s"), column(run.steps, "v")
        ax.plot(s, v, label=run.label)
        if not drawn_envelope and run.controller == "planner":
            ax.plot(s, column(run.steps, "speed_limit"), "k--", lw=1, label="speed limit")
            ax.plot(s, column(run.steps, "v_envelope"), "r:", lw=1.2, label="speed envelope")
            drawn_envelope = True
    guide = next((read_csv(os.path.join(r.dir, "guide_line.csv")) for r in runs
                  if os.path.exists(os.path.join(r.dir, "guide_line.csv"))), [])
    if guide:
        ac_max = runs[0].limits["ac_max"]
        guide = [r for part in driven_builds(guide) for r in part]
        s = column(guide, "s")
        curve = [math.sqrt(ac_max / abs(k)) if abs(k) > 1e-6 else math.nan for k in column(guide, "kappa")]
        ax.plot(s, curve, color="orange", lw=1, alpha=0.7, label="sqrt(ac_max/|κ|)")
    if not any(run.steps for run in runs):
        say_missing(ax, "no run recorded steps")
    ax.set_xlabel("s along the guide line [m]")
    ax.set_ylabel("v [m/s]")
    top = max([max([x for x in column(r.steps, "v") if not math.isnan(x)] or [0]) for r in runs] + [1.0])
    ax.set_ylim(0, top * 1.4 + 1)
    ax.set_title(f"{scenario}: speed over distance")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def plot_dynamics(scenario, runs, out):
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    specs = [("a", "a [m/s²]", "a_min", "a_max"), ("jerk", "jerk [m/s³]", "jerk_min", "jerk_max"),
             ("ac", "a_c = v²κ [m/s²]", None, "ac_max")]
    limits = runs[0].limits if runs else DEFAULT_LIMITS
    for ax, (name, label, lo, hi) in zip(axes, specs):
        for run in runs:
            if run.steps:
                ax.plot(column(run.steps, "t"), column(run.steps, name), label=run.label, lw=1)
        ax.axhline(limits[hi], color="r", ls="--", lw=1)
        ax.axhline(limits[lo] if lo else -limits[hi], color="r", ls="--", lw=1)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    if not any(run.steps for run in runs):
        say_missing(axes[0], "no run recorded steps")
    axes[0].legend(loc="upper right", fontsize=8)
    axes[0].set_title(f"{scenario}: acceleration, jerk and centripetal acceleration (bounds dashed)")
    axes[-1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def plot_path_time(scenario, runs, out):
    """Blocked regions, s_free bounds and the planned s(t) of one planner snapshot.

    The snapshot shown is the one whose plan comes closest to its upper bound: the
    moment the obstacles mattered most (the first snapshot when nothing blocks)."""
    fig, ax = plt.subplots(figsize=(9, 4.5))
    run = next((r for r in runs if r.controller == "planner" and os.path.exists(os.path.join(r.dir, "plans.csv"))), None)
    if run is None:
        say_missing(ax, "no planner run recorded plans")
    else:
        plans = read_csv(os.path.join(run.dir, "plans.csv"))
        graph = read_csv(os.path.join(run.dir, "path_time.csv"))
        plan_by_t0, graph_by_t0 = {}, {}
        for r in plans:
            plan_by_t0.setdefault(r.get("t0"), []).append(r)
        for r in graph:
            graph_by_t0.setdefault(r.get("t0"), []).append(r)
        t0 = _closest_snapshot(plan_by_t0, graph_by_t0)
        if t0 is None:
            say_missing(ax, "plans.csv is empty")
        else:
            snap = graph_by_t0.get(t0, [])
            by_obstacle = {}
            for r in snap:
                if _is_blocked(r):
                    by_obstacle.setdefault(r.get("obstacle") or "?", []).append(r)
            for i, (name, rows) in enumerate(sorted(by_obstacle.items())):
                ax.fill_between(column(rows, "t"), column(rows, "blocked_lo"), column(rows, "blocked_hi"),
                                color="red", alpha=0.4, label="blocked (by obstacle)" if i == 0 else None)
                mid = rows[len(rows) // 2]
                ax.annotate(str(name), (mid["t"], mid["blocked_hi"]), fontsize=7, color="darkred")
            bounds = {}
            for r in snap:  # one s_free row per grid time (repeated per obstacle)
                bounds.setdefault(r["t"], (r["s_min"], r["s_max"]))
            times = sorted(bounds)
            upper = [bounds[t][1] if math.isfinite(bounds[t][1]) else math.nan for t in times]
            lower = [bounds[t][0] if math.isfinite(bounds[t][0]) else math.nan for t in times]
            if any(not math.isnan(x) for x in upper):
                ax.plot(times, upper, "g--", lw=1, label="s_max(t) (front bumper, with buffer)")
            if any(not math.isnan(x) for x in lower):
                ax.plot(times, lower, "g:", lw=1, label="s_min(t)")
            plan = plan_by_t0[t0]
            ax.plot(column(plan, "t"), column(plan, "s"), "b", label=f"planned s(t) at t0 = {t0:.1f} s")
            ax.legend(loc="upper left", fontsize=8)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("s [m]")
    ax.set_title(f"{scenario}: path-time graph")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def _closest_snapshot(plan_by_t0, graph_by_t0):
    starts = sorted(t0 for t0 in plan_by_t0 if isinstance(t0, float))
    if not starts:
        return None
    best, best_gap = starts[0], math.inf
    for t0 in starts:
        upper = {}
        for r in graph_by_t0.get(t0, []):
            if isinstance(r.get("s_max"), float) and math.isfinite(r["s_max"]):
                upper[round(r["t"], 3)] = min(upper.get(round(r["t"], 3), math.inf), r["s_max"])
        for p in plan_by_t0[t0]:
            gap = upper.get(round(p["t"], 3), math.inf) - p["s"]
            if gap < best_gap:
                best, best_gap = t0, gap
    return best


def _is_blocked(row):
    lo, hi = row.get("blocked_lo"), row.get("blocked_hi")
    return isinstance(lo, float) and isinstance(hi, float) and math.isfinite(lo) and hi > lo


def plot_guide_line(scenario, runs, out):
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    run = next((r for r in runs if os.path.exists(os.path.join(r.dir, "guide_line.csv"))), None)
    if run is None:
        for ax in axes:
            say_missing(ax, "no guide_line.csv")
    else:
        guide = read_csv(os.path.join(run.dir, "guide_line.csv"))
        knots = read_csv(os.path.join(run.dir, "knots.csv"))
        # One line per Phase I build (the loop rebuilds the line as the ego drives on);
        # drawing them joined would invent segments between builds.
        builds = driven_builds(guide)
        for i, part in enumerate(builds):
            label = "guide line" + (f"s ({len(builds)} builds)" if len(builds) > 1 else "")
            axes[0].plot(column(part, "x"), column(part, "y"), "g", lw=1.2, label=label if i == 0 else None)
            axes[1].plot(column(part, "s"), column(part, "theta"), lw=1)
            axes[2].plot(column(part, "s"), column(part, "kappa"), lw=1)
        if knots:
            axes[0].plot(column(knots, "x"), column(knots, "y"), "o", color="gold", ms=3, label="knots")
        axes[0].set_aspect("equal", adjustable="datalim")
        axes[0].set_xlabel("x [m]")
        axes[0].set_ylabel("y [m]")
        axes[0].legend(fontsize=8)
        axes[1].set_xlabel("s [m]")
        axes[1].set_ylabel("θ [rad]")
        axes[2].set_xlabel("s [m]")
        axes[2].set_ylabel("κ [1/m]")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(f"{scenario}: smoothed guide line (Phase I)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) == 2 else 2
    suite_dir, wanted = argv[1], argv[2:]
    summary_path = os.path.join(suite_dir, "summary.csv")
    if not os.path.exists(summary_path):
        print(f"report.py: {summary_path}: no such file (run `inlane suite --out {suite_dir}` first)", file=sys.stderr)
        return 1
    with open(summary_path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "scenario" not in rows[0] or "run_dir" not in rows[0]:
        print(f"report.py: {summary_path}: expected a header with scenario,controller,preset,...,run_dir", file=sys.stderr)
        return 1
    scenarios = []
    for row in rows:
        if row["scenario"] not in scenarios:
            scenarios.append(row["scenario"])
    unknown = [name for name in wanted if name not in scenarios]
    if unknown:
        print(f"report.py: {summary_path} has no scenario {', '.join(unknown)}", file=sys.stderr)
        return 2
    if wanted:
        scenarios = [name for name in scenarios if name in wanted]
    plots = os.path.join(suite_dir, "plots")
    os.makedirs(plots, exist_ok=True)
    for scenario in scenarios:
        runs = [Run(suite_dir, r) for r in rows if r["scenario"] == scenario]
        for name, draw in (("speed", plot_speed), ("dynamics", plot_dynamics),
                           ("path_time", plot_path_time), ("guide_line", plot_guide_line)):
            target = os.path.join(plots, f"{scenario}_{name}.png")
            partial = target + ".tmp.png"
            draw(scenario, runs, partial)
            os.replace(partial, target)
    print(f"report.py: {len(scenarios) * 4} plots in {plots}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
