#include "planner/smoothing/smoother_solve.hpp"

#include <algorithm>
#include <cmath>

#include "planner/solvers/stagewise/stagewise_solver.hpp"

namespace inlane {

namespace {

bool finite_solution(const std::vector<double>& x) {
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return !x.empty();
}

}  // namespace

SolveOutcome solve_once(const std::vector<Point2>& knots, const SmootherSettings& settings,
                        const std::optional<SmootherStartPose>& start, SolverKind solver) {
  const SmootherProblem problem(knots, settings.max_deviation_m, settings.weights, start);
  SolveResult run;
  if (solver == SolverKind::Stagewise) {
    std::vector<int> stage(problem.num_variables());
    for (int v = 0; v < problem.num_variables(); ++v) stage[v] = v / SmootherLayout::kPerKnot;
    StagewiseSolver stagewise(problem, stage, settings.stagewise);
    run = stagewise.solve();
  } else {
    run = solver == SolverKind::Ipopt ? solve_ipopt(problem, settings.ipopt) : solve_slsqp(problem, settings.slsqp);
  }
  SolveOutcome outcome;
  outcome.solver = solver;
  outcome.status = run.status;
  outcome.iterations = run.iterations;
  outcome.solve_ms = run.solve_ms;
  outcome.windows = 1;
  outcome.finite = finite_solution(run.x) && static_cast<int>(run.x.size()) == problem.num_variables();
  std::vector<double> x = run.x;
  if (!outcome.finite) {
    // Nothing usable came back: keep the initial guess, flagged as not converged.
    x.assign(problem.num_variables(), 0.0);
    problem.initial_point(x.data());
  }
  outcome.success = outcome.finite && run.success;
  outcome.max_violation = outcome.finite ? run.max_violation : max_violation(problem, x);
  outcome.max_deviation_m = problem.max_deviation(x);
  outcome.objective = problem.objective(x.data());
  outcome.solution = problem.unpack(x);
  return outcome;
}

SolveOutcome solve_slsqp_windowed(const std::vector<Point2>& knots, const SmootherSettings& settings,
                                  const std::optional<SmootherStartPose>& start) {
  const int n = static_cast<int>(knots.size());
  const int window = std::max(3, settings.slsqp_window_knots);
  if (n <= window) return solve_once(knots, settings, start, SolverKind::Slsqp);
  const int overlap = std::clamp(settings.slsqp_window_overlap_knots, 1, window - 2);
  SolveOutcome joined;
  joined.solver = SolverKind::Slsqp;
  joined.success = true;
  joined.finite = true;
  std::optional<SmootherStartPose> pose = start;
  int first = 0;
  while (true) {
    const int end = std::min(n, first + window);
    const bool last = end == n;
    const std::vector<Point2> part(knots.begin() + first, knots.begin() + end);
    SolveOutcome piece = solve_once(part, settings, pose, SolverKind::Slsqp);
    joined.iterations += piece.iterations;
    joined.solve_ms += piece.solve_ms;
    joined.windows += 1;
    joined.max_violation = std::max(joined.max_violation, piece.max_violation);
    joined.max_deviation_m = std::max(joined.max_deviation_m, piece.max_deviation_m);
    joined.finite = joined.finite && piece.finite;
    if (!piece.success && joined.success) {
      joined.success = false;
      joined.status = piece.status + " in the window of knots " + std::to_string(first) + ".." + std::to_string(end - 1);
    }
    const int keep = last ? end - 1 : end - overlap;  // last knot index (global) taken from this window
    for (int i = first == 0 ? 0 : 1; i <= keep - first; ++i) joined.solution.knots.push_back(piece.solution.knots[i]);
    for (int i = 0; i < keep - first; ++i) joined.solution.segment_lengths.push_back(piece.solution.segment_lengths[i]);
    if (last) {
      if (joined.success) joined.status = piece.status;
      return joined;
    }
    const GuideKnot& joint = piece.solution.knots[keep - first];
    pose = SmootherStartPose{joint.x, joint.y, joint.theta, joint.kappa, joint.dkappa};
    first = keep;
  }
}


}  // namespace inlane
