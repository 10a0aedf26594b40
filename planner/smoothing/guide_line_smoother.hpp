#pragma once
// Phase I: knots -> a guide line of quintic spirals, C2 in heading, every knot within
// max_deviation_m of its input. Ipopt first (then a more patient Ipopt run); NLopt
// SLSQP when both fail (or alone, for comparison). The result says which solver
// produced the line and how it went.
//
//   SmootherSettings settings;                    // defaults pass the paper's U-turn
//   SmoothResult r = smooth_guide_line(knots, settings);
//   if (r.status == SmoothStatus::ErrorInvalidInput) ... r.message names the problem
//   r.line.evaluate(s), r.line.project(x, y, hint_s)
#include <optional>
#include <string>
#include <vector>

#include "planner/geometry/guide_line.hpp"
#include "planner/solvers/ipopt_solver.hpp"
#include "planner/geometry/point2.hpp"
#include "planner/solvers/slsqp_solver.hpp"
#include "planner/solvers/stagewise/stagewise_solver.hpp"
#include "planner/smoothing/smoother_objective.hpp"
#include "planner/smoothing/smoother_problem.hpp"
#include "planner/solvers/solve_result.hpp"

namespace inlane {

enum class SmootherSolver {
  Ipopt,  // Ipopt; if it fails, Ipopt again with ipopt_retry, then SLSQP (fallback_to_slsqp)
  Slsqp,  // SLSQP only
  Stagewise,  // the banded interior point (stagewise_solver.hpp), then as Ipopt
};

struct SmootherSettings {
  double max_deviation_m = 0.1;
  // Apply in the solver's frame, where knots are on average 150 m / 16 apart whatever
  // their real spacing (smoother_frame.hpp): the same shape smooths the same at any scale.
  SmootherWeights weights;
  SmootherSolver solver = SmootherSolver::Ipopt;
  bool fallback_to_slsqp = true;
  IpoptSettings ipopt = default_ipopt();
  // A second Ipopt run, more patient and from a larger barrier (mu_init 1e-2), where the
  // first one stalls (e.g. knots 1 km apart with 0.1 m discs); none: straight to SLSQP.
  std::optional<IpoptSettings> ipopt_retry = default_ipopt_retry();
  SlsqpSettings slsqp = default_slsqp();
  StagewiseSettings stagewise = default_stagewise();
  // SLSQP is dense: more knots than this are solved in overlapping windows joined C2
  // (each window pinned to the previous one's state at a shared knot).
  int slsqp_window_knots = 25;
  int slsqp_window_overlap_knots = 8;

  // Tuned for this problem: few iterations from the good initial guess.
  static IpoptSettings default_ipopt();
  static IpoptSettings default_ipopt_retry();
  static SlsqpSettings default_slsqp();
  static StagewiseSettings default_stagewise();
};

enum class SmoothStatus {
  Solved,              // the first solver run converged
  SolvedByFallback,    // the first run failed, a later rung (Ipopt, its retry, SLSQP) converged
  NotConverged,        // no solver converged; line is the least-violating point, flagged
  ErrorInvalidInput,   // nothing solved; message names the problem
};
const char* to_string(SmoothStatus status);

struct SolveAttempt {
  SolverKind solver = SolverKind::Ipopt;
  bool success = false;
  std::string status;  // the solver's own status name
  int iterations = 0;
  double solve_ms = 0.0;
  int windows = 1;     // SLSQP on long inputs: overlapping windows solved one after another
};

struct SmoothResult {
  SmoothStatus status = SmoothStatus::ErrorInvalidInput;
  std::string message;                // why, for ErrorInvalidInput and NotConverged
  GuideLine line;                     // empty for ErrorInvalidInput
  SolverKind solver = SolverKind::Ipopt;  // the solver whose point is in line
  std::string solver_status;
  int iterations = 0;                 // of that solver
  double solve_ms = 0.0;              // all attempts together
  double max_deviation_m = 0.0;       // largest knot distance from its input
  double max_violation = 0.0;         // of the NLP's bounds and constraints (solver units, smoother_frame.hpp)
  double objective = 0.0;             // the NLP's at the line (solver units; 0 for SLSQP in windows)
  std::vector<SolveAttempt> attempts; // in the order they ran

  bool ok() const { return status == SmoothStatus::Solved || status == SmoothStatus::SolvedByFallback; }
};

// Empty when the input can be smoothed; otherwise one line naming the field.
std::string validate_smoother_input(const std::vector<Point2>& knots, const SmootherSettings& settings,
                                    const std::optional<SmootherStartPose>& start = std::nullopt);

SmoothResult smooth_guide_line(const std::vector<Point2>& knots, const SmootherSettings& settings = {},
                               const std::optional<SmootherStartPose>& start = std::nullopt);

}  // namespace inlane
