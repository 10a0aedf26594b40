#pragma once
// The randomised batch's and the Phase II fuzz target's verdict on one plan: every limit
// of the input measured on the trajectory, at the grid points (the planner's contract:
// |v^2 kappa| <= ac_max, v in [0, v_max], a, jerk, s_min <= s <= s_max, s <= stop_s, the
// start state, the constant-jerk continuity) and between them (v and a_c of the
// constant-jerk motion, reported apart), against what the plan says about itself:
// Optimal / Feasible promise every limit within kLimitTolerance; LeastViolation and
// Fallback (braking) are flagged and must report their violation.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "planner/speed/braking_profile.hpp"
#include "planner/speed/speed_envelope.hpp"
#include "planner/speed/speed_planner.hpp"

namespace inlane::reliability {

constexpr double kLimitTolerance = 1e-6;
constexpr double kContinuityTolerance = 1e-3;

struct PlanCheck {
  bool finite = true;            // no NaN or inf in the trajectory or the plan's figures
  bool sized = true;             // one point per grid point, at t_i = i dt
  double grid_violation = 0.0;   // the largest violation of a limit at a grid point
  std::string grid_worst;        // which limit, where
  std::string grid_worst_limit;  // which limit alone ("a_c", "jerk", ...)
  double continuity = 0.0;       // |next grid state - constant-jerk step|: the solver's equality tolerance
  double between_violation = 0.0;  // v < 0, v > v_max or |a_c| > ac_max inside an interval after the first
  double first_interval_violation = 0.0;  // the same inside the first (it inherits the start's excess)
  bool flagged = false;          // LeastViolation or Fallback
  double reported_violation = 0.0;

  // An Optimal / Feasible plan that breaks a limit after its start point.
  bool unflagged_violation() const { return !flagged && grid_violation > kLimitTolerance && !only_at_start(); }
  // The plan's only violation is at the start point, given by the start state (v0^2
  // kappa(s0) > a_c,max, or s0 beyond s_max(0)): no plan can undo it, but the planner
  // plans on as Optimal without flagging it (issue 15's notes in the README).
  bool only_at_start() const { return grid_worst.find(" point 0") != std::string::npos && later_violation <= kLimitTolerance; }
  double later_violation = 0.0;  // the largest violation at grid points 1..n-1
  // Continuity is the dynamics, not a limit: solvers meet it to their tolerance (1e-5 seen).
  bool ok() const { return finite && sized && !unflagged_violation() && (flagged || continuity <= kContinuityTolerance); }
  std::string describe() const {
    return std::string(finite ? "" : "non-finite; ") + (sized ? "" : "wrong size; ") + "grid violation " +
           std::to_string(grid_violation) + " (" + grid_worst + "), continuity " + std::to_string(continuity) +
           ", between " + std::to_string(between_violation) +
           (flagged ? ", flagged, reported " + std::to_string(reported_violation) : ", not flagged");
  }
};

namespace detail {
inline void worse(PlanCheck& c, double amount, const char* what, int i) {
  if (std::isnan(amount)) c.finite = false;
  if (i > 0) c.later_violation = std::max(c.later_violation, amount);
  if (amount > c.grid_violation) {
    c.grid_violation = amount;
    c.grid_worst = std::string(what) + " at point " + std::to_string(i);
    c.grid_worst_limit = what;
  }
}
}  // namespace detail

inline PlanCheck check_plan(const SpeedPlannerInput& in, const PlanResult& plan, const CurvatureFunction& curvature,
                            int substeps = 8) {
  PlanCheck c;
  c.flagged = plan.status == PlanStatus::LeastViolation || plan.status == PlanStatus::Fallback;
  c.reported_violation = plan.max_violation;
  const auto& traj = plan.trajectory;
  const int n = in.num_points();
  c.sized = static_cast<int>(traj.size()) == n;
  c.finite = std::isfinite(plan.max_violation) && std::isfinite(plan.objective);
  const SpeedLimits& lim = in.limits;
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(traj.size()); ++i) {
    const TrajectoryPoint& p = traj[i];
    if (!std::isfinite(p.t) + !std::isfinite(p.s) + !std::isfinite(p.v) + !std::isfinite(p.a) + !std::isfinite(p.jerk)) {
      c.finite = false;
      continue;
    }
    if (std::abs(p.t - i * in.dt_s) > 1e-9 * (1.0 + p.t)) c.sized = false;
    using detail::worse;
    worse(c, -p.v, "v < 0", i);
    worse(c, p.v - lim.v_max_mps, "v > v_max", i);
    worse(c, std::max(lim.a_min_mps2 - p.a, p.a - lim.a_max_mps2), "a", i);
    if (i + 1 < static_cast<int>(traj.size()))
      worse(c, std::max(lim.jerk_min_mps3 - p.jerk, p.jerk - lim.jerk_max_mps3), "jerk", i);
    worse(c, std::abs(p.v * p.v * curvature(p.s).kappa) - lim.ac_max_mps2, "a_c", i);
    const double lo = in.s_min.empty() ? -inf : in.s_min[i], hi = in.s_max.empty() ? inf : in.s_max[i];
    worse(c, std::max(lo - p.s, p.s - hi), "path-time bound", i);
    if (in.task == SpeedTask::Stop) worse(c, p.s - in.stop_s, "stop line", i);
    if (i == 0)
      worse(c, std::max({std::abs(p.s - in.start.s), std::abs(p.v - in.start.v), std::abs(p.a - in.start.a)}), "start", i);
    if (i + 1 < static_cast<int>(traj.size())) {
      const double dt = traj[i + 1].t - p.t;
      const MotionState end = step_constant_jerk({p.s, p.v, p.a}, p.jerk, dt);
      const TrajectoryPoint& q = traj[i + 1];
      const double gap = std::max({std::abs(end.s - q.s), std::abs(end.v - q.v), std::abs(end.a - q.a)});
      if (std::isnan(gap)) c.finite = false;
      c.continuity = std::max(c.continuity, gap);
      for (int k = 1; k < substeps; ++k) {
        const MotionState x = step_constant_jerk({p.s, p.v, p.a}, p.jerk, dt * k / substeps);
        double& into = i == 0 ? c.first_interval_violation : c.between_violation;
        into = std::max({into, -x.v, x.v - lim.v_max_mps, std::abs(x.v * x.v * curvature(x.s).kappa) - lim.ac_max_mps2});
      }
    }
  }
  return c;
}

}  // namespace inlane::reliability
