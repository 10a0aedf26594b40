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

namespace {

bool out_of_budget(const SolveResult& r) {
  return r.status == "Maximum_WallTime_Exceeded" || r.status == "Maximum_Iterations_Exceeded";
}

}  // namespace

StagewiseSolver& StagewiseSlot::for_problem(const SpeedProblem& problem, const StagewiseSettings& settings) {
  if (!solver_ || !solver_->reuse(problem, settings))
    solver_ = std::make_unique<StagewiseSolver>(problem, speed_variable_stages(problem), settings);
  return *solver_;
}

SolveResult solve_stagewise(const SpeedProblem& problem, const StagewiseSettings& settings,
                            const SolveResult* warm_start, StagewiseSlot* slot) {
  StagewiseSlot local;
  if (!slot) slot = &local;
  SolveResult r = slot->for_problem(problem, settings).solve(warm_start);
  if (!warm_start || r.success || out_of_budget(r)) return r;
  // A warm start whose line search failed (hard replans from a shifted plan far from
  // feasible: osm-town sport, 20 of 4500 replans) gets one cold start from the same
  // states with the cold barrier and push, in what is left of the budget; Ipopt
  // behind it takes over only when that fails too.
  StagewiseSettings cold = settings;
  const StagewiseSettings defaults;
  cold.mu_init = defaults.mu_init;
  cold.bound_push = defaults.bound_push;
  cold.max_iterations = settings.max_iterations - r.iterations;
  if (settings.max_wall_ms > 0.0) cold.max_wall_ms = settings.max_wall_ms - r.solve_ms;
  if (cold.max_iterations <= 0 || (settings.max_wall_ms > 0.0 && cold.max_wall_ms <= 0.0)) return r;
  SolveResult second = slot->for_problem(problem, cold).solve();
  second.iterations += r.iterations;
  second.solve_ms += r.solve_ms;
  return second;
}

}  // namespace inlane
