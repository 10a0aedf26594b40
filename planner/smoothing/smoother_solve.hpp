#pragma once
// How smooth_guide_line runs a solver on the Phase I problem: once (Ipopt, or SLSQP on
// short inputs) or, for SLSQP on long inputs, in overlapping windows joined C2.
#include <optional>
#include <string>
#include <vector>

#include "planner/smoothing/guide_line_smoother.hpp"

namespace inlane {

// One solver's outcome on (windows of) the knots, in the knots' frame.
struct SolveOutcome {
  SolverKind solver = SolverKind::Ipopt;
  bool success = false;
  bool finite = false;      // the solver returned a finite point of the right size
  std::string status;
  int iterations = 0;
  double solve_ms = 0.0;
  double max_violation = 0.0;
  double objective = 0.0;  // the NLP's, solver units (0 for SLSQP in windows)
  double max_deviation_m = 0.0;
  int windows = 0;
  SmootherGuess solution;   // the initial guess when no finite point came back
};

SolveOutcome solve_once(const std::vector<Point2>& knots, const SmootherSettings& settings,
                        const std::optional<SmootherStartPose>& start, SolverKind solver);

// SLSQP is dense (cubic in the variables): more than settings.slsqp_window_knots knots
// are solved in overlapping windows, each pinned to the previous window's theta, kappa,
// dkappa and position at a knot it kept, so the joined line is C2 there too.
SolveOutcome solve_slsqp_windowed(const std::vector<Point2>& knots, const SmootherSettings& settings,
                                  const std::optional<SmootherStartPose>& start);

}  // namespace inlane
