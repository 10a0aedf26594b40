#pragma once
// The previous plan's jerk commands, shifted by the elapsed time and replayed from the
// car's current state: the answer of an online replan that ran out of time, when it
// still keeps every limit (the planner checks; continuity and the jerk bounds hold by
// construction).
#include <vector>

#include "planner/speed/braking_profile.hpp"
#include "planner/speed/plan_result.hpp"
#include "planner/speed/speed_limits.hpp"

namespace inlane {

// num_points grid points t_i = i dt_s from `start`. Interval i uses the previous plan's
// jerk at elapsed_s + i dt_s; beyond its end the car brakes towards -tail_decel_mps2
// within the jerk bounds (the end envelope falls ahead of a bend: holding the speed
// there would soon break it).
std::vector<TrajectoryPoint> replay_previous_plan(const std::vector<TrajectoryPoint>& previous, double elapsed_s,
                                                  const MotionState& start, const SpeedLimits& limits,
                                                  double dt_s, int num_points, double tail_decel_mps2 = 0.0);

}  // namespace inlane
