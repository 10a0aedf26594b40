#pragma once
// Runs another inlane executable that sits next to this one (inlane-attach, inlane-gui:
// the SUMO side built against libtraci; one binary cannot hold both builds) with this
// process's arguments. Returns only when that fails (exit code 1, message on stderr).
namespace inlane::cli {

int run_sibling(const char* executable, const char* command, int argc, char** argv);

}  // namespace inlane::cli
