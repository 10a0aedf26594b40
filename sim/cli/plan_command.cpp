// `inlane plan`: placeholder until its issue lands; says so and fails.
#include <iostream>

#include "sim/cli/commands.hpp"

namespace inlane::cli {

int plan_command(int /*argc*/, char** /*argv*/) {
  std::cerr << "inlane plan: not implemented yet\n";
  return 2;
}

}  // namespace inlane::cli
