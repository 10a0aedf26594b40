#include "planner/solvers/solve_result.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/solvers/nlp.hpp"

namespace inlane {

const char* to_string(SolverKind kind) {
  switch (kind) {
    case SolverKind::Ipopt: return "ipopt";
    case SolverKind::Slsqp: return "slsqp";
    case SolverKind::Stagewise: return "stagewise";
  }
  return "unknown";
}

double max_violation(const NlpProblem& problem, const std::vector<double>& x) {
  const int n = problem.num_variables();
  const int m = problem.num_constraints();
  std::vector<double> lo(n), hi(n), g(m), g_lo(m), g_hi(m);
  problem.variable_bounds(lo.data(), hi.data());
  double worst = 0.0;
  // std::max passes NaN over: a NaN iterate would read as violation 0, i.e. feasible.
  const auto nan_as_infinity = [](double v) { return std::isnan(v) ? std::numeric_limits<double>::infinity() : v; };
  for (int i = 0; i < n; ++i) worst = std::max({worst, nan_as_infinity(lo[i] - x[i]), nan_as_infinity(x[i] - hi[i])});
  if (m > 0) {
    problem.constraints(x.data(), g.data());
    problem.constraint_bounds(g_lo.data(), g_hi.data());
    for (int j = 0; j < m; ++j) worst = std::max({worst, nan_as_infinity(g_lo[j] - g[j]), nan_as_infinity(g[j] - g_hi[j])});
  }
  return worst;
}

}  // namespace inlane
