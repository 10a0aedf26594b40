#!/usr/bin/env python3
"""tools/soak.py's report from made-up run files: teleports and collisions of the
planner-driven vehicles only, SUMO's vehicles in the net per minute, planning times in
CPU time per window, the RSS line's growth. Exit 0 when all hold."""
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import soak  # noqa: E402

failures = []


def check(name, ok):
    if not ok:
        failures.append(name)


with tempfile.TemporaryDirectory() as d:
    with open(os.path.join(d, "warnings.log"), "w") as f:
        f.write("Warning: Teleporting vehicle 'soak1'; waited too long (yield), lane='a_0', time=9.00.\n"
                "Warning: Vehicle 'soak1' ends teleporting on edge 'b', time=9.00.\n"
                "Warning: Teleporting vehicle 'soak2'; waited too long (jam), lane='c_0', time=10.00.\n")
    total, ours = soak.teleports_of(os.path.join(d, "warnings.log"), {"soak2"})
    check("teleports counted", total == 2)
    check("teleports of planner-driven vehicles only", len(ours) == 1 and ours[0].startswith("soak2: waited"))
    check("no warnings file: unknown", soak.teleports_of(os.path.join(d, "none.log"), set()) == (None, []))

    with open(os.path.join(d, "summary.xml"), "w") as f:
        f.write('<summary>\n<step time="0.00" inserted="1" running="1" waiting="0"/>\n'
                '<step time="60.00" inserted="70" running="50" waiting="2"/>\n')  # cut short: no </summary>
    net = soak.sumo_summary(os.path.join(d, "summary.xml"))
    check("summary output read up to where it was cut", net == {0.0: (1, 0, 1), 60.0: (50, 2, 70)})

    with open(os.path.join(d, "collisions.xml"), "w") as f:
        f.write('<collisions><collision time="1.0" type="junction" lane=":j_7_0" pos="3" collider="a" victim="soak2"/>'
                '<collision time="2.0" type="junction" lane=":j_7_0" pos="3" collider="a" victim="b"/></collisions>')
    total, ours = soak.collisions_with(os.path.join(d, "collisions.xml"), {"soak2"})
    check("collisions with a planner-driven vehicle", total == 2 and len(ours) == 1)

    run = os.path.join(d, "run")
    os.makedirs(os.path.join(run, "vehicles", "soak2"))
    with open(os.path.join(run, "vehicles", "soak2", "steps.csv"), "w") as f:
        f.write("t,gap,rung,solve_ms,solve_cpu_ms\n")
        for i in range(1, 1200):  # 0.5 s apart, 0.5 .. 599.5 s
            t = i * 0.5
            f.write(f"{t},inf,stagewise,{10.0 if t < 300 else 1.0},{2.0 if t < 300 else 1.0}\n")
        f.write("600,inf,sumo,0,0\n")
        f.write("600.5,nan,stagewise,1,1\n")
    bad, files, rows, first, last, window, driven, per_window = soak.scan_outputs(run, 600.0)
    check("window a third of a short run", window == 200.0)
    check("NaN cell found, inf gap allowed", len(bad) == 1 and "gap=nan" in bad[0])
    check("first window in CPU time", soak.percentile(first["cpu"], 0.5) == 2.0)
    check("first window in wall time", soak.percentile(first["wall"], 0.5) == 10.0)
    check("last window in CPU time", soak.percentile(last["cpu"], 0.99) == 1.0)
    check("windows of the whole run (the end's step in the last)", sorted(per_window) == [0, 1, 2])
    check("baseline steps are no planning", sum(len(v) for v in per_window.values()) == 1200)

    # After its control ended (steps.csv 0.5-600.5 s) a vehicle is SUMO's: not counted.
    windows = soak.controlled_windows(run)
    check("control window from steps.csv", windows == {"soak2": (0.5, 600.5)})
    with open(os.path.join(d, "late.log"), "w") as f:
        f.write("Warning: Teleporting vehicle 'soak2'; waited too long (jam), lane='c_0', time=10.00.\n"
                "Warning: Teleporting vehicle 'soak2'; waited too long (jam), lane='c_0', time=700.00.\n")
    total, ours = soak.teleports_of(os.path.join(d, "late.log"), {"soak2"}, windows)
    check("teleports while planner-driven only", total == 2 and len(ours) == 1 and "time=10.00" in ours[0])
    with open(os.path.join(d, "late.xml"), "w") as f:
        f.write('<collisions><collision time="650.0" type="collision" lane="x_0" pos="3" collider="a" victim="soak2"/>'
                '</collisions>')
    check("collisions while planner-driven only",
          soak.collisions_with(os.path.join(d, "late.xml"), {"soak2"}, windows) == (1, []))

growth, slope = soak.fit_growth_percent([(0.0, 100.0), (60.0, 100.5), (120.0, 101.0)])
check("RSS line growth", abs(growth - 1.0) < 1e-12 and abs(slope - 1.0 / 120.0) < 1e-12)
check("flat RSS", soak.fit_growth_percent([(0.0, 5.0), (60.0, 5.0)])[0] == 0.0)

for name in failures:
    print(f"soak_report_test: FAILED: {name}")
sys.exit(1 if failures else 0)
