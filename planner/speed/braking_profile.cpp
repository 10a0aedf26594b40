#include "planner/speed/braking_profile.hpp"

#include <algorithm>
#include <cmath>

namespace inlane {
namespace {

// Speed lost while a ramps linearly from a (< 0) to 0 in whole grid steps at no more
// than jerk_max: the trapezoid rule is exact for a linear a.
double ramp_speed_loss(double a, double jerk_max, double dt) {
  if (a >= 0.0) return 0.0;
  const double steps = std::ceil(-a / (jerk_max * dt) - 1e-9);
  return -a * steps * dt / 2.0;
}

}  // namespace

MotionState step_constant_jerk(const MotionState& x, double jerk, double dt) {
  MotionState next;
  next.a = x.a + jerk * dt;
  next.v = x.v + x.a * dt + 0.5 * jerk * dt * dt;
  next.s = x.s + x.v * dt + 0.5 * x.a * dt * dt + jerk * dt * dt * dt / 6.0;
  return next;
}

bool can_release_brake_in_time(const MotionState& start, const SpeedLimits& limits, double dt) {
  constexpr double kSpeedTolerance = 1e-6;  // what Ipopt's bound handling absorbs anyway
  double v = start.v, a = start.a;
  // Releasing at full jerk keeps the most speed at every grid point; a grows by at
  // least jerk_max dt per step, so this ends after about -a0 / (jerk_max dt) steps.
  while (a < 0.0 && limits.jerk_max_mps3 > 0.0 && dt > 0.0) {
    const double a_next = std::min(limits.a_max_mps2, a + limits.jerk_max_mps3 * dt);
    v += 0.5 * (a + a_next) * dt;
    a = a_next;
    if (v < -kSpeedTolerance) return false;
  }
  return true;
}

std::vector<TrajectoryPoint> braking_profile(const MotionState& start, const SpeedLimits& limits,
                                             double dt, int num_points) {
  std::vector<TrajectoryPoint> out;
  if (num_points <= 0) return out;
  const double tiny = 1e-12;
  MotionState x{start.s, std::max(0.0, start.v), std::clamp(start.a, limits.a_min_mps2, limits.a_max_mps2)};
  std::vector<double> ramp;  // accelerations still to come in the terminal ramp
  out.push_back({0.0, x.s, x.v, x.a, 0.0});
  for (int i = 1; i < num_points; ++i) {
    double a_next = 0.0;
    const bool at_rest = x.v <= tiny && std::abs(x.a) <= tiny;
    if (at_rest) {
      x.v = 0.0;
      x.a = 0.0;
      a_next = 0.0;
    } else if (!ramp.empty()) {
      a_next = ramp.front();
      ramp.erase(ramp.begin());
    } else {
      const double a_lo = std::max(limits.a_min_mps2, x.a + limits.jerk_min_mps3 * dt);
      const double a_hi = std::min(limits.a_max_mps2, x.a + limits.jerk_max_mps3 * dt);
      const double v_brake = x.v + 0.5 * (x.a + a_lo) * dt;
      if (a_lo > 0.0 || v_brake >= ramp_speed_loss(a_lo, limits.jerk_max_mps3, dt)) {
        a_next = a_lo;  // keep building up braking
      } else {
        // Terminal ramp: a goes linearly from a_k to 0 in k steps and v lands on 0:
        // v + (a + a_k) dt/2 + a_k k dt/2 = 0.
        bool found = false;
        const double momentum = x.v + 0.5 * x.a * dt;
        for (int k = 1; k <= 100000 && momentum > 0.0; ++k) {
          const double a_k = -2.0 * momentum / ((k + 1) * dt);
          if (a_k < a_lo - tiny) continue;
          if (a_k > a_hi + tiny) break;
          if (-a_k > k * limits.jerk_max_mps3 * dt + tiny) continue;
          a_next = a_k;
          for (int m = 1; m <= k; ++m) ramp.push_back(a_k * (1.0 - static_cast<double>(m) / k));
          found = true;
          break;
        }
        if (!found) a_next = std::min(0.0, a_hi);  // a state that cannot stop exactly
      }
    }
    const double jerk = (a_next - x.a) / dt;
    out.back().jerk = jerk;
    x = step_constant_jerk(x, jerk, dt);
    x.a = a_next;
    if (x.v < 0.0) {  // only from states that could not stop exactly (v0 ~ 0, a0 < 0)
      x.v = 0.0;
      x.a = 0.0;
      ramp.clear();
    }
    if (ramp.empty() && std::abs(x.v) < 1e-9 && std::abs(x.a) < 1e-9) x.v = x.a = 0.0;
    out.push_back({i * dt, x.s, x.v, x.a, 0.0});
  }
  return out;
}

}  // namespace inlane
