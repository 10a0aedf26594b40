#pragma once
// Plans that controlled vehicles share with each other (a fleet): a controlled neighbour
// enters the path-time graph with its last planned trajectory instead of a constant-speed
// guess. Every plan of a step reads the plans published at the end of the step before
// (all vehicles plan against the same board, in any order or thread: the results do not
// depend on either). Pure: no SUMO.
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "planner/geometry/guide_line.hpp"
#include "planner/obstacles/prediction.hpp"
#include "planner/speed/plan_result.hpp"
#include "sim/sumo/world_snapshot.hpp"

namespace inlane::sim {

struct SharedPlan {
  double t_s = 0.0;  // SUMO time the plan starts at
  double length_m = 5.0;
  double width_m = 1.8;
  std::vector<PredictedPose> poses;  // the centre's, t_s in SUMO time, strictly increasing
  std::vector<double> speeds_mps;    // one per pose
};

using SharedPlans = std::unordered_map<std::string, SharedPlan>;

// The plan `trajectory` (front bumper s on `line`, times from t_s) as centre poses, half a
// length behind the front along the line (straight on beyond either end of it).
SharedPlan share_plan(const GuideLine& line, const std::vector<TrajectoryPoint>& trajectory, double t_s,
                      double length_m, double width_m);

struct SharedPlanUse {
  // The measured vehicle must be this close to where its plan puts it now, else SUMO
  // drove it otherwise (safe speed, a lane change, a junction) and the plan is not used.
  double max_position_error_m = 1.0;
  double max_speed_error_mps = 1.0;
};

// The shared plan as a prediction on the planner's clock (t = 0 is now_s), poses every
// dt_s up to horizon_s (beyond the plan's end straight on at its last speed); nullopt when
// the plan does not cover now or disagrees with the measured state.
std::optional<std::vector<PredictedPose>> predict_from_shared_plan(const SharedPlan& plan, const VehicleState& measured,
                                                                   double now_s, double horizon_s, double dt_s,
                                                                   const SharedPlanUse& use = {});

}  // namespace inlane::sim
