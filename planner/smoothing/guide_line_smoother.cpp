#include "planner/smoothing/guide_line_smoother.hpp"

#include "planner/smoothing/smoother_frame.hpp"
#include "planner/smoothing/smoother_solve.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace inlane {

namespace {

// Consecutive knots closer than this are one point (the knot preparation merges them).
constexpr double kMinKnotSpacingM = 1e-6;

}  // namespace

IpoptSettings SmootherSettings::default_ipopt() {
  IpoptSettings settings;
  settings.max_iterations = 200;
  settings.tolerance = 1e-6;
  settings.acceptable_tolerance = 1e-4;
  settings.max_cpu_s = 5.0;
  // Positions join to well below a millimetre.
  settings.numeric_options = {{"constr_viol_tol", 1e-8}};
  // A monotone barrier from a small mu (the initial guess is good): on 1 km of OSM lanes
  // (phase_one_bench's and six other routes of the town) 23 iterations on average (16 to
  // 35), where the adaptive barrier (LOQO's rule) needs 44 (25 to 64); 8 either way on
  // the paper's U-turn.
  settings.string_options = {{"mu_strategy", "monotone"}};
  settings.numeric_options.push_back({"mu_init", 1e-3});
  // The problem comes scaled (smoother_frame.hpp): MUMPS's own scaling and Ipopt's
  // obligatory refinement step per solve cost 31 % of the instructions on 1 km of OSM
  // lanes and change no iteration count there or on the paper's cases.
  settings.integer_options = {{"mumps_scaling", 0}, {"min_refinement_steps", 0}};
  return settings;
}

IpoptSettings SmootherSettings::default_ipopt_retry() {
  IpoptSettings settings = default_ipopt();
  settings.string_options = {{"mu_strategy", "monotone"}};
  settings.numeric_options = {{"constr_viol_tol", 1e-8}, {"mu_init", 1e-2}};
  settings.max_iterations = 500;
  return settings;
}

// Ipopt's algorithm as default_ipopt() runs it: monotone barrier from 1e-3, filter line
// search; tol as Ipopt's (its primal part, here unscaled, ends below Ipopt's
// constr_viol_tol 1e-8 on the cases measured). 1 km of OSM lanes: 22 iterations (Ipopt
// 20), each a banded factorisation instead of MUMPS's.
StagewiseSettings SmootherSettings::default_stagewise() {
  StagewiseSettings settings;
  settings.max_iterations = 100;  // Ipopt behind it
  settings.tolerance = 1e-6;
  settings.acceptable_tolerance = 1e-4;  // Ipopt's acceptable_tol in default_ipopt()
  settings.adaptive_mu = false;
  settings.mu_init = 1e-3;
  settings.filter = true;
  return settings;
}

SlsqpSettings SmootherSettings::default_slsqp() {
  SlsqpSettings settings;
  settings.max_evaluations = 2000;
  settings.max_cpu_s = 10.0;
  settings.constraint_tolerance = 1e-9;
  // In solver units (smoother_frame.hpp): about 10 micrometres, or a disc 5 ppm too big.
  settings.feasibility_tolerance = 1e-5;
  settings.relative_f_tolerance = 1e-14;  // FTOL otherwise stops some windows just short of feasible
  return settings;
}

const char* to_string(SmoothStatus status) {
  switch (status) {
    case SmoothStatus::Solved: return "solved";
    case SmoothStatus::SolvedByFallback: return "solved_by_fallback";
    case SmoothStatus::NotConverged: return "not_converged";
    case SmoothStatus::ErrorInvalidInput: return "error_invalid_input";
  }
  return "unknown";
}

std::string validate_smoother_input(const std::vector<Point2>& knots, const SmootherSettings& settings,
                                    const std::optional<SmootherStartPose>& start) {
  std::ostringstream why;
  if (!(settings.max_deviation_m > 0.0) || !std::isfinite(settings.max_deviation_m)) {
    why << "max_deviation_m must be finite and > 0, got " << settings.max_deviation_m;
    return why.str();
  }
  const SmootherWeights& w = settings.weights;
  for (const auto& [name, value] : {std::pair<const char*, double>{"weights.length", w.length},
                                    {"weights.kappa", w.kappa},
                                    {"weights.dkappa", w.dkappa},
                                    {"weights.d2kappa", w.d2kappa},
                                    {"weights.anchor", w.anchor}}) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
      why << name << " must be finite and >= 0, got " << value;
      return why.str();
    }
  }
  if (settings.slsqp_window_knots < 3 || settings.slsqp_window_overlap_knots < 1 ||
      settings.slsqp_window_overlap_knots > settings.slsqp_window_knots - 2) {
    why << "slsqp_window_knots must be >= 3 and slsqp_window_overlap_knots in [1, window - 2], got "
        << settings.slsqp_window_knots << " and " << settings.slsqp_window_overlap_knots;
    return why.str();
  }
  if (w.internal_points < 1) {
    why << "weights.internal_points must be >= 1, got " << w.internal_points;
    return why.str();
  }
  if (knots.size() < 2) {
    why << "knots: need at least 2 points, got " << knots.size();
    return why.str();
  }
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i].x) || !std::isfinite(knots[i].y) || std::abs(knots[i].x) > kMaxCoordinateM ||
        std::abs(knots[i].y) > kMaxCoordinateM) {
      why << "knots[" << i << "]: x and y must be finite and at most " << kMaxCoordinateM << " m in magnitude, got ("
          << knots[i].x << ", " << knots[i].y << ")";
      return why.str();
    }
    if (i > 0 && std::hypot(knots[i].x - knots[i - 1].x, knots[i].y - knots[i - 1].y) < kMinKnotSpacingM) {
      why << "knots[" << i << "] coincides with knots[" << i - 1 << "] (prepare knots to merge duplicates)";
      return why.str();
    }
  }
  if (start) {
    if (!std::isfinite(start->x) || !std::isfinite(start->y) || !std::isfinite(start->theta) ||
        (start->kappa && !std::isfinite(*start->kappa)) || (start->dkappa && !std::isfinite(*start->dkappa))) {
      why << "start pose: x, y, theta, kappa and dkappa must be finite";
      return why.str();
    }
    if (std::hypot(start->x - knots[1].x, start->y - knots[1].y) < kMinKnotSpacingM) {
      why << "start pose coincides with knots[1]";
      return why.str();
    }
  }
  return {};
}

SmoothResult smooth_guide_line(const std::vector<Point2>& knots, const SmootherSettings& settings,
                               const std::optional<SmootherStartPose>& start) {
  SmoothResult result;
  result.message = validate_smoother_input(knots, settings, start);
  if (!result.message.empty()) return result;

  const SmootherFrame frame = SmootherFrame::for_knots(knots);
  std::vector<Point2> local;
  local.reserve(knots.size());
  for (const Point2& p : knots) local.push_back(frame.to_local(p));
  std::optional<SmootherStartPose> local_start;
  if (start) local_start = frame.to_local(*start);
  SmootherSettings local_settings = settings;
  local_settings.max_deviation_m = settings.max_deviation_m / frame.unit_m;

  std::vector<SolveOutcome> runs;
  if (settings.solver != SmootherSolver::Slsqp) {
    if (settings.solver == SmootherSolver::Stagewise)
      runs.push_back(solve_once(local, local_settings, local_start, SolverKind::Stagewise));
    if (runs.empty() || !runs.back().success)
      runs.push_back(solve_once(local, local_settings, local_start, SolverKind::Ipopt));
    if (!runs.back().success && settings.ipopt_retry) {
      SmootherSettings retry = local_settings;
      retry.ipopt = *settings.ipopt_retry;
      runs.push_back(solve_once(local, retry, local_start, SolverKind::Ipopt));
    }
    if (!runs.back().success && settings.fallback_to_slsqp)
      runs.push_back(solve_slsqp_windowed(local, local_settings, local_start));
  } else {
    runs.push_back(solve_slsqp_windowed(local, local_settings, local_start));
  }

  const SolveOutcome* chosen = nullptr;
  for (const SolveOutcome& run : runs) {
    result.attempts.push_back({run.solver, run.success, run.status, run.iterations, run.solve_ms, run.windows});
    result.solve_ms += run.solve_ms;
    if (run.success && !chosen) chosen = &run;
  }
  if (!chosen) {
    // The least-violating point, preferring ones a solver actually returned.
    for (const SolveOutcome& run : runs)
      if (!chosen || (run.finite && !chosen->finite) ||
          (run.finite == chosen->finite && run.max_violation < chosen->max_violation))
        chosen = &run;
  }
  result.solver = chosen->solver;
  result.solver_status = chosen->status;
  result.iterations = chosen->iterations;
  result.max_violation = chosen->max_violation;
  result.objective = chosen->objective;
  result.max_deviation_m = chosen->max_deviation_m * frame.unit_m;
  if (chosen->success) {
    result.status = chosen == &runs.front() ? SmoothStatus::Solved : SmoothStatus::SolvedByFallback;
  } else {
    result.status = SmoothStatus::NotConverged;
    std::ostringstream why;
    why << "no solver converged (";
    for (std::size_t k = 0; k < runs.size(); ++k) why << (k ? ", " : "") << to_string(runs[k].solver) << ": " << runs[k].status;
    why << "); the line is the least-violating point (violation " << result.max_violation << ")";
    result.message = why.str();
  }

  SmootherGuess solution = chosen->solution;
  for (GuideKnot& knot : solution.knots) knot = frame.to_world(knot);
  for (double& ds : solution.segment_lengths) ds = std::max(ds * frame.unit_m, 1e-9);  // positive, even unconverged
  result.line = GuideLine(std::move(solution.knots), std::move(solution.segment_lengths));
  return result;
}

}  // namespace inlane
