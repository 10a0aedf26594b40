#include "sim/sumo/sumo_home.hpp"

#include <cstdlib>

namespace inlane::sim {

void ensure_sumo_home() {
  const char* current = std::getenv("SUMO_HOME");
  if (current == nullptr || *current == '\0') setenv("SUMO_HOME", "/usr/share/sumo", 1);
}

}  // namespace inlane::sim
