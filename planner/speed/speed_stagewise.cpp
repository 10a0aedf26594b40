#include "planner/speed/speed_stagewise.hpp"

#include <algorithm>

namespace inlane {

std::vector<int> speed_variable_stages(const SpeedProblem& problem) {
  const SpeedLayout& L = problem.layout();
  std::vector<int> stage(problem.num_variables(), 0);
  for (int i = 0; i < L.n; ++i) stage[L.s(i)] = stage[L.v(i)] = stage[L.a(i)] = i;
  const SparsityPattern& jac = problem.jacobian_pattern();
  std::vector<int> row_stage(problem.num_constraints(), 0);
  for (int k = 0; k < jac.nonzeros(); ++k)
    if (jac.cols[k] < L.state_count()) row_stage[jac.rows[k]] = std::max(row_stage[jac.rows[k]], stage[jac.cols[k]]);
  for (int k = 0; k < jac.nonzeros(); ++k)
    if (jac.cols[k] >= L.state_count()) stage[jac.cols[k]] = std::max(stage[jac.cols[k]], row_stage[jac.rows[k]]);
  return stage;
}

SolveResult solve_stagewise(const SpeedProblem& problem, const StagewiseSettings& settings,
                            const SolveResult* warm_start) {
  StagewiseSolver solver(problem, speed_variable_stages(problem), settings);
  return solver.solve(warm_start);
}

}  // namespace inlane
