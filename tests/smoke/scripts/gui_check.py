#!/usr/bin/env python3
"""gui_check.py INLANE CONFIG OUT END SHOT_AT: `inlane sim --gui` (sumo-gui over TraCI,
under Xvfb) next to an embedded `inlane sim` of the same scenario and seed: the two must
drive the same (same_physics.py), and the GUI run's screenshot must be a real image of
the view (not blank: many colours, the controlled vehicle's green among them)."""
import os
import shutil
import subprocess
import sys

from traci_host import skip_unless_localhost_resolves

import matplotlib.image as mpimg
import numpy as np


def check_screenshot(path):
    if not os.path.exists(path):
        sys.exit(f"{path}: no screenshot written")
    image = mpimg.imread(path)
    height, width = image.shape[:2]
    if width < 640 or height < 400:
        sys.exit(f"{path}: {width}x{height}, expected the 1280x800 view")
    rgb = (np.asarray(image[:, :, :3]) * 255).round().astype(int)
    colours = len(np.unique(rgb.reshape(-1, 3), axis=0))
    if colours < 4 or rgb.std() < 10:
        sys.exit(f"{path}: blank ({colours} colours, std {rgb.std():.1f})")
    # The controlled vehicle is drawn green (40, 200, 60) when the first rung planned it.
    green = np.all(np.abs(rgb - [40, 200, 60]) <= 12, axis=2).sum()
    if green < 20:
        sys.exit(f"{path}: no controlled vehicle in view ({green} green pixels)")
    return f"screenshot {width}x{height}, {colours} colours, {green} vehicle pixels"


def main(argv):
    skip_unless_localhost_resolves()
    inlane, config, out, end, shot_at = argv[1:6]
    xvfb = shutil.which("xvfb-run")
    if xvfb is None:
        sys.exit("xvfb-run not found (Debian package xvfb, tools/packages.txt)")
    shutil.rmtree(out, ignore_errors=True)
    shot = f"{out}/gui/view.png"
    sumo_args = ["--", "--seed", "42", "--no-warnings", "true"]
    gui = [xvfb, "-a", "-s", "-screen 0 1280x1024x24", inlane, "sim", "--gui", "--config", config, "--end", end,
           "--out", f"{out}/gui", "--screenshot", shot, "--screenshot-at", shot_at] + sumo_args
    subprocess.run(gui, check=True, stdout=subprocess.DEVNULL, timeout=240)
    embedded = [inlane, "sim", "--config", config, "--end", end, "--out", f"{out}/embedded"] + sumo_args
    subprocess.run(embedded, check=True, stdout=subprocess.DEVNULL, timeout=240)
    check = os.path.join(os.path.dirname(os.path.abspath(__file__)), "same_physics.py")
    result = subprocess.run([sys.executable, check, f"{out}/gui", f"{out}/embedded", "--min-rows", "100"],
                            capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"gui and embedded differ: {result.stdout.strip()}{result.stderr.strip()}")
    print(f"{result.stdout.strip()}; {check_screenshot(shot)}")


if __name__ == "__main__":
    main(sys.argv)
