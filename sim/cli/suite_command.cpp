// `inlane suite`: placeholder until its issue lands; says so and fails.
#include <iostream>

#include "sim/cli/commands.hpp"

namespace inlane::cli {

int suite_command(int /*argc*/, char** /*argv*/) {
  std::cerr << "inlane suite: not implemented yet\n";
  return 2;
}

}  // namespace inlane::cli
