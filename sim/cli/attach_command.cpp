// `inlane attach`: runs inlane-attach, which sits next to this binary. The SUMO side is
// built twice, against libsumo (here) and libtraci (there); one binary cannot hold both.
#include "sim/cli/commands.hpp"
#include "sim/cli/sibling.hpp"

namespace inlane::cli {

int attach_command(int argc, char** argv) { return run_sibling("inlane-attach", "attach", argc, argv); }

}  // namespace inlane::cli
