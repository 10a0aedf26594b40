#include "planner/speed/speed_plan_violation.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace inlane {
namespace {

// std::max passes NaN over: a NaN state would read as no violation.
double far_if_nan(double v) { return std::isnan(v) ? std::numeric_limits<double>::infinity() : v; }

void worse(double& into, double amount) { into = std::max(into, far_if_nan(amount)); }

// Beyond s_min(i) / s_max(i) as given: the problem's bounds meet in the middle where
// they cross (a stop line before a pass-ahead bound), which would halve the figure.
double path_time_excess(const SpeedProblemDefinition& def, int i, double s) {
  double excess = 0.0;
  if (!def.s_min.empty() && def.s_min[i] > -kNlpInfinity) worse(excess, def.s_min[i] - s);
  if (!def.s_max.empty() && def.s_max[i] < kNlpInfinity) worse(excess, s - def.s_max[i]);
  return excess;
}

}  // namespace

PlanViolation plan_violation(const SpeedProblem& problem, const std::vector<double>& states) {
  const SpeedProblemDefinition& def = problem.definition();
  const SpeedLayout& L = problem.layout();
  if (def.soft) throw std::invalid_argument("plan_violation: needs the hard problem of the real limits");
  if (static_cast<int>(states.size()) != L.state_count() || problem.num_variables() != L.state_count())
    throw std::invalid_argument("plan_violation: states do not match the problem's grid");
  PlanViolation out;

  // Variable bounds: v and a; s by path_time_excess. Fixed values (lo == hi) are equalities.
  const int nv = problem.num_variables();
  std::vector<double> lo(nv), hi(nv);
  problem.variable_bounds(lo.data(), hi.data());
  for (int i = 1; i < L.n; ++i) {
    worse(out.limits, path_time_excess(def, i, states[L.s(i)]));
    for (int k : {L.v(i), L.a(i)}) {
      const double excess = std::max(lo[k] - states[k], states[k] - hi[k]);
      worse(lo[k] == hi[k] ? out.equalities : out.limits, excess);
    }
  }

  // The start point: its values are fixed to the start state (an equality), and its own
  // excess over the limits is the start's.
  const double s0 = states[L.s(0)], v0 = states[L.v(0)], a0 = states[L.a(0)];
  worse(out.equalities, std::max({std::abs(s0 - def.start.s), std::abs(v0 - def.start.v), std::abs(a0 - def.start.a)}));
  worse(out.start, path_time_excess(def, 0, s0));
  worse(out.start, v0 - def.limits.v_max_mps);
  worse(out.start, std::abs(v0 * v0 * def.curvature(s0).kappa) - def.limits.ac_max_mps2);

  // Constraint rows: continuity and any row with equal bounds are equalities.
  const int m = problem.num_constraints();
  std::vector<double> g(m), g_lo(m), g_hi(m);
  problem.constraints(states.data(), g.data());
  problem.constraint_bounds(g_lo.data(), g_hi.data());
  const auto& sets = problem.constraint_sets();
  for (size_t k = 0; k < sets.size(); ++k) {
    const bool continuity = sets[k]->role() == SpeedConstraintSet::Role::Continuity;
    const int begin = problem.set_row_offsets()[k];
    for (int j = begin; j < begin + sets[k]->rows(); ++j) {
      const double excess = std::max(g_lo[j] - g[j], g[j] - g_hi[j]);
      worse(continuity || g_lo[j] == g_hi[j] ? out.equalities : out.limits, excess);
    }
  }
  return out;
}

}  // namespace inlane
