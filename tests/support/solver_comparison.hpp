#pragma once
// The stagewise interior-point solver against Ipopt on one SpeedProblem: objectives,
// violations, and the active set at the centripetal rows.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "planner/solvers/ipopt_solver.hpp"
#include "planner/speed/speed_stagewise.hpp"

namespace inlane::test_problems {

inline IpoptSettings reference_ipopt() {
  IpoptSettings s;
  s.tolerance = 1e-10;
  s.max_iterations = 3000;
  s.max_cpu_s = 30.0;
  s.numeric_options = {{"constr_viol_tol", 1e-9}, {"bound_relax_factor", 0.0}};
  return s;
}

// As the planner does (SpeedPlannerSettings::stagewise_soft): softened problems with
// the monotone barrier and the filter line search.
inline StagewiseSettings tight_stagewise(bool soft = false) {
  StagewiseSettings s;
  s.tolerance = 1e-9;
  s.max_iterations = 300;
  if (soft) s.filter = true, s.adaptive_mu = false;
  return s;
}

// A centripetal row counts as active within kActive of a bound, and as a disagreement
// only when the other solver's point is clearly off it (kInactive): degenerate rows
// (active with a zero multiplier) are not told apart.
constexpr double kActive = 1e-6, kInactive = 1e-3;

struct Comparison {
  SolveResult ipopt, stagewise;
  double objective_rel = 0.0;       // |f_sw - f_ipopt| / max(1, |f_ipopt|)
  int centripetal_mismatches = 0;   // rows active for one solver and clearly not for the other
  bool both_succeeded() const { return ipopt.success && stagewise.success; }
};

inline double gap_to_bound(double g, double lo, double hi) {
  double gap = kNlpInfinity;
  if (lo > -kNlpInfinity) gap = std::min(gap, g - lo);
  if (hi < kNlpInfinity) gap = std::min(gap, hi - g);
  return gap;
}

inline int centripetal_mismatches(const SpeedProblem& problem, const std::vector<double>& xa,
                                  const std::vector<double>& xb) {
  const int m = problem.num_constraints();
  std::vector<double> ga(m), gb(m), lo(m), hi(m);
  problem.constraints(xa.data(), ga.data());
  problem.constraints(xb.data(), gb.data());
  problem.constraint_bounds(lo.data(), hi.data());
  int mismatches = 0;
  for (size_t k = 0; k < problem.constraint_sets().size(); ++k) {
    if (std::strcmp(problem.constraint_sets()[k]->name(), "centripetal") != 0) continue;
    const int begin = problem.set_row_offsets()[k], rows = problem.constraint_sets()[k]->rows();
    for (int r = begin; r < begin + rows; ++r) {
      const double a = gap_to_bound(ga[r], lo[r], hi[r]), b = gap_to_bound(gb[r], lo[r], hi[r]);
      if ((a <= kActive && b > kInactive) || (b <= kActive && a > kInactive)) ++mismatches;
    }
  }
  return mismatches;
}

inline Comparison compare_solvers(const SpeedProblem& problem) {
  Comparison c;
  c.ipopt = solve_ipopt(problem, reference_ipopt());
  c.stagewise = solve_stagewise(problem, tight_stagewise(problem.definition().soft));
  c.objective_rel = std::abs(c.stagewise.objective - c.ipopt.objective) / std::max(1.0, std::abs(c.ipopt.objective));
  c.centripetal_mismatches = centripetal_mismatches(problem, c.ipopt.x, c.stagewise.x);
  return c;
}

}  // namespace inlane::test_problems
