#pragma once
// Checks shared by the Phase II tests: a plan against every bound, at the grid points and
// between them (the constant-jerk motion sampled finely inside each interval).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "planner/speed/braking_profile.hpp"
#include "planner/speed/plan_result.hpp"
#include "planner/speed/speed_envelope.hpp"
#include "planner/speed/speed_limits.hpp"

namespace inlane::testing {

struct PlanWorst {
  double v_below_zero = 0.0;     // max(0, -v)
  double v_above_max = 0.0;      // max(0, v - v_max)
  double a_outside = 0.0;        // beyond [a_min, a_max]
  double jerk_outside = 0.0;     // beyond [jerk_min, jerk_max]
  double ac_excess = 0.0;        // max(0, |v^2 kappa| - ac_max)
  double continuity = 0.0;       // |grid state - constant-jerk step from the previous|
  double s_backwards = 0.0;      // max(0, s(t) - s(t + dt/k)) inside intervals
  double max_abs_ac = 0.0;
  std::string describe() const {
    std::ostringstream out;
    out << "v<0 " << v_below_zero << ", v>vmax " << v_above_max << ", a " << a_outside << ", jerk " << jerk_outside
        << ", ac excess " << ac_excess << ", continuity " << continuity << ", s backwards " << s_backwards;
    return out.str();
  }
};

// substeps samples per interval (the grid points included).
inline PlanWorst check_plan(const std::vector<TrajectoryPoint>& traj, const SpeedLimits& lim,
                            const CurvatureFunction& curvature, int substeps = 20) {
  PlanWorst w;
  const auto look = [&](const MotionState& x) {
    w.v_below_zero = std::max(w.v_below_zero, -x.v);
    w.v_above_max = std::max(w.v_above_max, x.v - lim.v_max_mps);
    w.a_outside = std::max({w.a_outside, lim.a_min_mps2 - x.a, x.a - lim.a_max_mps2});
    const double ac = std::abs(x.v * x.v * curvature(x.s).kappa);
    w.max_abs_ac = std::max(w.max_abs_ac, ac);
    w.ac_excess = std::max(w.ac_excess, ac - lim.ac_max_mps2);
  };
  for (size_t i = 0; i + 1 < traj.size(); ++i) {
    const TrajectoryPoint& p = traj[i];
    const double dt = traj[i + 1].t - p.t;
    w.jerk_outside = std::max({w.jerk_outside, lim.jerk_min_mps3 - p.jerk, p.jerk - lim.jerk_max_mps3});
    double s_prev = p.s;
    for (int k = 0; k <= substeps; ++k) {
      const MotionState x = step_constant_jerk({p.s, p.v, p.a}, p.jerk, dt * k / substeps);
      look(x);
      w.s_backwards = std::max(w.s_backwards, s_prev - x.s);
      s_prev = x.s;
    }
    const MotionState end = step_constant_jerk({p.s, p.v, p.a}, p.jerk, dt);
    const TrajectoryPoint& q = traj[i + 1];
    w.continuity = std::max({w.continuity, std::abs(end.s - q.s), std::abs(end.v - q.v), std::abs(end.a - q.a)});
  }
  if (!traj.empty()) look({traj.back().s, traj.back().v, traj.back().a});
  return w;
}

// Largest s(t) - s_max(t) (s_max linear between grid points) over the fine samples.
inline double worst_gap_excess(const std::vector<TrajectoryPoint>& traj, const std::vector<double>& s_max,
                               int substeps = 20) {
  double worst = -1e300;
  for (size_t i = 0; i + 1 < traj.size(); ++i) {
    const TrajectoryPoint& p = traj[i];
    const double dt = traj[i + 1].t - p.t;
    if (s_max[i] > 1e19 || s_max[i + 1] > 1e19) continue;
    for (int k = 0; k <= substeps; ++k) {
      const double f = static_cast<double>(k) / substeps;
      const MotionState x = step_constant_jerk({p.s, p.v, p.a}, p.jerk, dt * f);
      worst = std::max(worst, x.s - (s_max[i] + f * (s_max[i + 1] - s_max[i])));
    }
  }
  return worst;
}

}  // namespace inlane::testing
