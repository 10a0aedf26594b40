#pragma once
// What a solver adapter reports: which solver, how it ended, and the point it ended at.
#include <string>
#include <vector>

namespace inlane {

enum class SolverKind { Ipopt, Slsqp, Stagewise };

const char* to_string(SolverKind kind);

struct SolveResult {
  SolverKind solver = SolverKind::Ipopt;
  bool success = false;       // converged to a point the solver calls optimal (or acceptable)
  std::string status;         // the solver's own status name, e.g. "Solve_Succeeded"
  int iterations = 0;
  double solve_ms = 0.0;      // wall time inside the solver call
  double objective = 0.0;
  double max_violation = 0.0; // largest bound or constraint violation at x
  std::vector<double> x;
  // Multipliers (Ipopt and Stagewise; empty otherwise), for warm-starting the next solve.
  std::vector<double> lambda;
  std::vector<double> z_lower;
  std::vector<double> z_upper;
};

// Largest violation of the variable bounds and constraint bounds at x.
class NlpProblem;
double max_violation(const NlpProblem& problem, const std::vector<double>& x);

}  // namespace inlane
