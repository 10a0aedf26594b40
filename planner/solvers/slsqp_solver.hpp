#pragma once
// NLopt SLSQP adapter for any NlpProblem (fallback solver). SLSQP is dense: the sparse
// Jacobian is expanded, so give it problems with few variables (e.g. a condensed form).
#include "planner/solvers/nlp.hpp"
#include "planner/solvers/solve_result.hpp"

namespace inlane {

struct SlsqpSettings {
  int max_evaluations = 500;
  double relative_x_tolerance = 1e-8;
  double relative_f_tolerance = 1e-10;
  double constraint_tolerance = 1e-7;
  // CPU time of the solving thread, checked at every evaluation: the same cap whatever the
  // machine's load and the threads beside it (a fleet's results do not depend on them).
  double max_cpu_s = 2.0;
  double max_time_s = 0.0;  // wall clock (0: none), for a planner's replan budget
  // After NLopt returns, x counts as a solution when its violation is below this.
  double feasibility_tolerance = 1e-5;
};

SolveResult solve_slsqp(const NlpProblem& problem, const SlsqpSettings& settings);

}  // namespace inlane
