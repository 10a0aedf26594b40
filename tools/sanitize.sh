#!/usr/bin/env bash
# The unit and CLI tests under AddressSanitizer + UndefinedBehaviorSanitizer: configures
# build-asan/ with clang and -DINLANE_SANITIZE=ON (any UB or memory error aborts the test
# that meets it), builds everything, runs ctest -L unit (extra arguments go to ctest, e.g.
# `tools/sanitize.sh -L cli`). A separate job from tools/test.sh: the sanitized build of
# everything takes as long again as the Release one.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${INLANE_ASAN_BUILD_DIR:-$root/build-asan}
"$root/tools/setup.sh" >/dev/null  # packages (clang, its runtimes) and the Release build the smoke tests need
source "$root/tools/env.sh"
cmake -S "$root" -B "$build_dir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DINLANE_SANITIZE=ON >/dev/null
cmake --build "$build_dir" --parallel "$(nproc)"
cd "$build_dir"
# Leaks: libsumo and Ipopt keep singletons until exit; the tests' own leaks are not the question here.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
if [ $# -eq 0 ]; then set -- -L unit -LE fuzz; fi
ctest --output-on-failure --parallel "$(nproc)" --timeout 1800 "$@" </dev/null
