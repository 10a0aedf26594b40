#!/usr/bin/env bash
# Setup (packages, build), then the whole ctest suite: unit tests and smoke simulations.
# Extra arguments go to ctest, e.g. `tools/test.sh -L unit` or `-R Spiral`.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${INLANE_BUILD_DIR:-$root/build}
"$root/tools/setup.sh"
source "$root/tools/env.sh"
cd "$build_dir"
ctest --output-on-failure --parallel "$(nproc)" --timeout 900 "$@" </dev/null
