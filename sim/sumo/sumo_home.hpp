#pragma once

namespace inlane::sim {

// SUMO warns and skips XML validation without SUMO_HOME; default it to Debian's path.
void ensure_sumo_home();

}  // namespace inlane::sim
