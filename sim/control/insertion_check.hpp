#pragma once
// Whether a vehicle can still keep the lateral limit: SUMO inserts vehicles at full speed
// (departSpeed="max"), in a bend or just before one, where even the hardest jerk-limited
// braking cannot bring v^2 kappa under a_c,max in time. Such a vehicle's excess is SUMO's
// insertion, not its driver's; the metrics judge it from the first step the limit can be
// kept (RunSummary::inserted_over_limit_s).
#include "planner/speed/braking_profile.hpp"
#include "planner/speed/speed_envelope.hpp"

namespace inlane::sim {

// max over the braking profile from `start` (horizon_s on a dt_s grid) of
// v^2 |kappa(s)| - limits.ac_max_mps2; <= 0 when braking keeps the limit.
double lateral_excess_when_braking(const MotionState& start, const SpeedLimits& limits,
                                   const CurvatureFunction& curvature, double horizon_s, double dt_s);

}  // namespace inlane::sim
