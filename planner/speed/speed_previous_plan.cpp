#include "planner/speed/speed_previous_plan.hpp"

#include <algorithm>
#include <cmath>

namespace inlane {

std::vector<TrajectoryPoint> replay_previous_plan(const std::vector<TrajectoryPoint>& previous, double elapsed_s,
                                                  const MotionState& start, const SpeedLimits& limits,
                                                  double dt_s, int num_points, double tail_decel_mps2) {
  std::vector<TrajectoryPoint> out;
  if (num_points <= 0 || previous.empty() || !(dt_s > 0.0)) return out;
  const double previous_dt = previous.size() > 1 ? previous[1].t - previous[0].t : dt_s;
  MotionState x = start;
  for (int i = 0; i < num_points; ++i) {
    out.push_back({i * dt_s, x.s, x.v, x.a, 0.0});
    if (i + 1 == num_points) break;
    // The piece of the previous plan this interval starts in (last point: no piece).
    const int piece = static_cast<int>(std::floor((elapsed_s + i * dt_s) / previous_dt + 1e-9));
    double jerk = 0.0;
    if (piece + 1 < static_cast<int>(previous.size())) {
      jerk = std::clamp(previous[std::max(0, piece)].jerk, limits.jerk_min_mps3, limits.jerk_max_mps3);
    } else {
      // Tail: brake towards -tail_decel, but only as long as the braking can still be
      // released before v < 0; then release it (and stand still once at rest).
      const double a_lo = std::max(limits.a_min_mps2, x.a + limits.jerk_min_mps3 * dt_s);
      const double a_hi = std::min(limits.a_max_mps2, x.a + limits.jerk_max_mps3 * dt_s);
      double a_next = std::clamp(-tail_decel_mps2, a_lo, a_hi);
      if (!can_release_brake_in_time(step_constant_jerk(x, (a_next - x.a) / dt_s, dt_s), limits, dt_s))
        a_next = x.a < 0.0 ? std::min(0.0, a_hi) : std::clamp(0.0, a_lo, a_hi);
      jerk = (a_next - x.a) / dt_s;
    }
    out.back().jerk = jerk;
    x = step_constant_jerk(x, jerk, dt_s);
  }
  return out;
}

}  // namespace inlane
