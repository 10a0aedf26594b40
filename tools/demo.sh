#!/usr/bin/env bash
# Setup (packages, build), then the main job, written to runs/demo/:
#   paper/   the paper's Fig. 4 reproduced offline (inlane plan on its U-turn)
#   suite/   the closed-loop scenario suite: planner presets vs SUMO's driver, report.md
# Extra arguments go to `inlane suite` (e.g. --scenarios uturn,mountain --end 60).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/tools/setup.sh"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
build_dir=${INLANE_BUILD_DIR:-$root/build}
out=$root/runs/demo
"$build_dir/sim/inlane" --version
/usr/bin/python3 "$root/tools/paper_fig4.py" "$build_dir" "$out/paper"
status=0
"$build_dir/sim/inlane" suite --out "$out/suite" "$@" </dev/null || status=$?
echo "demo: paper's Fig. 4 at $out/paper/fig4.md"
echo "demo: suite report at $out/suite/report.md"
exit $status
