#pragma once
// A debugging aid, off unless asked for: INLANE_REPLAN_SNAPSHOT=PATH with
// INLANE_REPLAN_SNAPSHOT_AT=T (SUMO time, s) and optionally INLANE_REPLAN_SNAPSHOT_ID=ID
// saves the replan of the step at T (of vehicle ID; else of every controlled vehicle,
// PATH then gets "-ID" before its extension) as a sim/io/replan_snapshot.hpp file, to
// replay offline. Nothing else changes.
#include <string>

#include "planner/speed/speed_planner.hpp"

namespace inlane::sim {

void maybe_snapshot_replan(const std::string& vehicle_id, double time_s, const SpeedPlanner& planner,
                           const SpeedPlannerInput& input, double elapsed_s);

}  // namespace inlane::sim
