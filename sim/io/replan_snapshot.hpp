#pragma once
// One replan of a controlled vehicle as its planner saw it, saved to JSON so that it can
// be replayed offline (a unit test, a benchmark) with the same warm start, settings and
// curvature: closed-loop trouble that `inlane plan` on a cut of the knots does not
// reproduce (other Phase I, no lane-curvature envelope, no budget, cold start).
// Written when INLANE_REPLAN_SNAPSHOT asks for it (sim/control/replan_snapshot_hook.hpp).
#include <string>
#include <vector>

#include "planner/speed/speed_planner.hpp"

namespace inlane::sim {

struct ReplanSnapshot {
  SpeedPlannerInput input;
  double elapsed_s = 0.0;  // since the previous plan (replan()'s argument)
  // The settings a controller changes from SpeedPlannerSettings' defaults.
  bool use_stagewise = false;
  int replan_budget_iterations = 0;
  double ac_margin_mps2 = 0.02;
  // The planning curvature: the lane-curvature envelope's node values (exact when the
  // planner's curvature is such an envelope with this node spacing; sampled otherwise).
  double curvature_step_m = 0.5;
  std::vector<double> curvature_nodes;
  double road_length_m = 0.0;
  std::vector<SpeedLimitZone> zones;
  SpeedPlanner::WarmMemory warm;  // without its definition (no solve reads it)
};

// The planner's state before replan(input, elapsed_s).
ReplanSnapshot take_replan_snapshot(const SpeedPlanner& planner, const SpeedPlannerInput& input, double elapsed_s);

// Throws std::runtime_error naming the path (and, reading, the field) on failure.
void write_replan_snapshot(const std::string& path, const ReplanSnapshot& snapshot);
ReplanSnapshot read_replan_snapshot(const std::string& path);

// A planner in the snapshot's state: replan(snapshot.input, snapshot.elapsed_s) on it
// repeats the closed loop's replan.
SpeedPlanner planner_from_snapshot(const ReplanSnapshot& snapshot);

}  // namespace inlane::sim
