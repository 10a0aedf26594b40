#pragma once
// Phase II's starting point: the speed envelope (and s_free's upper side) followed within
// the acceleration and jerk limits, simulated with the paper's constant-jerk steps.
// Close to feasible, so Ipopt needs few iterations.
#include <vector>

#include "planner/speed/braking_profile.hpp"
#include "planner/speed/plan_result.hpp"
#include "planner/speed/speed_envelope.hpp"
#include "planner/speed/speed_limits.hpp"

namespace inlane {

struct GuessInput {
  MotionState start;
  double v_ref_mps = 20.0;
  SpeedLimits limits;
  const SpeedEnvelope* envelope = nullptr;  // may be null
  std::vector<double> s_max;                // empty or one per grid point
  double follow_decel_mps2 = 2.0;           // planned braking towards s_max
  double envelope_fraction = 0.95;          // aim this far under the envelope
  double tracking_s = 0.5;                  // time constant of the speed tracking
  double dt_s = 0.1;
  int num_points = 81;
};

std::vector<TrajectoryPoint> envelope_following_guess(const GuessInput& input);

// [s.., v.., a..] of a trajectory, the SpeedProblem's state layout.
std::vector<double> states_of(const std::vector<TrajectoryPoint>& trajectory);

}  // namespace inlane
