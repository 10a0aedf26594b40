// `inlane smooth`: placeholder until its issue lands; says so and fails.
#include <iostream>

#include "sim/cli/commands.hpp"

namespace inlane::cli {

int smooth_command(int /*argc*/, char** /*argv*/) {
  std::cerr << "inlane smooth: not implemented yet\n";
  return 2;
}

}  // namespace inlane::cli
