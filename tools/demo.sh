#!/usr/bin/env bash
# Setup (packages, build), then the main job, written to runs/demo/:
#   paper/   the paper's Fig. 4 reproduced offline (inlane plan on its U-turn)
#   suite/   the closed-loop scenario suite: planner presets vs SUMO's driver, report.md
# Extra arguments go to `inlane suite` (e.g. --scenarios uturn,mountain --end 60, or
# --jobs 1 for timing studies; by default as many runs at once as there are cores).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${INLANE_BUILD_DIR:-$root/build}
"$root/tools/setup.sh"
source "$root/tools/env.sh"
out=$root/runs/demo
"$build_dir/sim/inlane" --version
echo "demo: 1/2 the paper's Fig. 4 (inlane plan, offline) -> $out/paper" >&2
SECONDS=0
/usr/bin/python3 "$root/tools/paper_fig4.py" "$build_dir" "$out/paper"
echo "demo: 2/2 the scenario suite (inlane suite) -> $out/suite" >&2
status=0
"$build_dir/sim/inlane" suite --out "$out/suite" "$@" </dev/null || status=$?
echo "demo: done in $((SECONDS / 60)) min $((SECONDS % 60)) s (after setup)"
echo "demo: paper's Fig. 4 at $out/paper/fig4.md"
echo "demo: suite report at $out/suite/report.md"
exit $status
