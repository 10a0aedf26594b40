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

// The terminal ramp's search below tries k = 1, 2, ... and takes the first k whose a_k
// is within [a_lo, a_hi] and reachable at jerk_max (-a_k <= k jerk_max dt). a_k rises
// with k and both tests only get easier, so every k below the first that passes the
// lower bound and the jerk test is skipped anyway (or, past a_hi, ends the search as
// it would there): start at a lower bound of that k, a little early for rounding. The
// same k as from 1, without 10^5 tries per grid point when a_lo or jerk_max dt is tiny
// (fuzz_phase_two: jerk_max 1e-310 cost 0.5 s of CPU per plan, 17 s under load).
int first_ramp_candidate(double momentum, double a_lo, double jerk_max, double dt, double tiny, int k_max) {
  const double slack = 1.0 - 1e-6;
  // a_k >= a_lo - tiny needs k + 1 >= 2 momentum / ((tiny - a_lo) dt).
  const double k_bound = 2.0 * momentum / ((tiny - a_lo) * dt) * slack - 2.0;
  // -a_k <= k jerk_max dt + tiny needs (k + 1)^2 jerk_max dt + (k + 1) tiny >= 2 momentum / dt;
  // q is the positive root, in the form that does not cancel when jerk_max is tiny.
  const double q = 4.0 * momentum / dt / (tiny + std::sqrt(tiny * tiny + 8.0 * momentum * jerk_max));
  const double k_jerk = q * slack - 2.0;
  const double k = std::max(k_bound, k_jerk);
  if (!(k < k_max)) return k_max + 1;  // NaN too: nothing to find
  return std::max(1, static_cast<int>(k));
}

// Whether v stays >= -tolerance while a rises from a0 < 0 at jerk_max, in continuous
// time: v is lowest at t = -a0 / jerk_max, v0 - a0^2 / (2 jerk_max). The grid points'
// lowest v is up to jerk_max dt^2 / 8 above it (conservative), which is less than
// |a0| dt / (8 10^6) where this is used (more than 10^6 steps of release): under the
// tolerance for |a0| dt < 8 m/s.
bool releases_in_closed_form(double v0, double a0, double jerk_max, double tolerance) {
  return v0 - a0 * a0 / (2.0 * jerk_max) >= -tolerance;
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
  // Beyond 10^6 of them (a tiny jerk_max: 1e-310 passes validate_limits) the same test
  // in closed form; stepping would take hours (a + jerk_max dt may not even change a).
  constexpr double kMaxSteps = 1e6;
  if (a < 0.0 && limits.jerk_max_mps3 > 0.0 && dt > 0.0 && !(-a / (limits.jerk_max_mps3 * dt) <= kMaxSteps))
    return releases_in_closed_form(v, a, limits.jerk_max_mps3, kSpeedTolerance);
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
        constexpr int kMaxRamp = 100000;
        const int k_first =
            momentum > 0.0 ? first_ramp_candidate(momentum, a_lo, limits.jerk_max_mps3, dt, tiny, kMaxRamp) : kMaxRamp + 1;
        for (int k = k_first; k <= kMaxRamp; ++k) {
          const double a_k = -2.0 * momentum / ((k + 1) * dt);
          if (a_k < a_lo - tiny) continue;
          if (a_k > a_hi + tiny) break;
          if (-a_k > k * limits.jerk_max_mps3 * dt + tiny) continue;
          a_next = a_k;
          // Only the steps left on the grid are ever taken from the ramp.
          const int taken = std::min(k, num_points - 1 - i);
          for (int m = 1; m <= taken; ++m) ramp.push_back(a_k * (1.0 - static_cast<double>(m) / k));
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
