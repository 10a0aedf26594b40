#!/usr/bin/env bash
# Setup (packages, build), then the main job: the closed-loop scenario suite with its
# reports, written to runs/demo/. Extra arguments go to `inlane suite`.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/tools/setup.sh"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
build_dir=${INLANE_BUILD_DIR:-$root/build}
out=$root/runs/demo
"$build_dir/sim/inlane" --version
"$build_dir/sim/inlane" suite --out "$out" "$@"
echo "demo: report at $out/report.md"
