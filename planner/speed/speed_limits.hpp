#pragma once
// Phase II's dynamic limits (the paper's table) and the road's speed-limit zones.
#include <string>
#include <vector>

namespace inlane {

// The largest magnitude validate_limits (and SpeedPlanner::validate_input, for the start,
// v_ref, stop_s and the weights) accepts: far beyond any road, far below overflow.
constexpr double kMaxLimitMagnitude = 1e9;

struct SpeedLimits {
  double v_max_mps = 30.0;       // v in [0, v_max]
  double a_min_mps2 = -4.0;      // braking limit (negative)
  double a_max_mps2 = 2.0;
  double jerk_min_mps3 = -4.0;
  double jerk_max_mps3 = 4.0;
  double ac_max_mps2 = 2.0;      // |v^2 kappa| <= ac_max
};

// A stretch [s_begin_m, s_end_m) of the guide line with its own speed limit.
struct SpeedLimitZone {
  double s_begin_m = 0.0;
  double s_end_m = 0.0;
  double v_max_mps = 0.0;
};

// Empty when usable; otherwise one line naming the field ("limits.a_min_mps2 ...").
std::string validate_limits(const SpeedLimits& limits);
std::string validate_zones(const std::vector<SpeedLimitZone>& zones);

}  // namespace inlane
