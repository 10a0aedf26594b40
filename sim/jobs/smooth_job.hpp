#pragma once
// `inlane smooth` as one function: knots CSV -> (knot preparation) -> Phase I ->
// samples CSV (header exactly s,x,y,theta,kappa,dkappa; written to a temporary name and
// renamed) and a one-line JSON summary.
#include <optional>
#include <string>

#include "planner/smoothing/guide_line_smoother.hpp"

namespace inlane::sim {

struct SmoothJob {
  std::string knots_path;
  std::string out_path;
  double max_deviation_m = 0.1;
  std::optional<double> spacing_m;  // none: the CSV points are the knots
  double step_m = 0.5;
  SmootherSolver solver = SmootherSolver::Ipopt;
};

struct SmoothJobReport {
  SmoothResult result;
  int knots = 0;
  double max_abs_kappa = 0.0;
  std::string summary_json;  // one line: solver, status, iterations, solve_ms, knots, length, max_deviation, max_abs_kappa
};

// Throws std::runtime_error naming the file and the problem on bad input (unreadable or
// malformed CSV, too few distinct points, bad numbers). Solver trouble is not an error:
// the samples are written and result.status says what happened.
SmoothJobReport run_smooth_job(const SmoothJob& job);

}  // namespace inlane::sim
