#include "planner/speed/speed_limits.hpp"

#include <cmath>
#include <sstream>

namespace inlane {
namespace {

bool finite(double x) { return std::isfinite(x); }

}  // namespace

std::string validate_limits(const SpeedLimits& l) {
  std::ostringstream out;
  // Magnitudes beyond kMaxLimitMagnitude overflow Phase II's squares (v^2 kappa, weights x (v - v_ref)^2).
  const bool huge = std::abs(l.v_max_mps) > kMaxLimitMagnitude || std::abs(l.a_min_mps2) > kMaxLimitMagnitude ||
                    std::abs(l.a_max_mps2) > kMaxLimitMagnitude || std::abs(l.jerk_min_mps3) > kMaxLimitMagnitude ||
                    std::abs(l.jerk_max_mps3) > kMaxLimitMagnitude || std::abs(l.ac_max_mps2) > kMaxLimitMagnitude;
  if (huge) out << "limits: every limit must be at most " << kMaxLimitMagnitude << " in magnitude";
  else if (!finite(l.v_max_mps) || l.v_max_mps <= 0.0) out << "limits.v_max_mps must be finite and > 0, got " << l.v_max_mps;
  else if (!finite(l.a_min_mps2) || l.a_min_mps2 >= 0.0) out << "limits.a_min_mps2 must be finite and < 0, got " << l.a_min_mps2;
  else if (!finite(l.a_max_mps2) || l.a_max_mps2 <= 0.0) out << "limits.a_max_mps2 must be finite and > 0, got " << l.a_max_mps2;
  else if (!finite(l.jerk_min_mps3) || l.jerk_min_mps3 >= 0.0) out << "limits.jerk_min_mps3 must be finite and < 0, got " << l.jerk_min_mps3;
  else if (!finite(l.jerk_max_mps3) || l.jerk_max_mps3 <= 0.0) out << "limits.jerk_max_mps3 must be finite and > 0, got " << l.jerk_max_mps3;
  else if (!finite(l.ac_max_mps2) || l.ac_max_mps2 <= 0.0) out << "limits.ac_max_mps2 must be finite and > 0, got " << l.ac_max_mps2;
  return out.str();
}

std::string validate_zones(const std::vector<SpeedLimitZone>& zones) {
  std::ostringstream out;
  for (size_t k = 0; k < zones.size(); ++k) {
    const SpeedLimitZone& z = zones[k];
    if (!finite(z.s_begin_m) || !finite(z.s_end_m) || z.s_end_m <= z.s_begin_m) {
      out << "speed_limit_zones[" << k << "] needs finite s_begin_m < s_end_m, got [" << z.s_begin_m << ", " << z.s_end_m << ")";
      break;
    }
    if (!finite(z.v_max_mps) || z.v_max_mps <= 0.0) {
      out << "speed_limit_zones[" << k << "].v_max_mps must be finite and > 0, got " << z.v_max_mps;
      break;
    }
  }
  return out.str();
}

}  // namespace inlane
