#pragma once
// Ipopt adapter for any NlpProblem (primary solver).
#include <string>
#include <utility>
#include <vector>

#include "planner/solvers/nlp.hpp"
#include "planner/solvers/solve_result.hpp"

namespace inlane {

struct IpoptSettings {
  int max_iterations = 200;
  double tolerance = 1e-6;
  double acceptable_tolerance = 1e-4;
  double max_cpu_s = 1.0;  // CPU time of the solving thread, checked after every iteration
  // Wall-clock deadline for the whole solve (0: none), checked after every iteration:
  // Ipopt 3.11 knows only CPU time, which a preempted process does not spend. A solve
  // stopped by it reports status "Maximum_WallTime_Exceeded" and its current iterate.
  double max_wall_ms = 0.0;
  int print_level = 0;  // Ipopt's own output on stdout; 0 keeps stdout clean
  // Any other Ipopt option, applied after the ones above.
  std::vector<std::pair<std::string, std::string>> string_options;
  std::vector<std::pair<std::string, double>> numeric_options;
  std::vector<std::pair<std::string, int>> integer_options;
};

// Solves from problem.initial_point(), or, with warm_start (x and multipliers from an
// earlier solve of a problem of the same size), from that point with Ipopt's
// warm_start_init_point. Never throws for solver trouble: success=false with a status.
SolveResult solve_ipopt(const NlpProblem& problem, const IpoptSettings& settings,
                        const SolveResult* warm_start = nullptr);

// Ipopt's own derivative checker (second order) at the initial point, perturbed by
// Ipopt's derivative_test_perturbation. Returns the number of errors it reports, or -1
// when its output could not be read.
struct DerivativeCheckReport {
  int errors = -1;
  std::string output;  // the checker's text, for a failing test's message
};
DerivativeCheckReport ipopt_derivative_check(const NlpProblem& problem, double tolerance = 1e-4);

}  // namespace inlane
