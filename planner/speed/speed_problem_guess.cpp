#include "planner/speed/speed_problem_guess.hpp"

#include <algorithm>
#include <cmath>

#include "planner/solvers/nlp.hpp"

namespace inlane {

std::vector<TrajectoryPoint> envelope_following_guess(const GuessInput& in) {
  const SpeedLimits& lim = in.limits;
  const double dt = in.dt_s;
  // Time to swing from full throttle to full braking: look that far ahead.
  const double look_s = (lim.a_max_mps2 - lim.a_min_mps2) / lim.jerk_max_mps3;
  const double tracking_s = in.tracking_s;  // time constant of the speed tracking
  std::vector<TrajectoryPoint> out;
  MotionState x{in.start.s, std::max(0.0, in.start.v), std::clamp(in.start.a, lim.a_min_mps2, lim.a_max_mps2)};
  out.push_back({0.0, x.s, x.v, x.a, 0.0});
  for (int i = 1; i < in.num_points; ++i) {
    double target = std::min(in.v_ref_mps, lim.v_max_mps);
    if (in.envelope) {
      // A little under the envelope: the tracking lags, and the guess should be feasible.
      target = std::min(target, in.envelope_fraction * std::min(in.envelope->speed(x.s + x.v * look_s),
                                                               in.envelope->speed(x.s)));
    }
    if (!in.s_max.empty() && in.s_max[i] < kNlpInfinity) {
      const bool next_finite = i + 1 < in.num_points && in.s_max[i + 1] < kNlpInfinity;
      const double v_obstacle = next_finite ? std::max(0.0, (in.s_max[i + 1] - in.s_max[i]) / dt) : 0.0;
      const double gap = in.s_max[i] - x.s - x.v * 0.5 * look_s;
      target = std::min(target, std::sqrt(std::max(0.0, v_obstacle * v_obstacle + 2.0 * in.follow_decel_mps2 * gap)));
    }
    // Track the target; damp with the current acceleration so the jerk limit cannot
    // make it overshoot.
    double a_wanted = (target - x.v) / tracking_s - 0.5 * x.a;
    a_wanted = std::clamp(a_wanted, lim.a_min_mps2, lim.a_max_mps2);
    double a_next = std::clamp(a_wanted, x.a + lim.jerk_min_mps3 * dt, x.a + lim.jerk_max_mps3 * dt);
    // Never roll backwards: at most the braking that lands exactly on v = 0.
    a_next = std::max(a_next, -2.0 * x.v / dt - x.a);
    a_next = std::clamp(a_next, lim.a_min_mps2, lim.a_max_mps2);
    const double jerk = (a_next - x.a) / dt;
    out.back().jerk = jerk;
    x = step_constant_jerk(x, jerk, dt);
    x.v = std::max(0.0, x.v);
    out.push_back({i * dt, x.s, x.v, x.a, 0.0});
  }
  return out;
}

std::vector<double> states_of(const std::vector<TrajectoryPoint>& trajectory) {
  const size_t n = trajectory.size();
  std::vector<double> x(3 * n);
  for (size_t i = 0; i < n; ++i) {
    x[i] = trajectory[i].s;
    x[n + i] = trajectory[i].v;
    x[2 * n + i] = trajectory[i].a;
  }
  return x;
}

}  // namespace inlane
