#pragma once
// The SUMO side of the test-only faults (planner/solvers/fault_injection.hpp, switched
// on by INLANE_FAULT and never otherwise): called by the closed loop after each SUMO
// step and by the world reader on each snapshot. Without INLANE_FAULT both return at once.
#include <string>

#include "sim/sumo/world_snapshot.hpp"

namespace inlane::sim {

// After the SUMO step that ended at t_s: sets the fault clock, then does what is due to
// the ego `ego_id` (its leader removed, the ego moved on, SUMO closed). Empty id: the
// clock only.
void apply_sim_faults(double t_s, const std::string& ego_id);

// neighbour_route_empty: the snapshot's neighbours lose their routes and lanes ahead
// (as a vehicle whose route SUMO reports empty).
void apply_snapshot_faults(WorldSnapshot& world);

}  // namespace inlane::sim
