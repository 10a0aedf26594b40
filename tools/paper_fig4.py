#!/usr/bin/python3
"""Reproduce the paper's Fig. 4 (Zhang et al., ITSC 2019) offline with `inlane plan`.

usage: /usr/bin/python3 tools/paper_fig4.py BUILD_DIR OUT_DIR

Writes the paper's U-turn knots (17 knots, 150 m, radius 10 m, perturbed within 0.05 m),
runs the four rows of Fig. 4 (comfort cruise 18 s, sport cruise 15 s, stop at s = 130 m,
slow lead at 3 m/s for 10 s 40 m ahead with a 5 m buffer), v0 = 15 m/s, v_ref = 20 m/s,
the paper's limits, and writes OUT_DIR/<row>.csv, OUT_DIR/<row>.json, OUT_DIR/fig4.md
(distances next to the paper's) and OUT_DIR/fig4.png (columns s(t), v(t) with the
curvature bound, a(t), a_c(t); bounds dashed).
"""
import csv
import json
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LIMITS = {"a_min": -4.0, "a_max": 2.0, "ac_max": 2.0, "v_max": 30.0}
ROWS = [
    ("comfort_cruise", "comfort cruise, 18 s", ["--preset", "comfort", "--horizon", "18"], "121.83 m in 18 s"),
    ("sport_cruise", "sport cruise, 15 s", ["--preset", "sport", "--horizon", "15"], "128.04 m in 15 s"),
    ("stop_130", "stop at s = 130 m", ["--task", "stop", "--stop-s", "130", "--horizon", "18"], "stops at 130 m"),
    ("slow_lead", "lead at 3 m/s for 10 s", ["--lead", "40,3,10", "--buffer", "5", "--horizon", "18"], "keeps 5 m"),
]


def read_rows(path):
    with open(path, newline="") as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    build, out = argv[1], argv[2]
    os.makedirs(out, exist_ok=True)
    knots = os.path.join(out, "uturn_knots.csv")
    subprocess.run([os.path.join(build, "tests", "uturn_knots_csv"), knots, "uturn"], check=True)
    inlane = os.path.join(build, "sim", "inlane")
    results = []
    for name, title, args, paper in ROWS:
        traj = os.path.join(out, name + ".csv")
        run = subprocess.run([inlane, "plan", "--knots", knots, "--v0", "15", "--vref", "20", *args, "--out", traj],
                             capture_output=True, text=True, stdin=subprocess.DEVNULL)
        if run.returncode != 0:
            print(f"paper_fig4: {name}: inlane plan failed: {run.stderr.strip()}", file=sys.stderr)
            return 1
        summary = json.loads(run.stdout)
        with open(os.path.join(out, name + ".json"), "w") as f:
            json.dump(summary, f, indent=2)
        results.append((name, title, paper, summary, read_rows(traj)))

    fig, axes = plt.subplots(len(results), 4, figsize=(16, 3.2 * len(results)))
    for row, (name, title, _, summary, traj) in zip(axes, results):
        t = [r["t"] for r in traj]
        row[0].plot(t, [r["s"] for r in traj])
        row[0].set_ylabel(f"{title}\ns [m]")
        curve = [min(LIMITS["v_max"], math.sqrt(LIMITS["ac_max"] / abs(r["kappa"]))) if abs(r["kappa"]) > 1e-9
                 else LIMITS["v_max"] for r in traj]
        row[1].plot(t, [r["v"] for r in traj], label="v")
        row[1].plot(t, curve, "r--", lw=1, label="min(v_max, sqrt(a_c,max/|κ(s)|))")
        row[1].set_ylabel("v [m/s]")
        row[1].set_ylim(0, 32)
        row[2].plot(t, [r["a"] for r in traj])
        row[2].axhline(LIMITS["a_min"], color="r", ls="--", lw=1)
        row[2].axhline(LIMITS["a_max"], color="r", ls="--", lw=1)
        row[2].set_ylabel("a [m/s²]")
        row[3].plot(t, [r["ac"] for r in traj])
        for bound in (-LIMITS["ac_max"], LIMITS["ac_max"]):
            row[3].axhline(bound, color="r", ls="--", lw=1)
        row[3].set_ylabel("a_c = v²κ [m/s²]")
        for ax in row:
            ax.grid(alpha=0.3)
    axes[0][1].legend(fontsize=7, loc="lower right")
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    fig.suptitle("inlane plan on the paper's U-turn (cf. Fig. 4 of Zhang et al. 2019)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4.png.tmp.png"), dpi=100)
    os.replace(os.path.join(out, "fig4.png.tmp.png"), os.path.join(out, "fig4.png"))

    lines = ["# The paper's Fig. 4, reproduced by `tools/paper_fig4.py`", "",
             "| row | distance [m] | horizon [s] | max \\|a_c\\| [m/s²] | max \\|jerk\\| [m/s³] | rung | status "
             "| iterations | solve [ms] | paper |", "|---|---|---|---|---|---|---|---|---|---|"]
    for name, title, paper, summary, traj in results:
        lines.append(f"| {title} | {summary['distance']:.2f} | {traj[-1]['t']:.1f} | {summary['max_abs_ac']:.3f} | "
                     f"{summary['max_abs_jerk']:.3f} | {summary['rung']} | {summary['status']} | "
                     f"{summary['iterations']} | {summary['solve_ms']:.1f} | {paper} |")
    lines += ["", "![Fig. 4](fig4.png)", ""]
    with open(os.path.join(out, "fig4.md"), "w") as f:
        f.write("\n".join(lines))
    print(f"paper_fig4: {os.path.join(out, 'fig4.md')}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
