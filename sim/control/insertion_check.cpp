#include "sim/control/insertion_check.hpp"

#include <algorithm>
#include <cmath>

namespace inlane::sim {

double lateral_excess_when_braking(const MotionState& start, const SpeedLimits& limits,
                                   const CurvatureFunction& curvature, double horizon_s, double dt_s) {
  const int points = static_cast<int>(std::ceil(horizon_s / dt_s)) + 1;
  double excess = -limits.ac_max_mps2;
  for (const TrajectoryPoint& p : braking_profile(start, limits, dt_s, points))
    excess = std::max(excess, p.v * p.v * std::abs(curvature(p.s).kappa) - limits.ac_max_mps2);
  return excess;
}

}  // namespace inlane::sim
