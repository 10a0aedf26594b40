// inlane-gui: `inlane sim --gui` (which runs this), the same `inlane sim` built against
// libtraci so that it can start sumo-gui (libsumo has no GUI).
#include "sim/cli/commands.hpp"

int main(int argc, char** argv) { return inlane::cli::sim_command(argc, argv); }
