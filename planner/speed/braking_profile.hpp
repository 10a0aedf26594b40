#pragma once
// The last rung of the fallback chain: a jerk-limited stop on Phase II's own time grid,
// feasible by construction for the v, a and jerk bounds and the constant-jerk dynamics
// (it ramps to the strongest allowed braking, then ramps back so that v and a reach 0
// together, then stands still).
#include <vector>

#include "planner/speed/plan_result.hpp"
#include "planner/speed/speed_limits.hpp"

namespace inlane {

struct MotionState {
  double s = 0.0;
  double v = 0.0;
  double a = 0.0;
};

// num_points grid points t_i = i * dt_s from the initial state (a0 clamped into the
// acceleration bounds, v0 >= 0 expected). From a state that no jerk-limited motion can
// stop without rolling back (v0 < a0^2 / (2 jerk_max), a0 < 0) the car stands still
// (v = a = 0) at the step where v would turn negative: the brakes hold it.
std::vector<TrajectoryPoint> braking_profile(const MotionState& start, const SpeedLimits& limits,
                                             double dt_s, int num_points);

// Whether some jerk-limited motion from `start` keeps v >= 0 at every grid point: with
// a0 < 0 the braking must be released at jerk_max, and the speed lost meanwhile must not
// exceed v0. When it does, no plan within the limits exists (v >= 0 is a hard bound).
bool can_release_brake_in_time(const MotionState& start, const SpeedLimits& limits, double dt_s);

// One constant-jerk step of the paper's continuity equations.
MotionState step_constant_jerk(const MotionState& state, double jerk, double dt_s);

}  // namespace inlane
