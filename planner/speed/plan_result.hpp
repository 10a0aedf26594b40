#pragma once
// What a Phase II plan says about itself: which rung of the fallback chain produced it,
// how it ended, what it cost, and the trajectory on the time grid.
#include <string>
#include <vector>

namespace inlane {

// The fallback chain, in order: (optionally the stagewise interior-point solver,
// planner/solvers/stagewise/), Ipopt, then NLopt SLSQP on the condensed problem, then
// a jerk-limited braking profile that is feasible by construction. PreviousPlan comes
// between Ipopt and SLSQP only for an online replan whose time budget ran out: the
// previous plan's jerks replayed from the current state, used when they keep every limit.
enum class Rung { Ipopt, Slsqp, Braking, PreviousPlan, Stagewise };

enum class PlanStatus {
  Optimal,         // a solver converged and every limit holds (within 1e-6)
  LeastViolation,  // a limit broken by more than 1e-6 after the start, or by the start
                   // state itself (an infeasible start: the solver minimised the L1 violation)
  Fallback,        // both solvers disabled or failed, or a start no plan within the
                   // limits can follow (see message): the braking profile
  InvalidInput,    // validate_input() refused the input; no trajectory
  Feasible,        // the replan's time budget ran out: a plan that keeps every constraint
                   // but is not optimal (Ipopt's last iterate, or the previous plan)
};

inline const char* to_string(Rung rung) {
  switch (rung) {
    case Rung::Ipopt: return "ipopt";
    case Rung::Slsqp: return "slsqp";
    case Rung::Braking: return "braking";
    case Rung::PreviousPlan: return "previous_plan";
    case Rung::Stagewise: return "stagewise";
  }
  return "unknown";
}

inline const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Optimal: return "optimal";
    case PlanStatus::LeastViolation: return "least_violation";
    case PlanStatus::Fallback: return "fallback";
    case PlanStatus::InvalidInput: return "invalid_input";
    case PlanStatus::Feasible: return "feasible";
  }
  return "unknown";
}

// One grid point; jerk is the constant jerk from this point to the next (0 at the last).
struct TrajectoryPoint {
  double t = 0.0;
  double s = 0.0;
  double v = 0.0;
  double a = 0.0;
  double jerk = 0.0;
};

struct PlanResult {
  Rung rung = Rung::Braking;
  PlanStatus status = PlanStatus::InvalidInput;
  int iterations = 0;          // of the solver that produced the plan (0 for braking)
  double solve_ms = 0.0;       // wall time inside the solvers, failed attempts included
  double total_ms = 0.0;       // wall time of the whole plan() call (guess, checks, solvers)
  double objective = 0.0;      // Phase II objective without the slack penalty
  double max_violation = 0.0;  // largest violation: limits, the start's own, continuity (speed_plan_violation.hpp)
  double slack_used = 0.0;     // sum of slack variables (> 0 only for LeastViolation)
  std::string message;         // why this rung (earlier rungs' failures), or the input error
  bool past_budget = false;    // an online replan solved on past its budget (nothing else kept the limits)
  std::vector<TrajectoryPoint> trajectory;

  bool ok() const { return status != PlanStatus::InvalidInput; }
};

}  // namespace inlane
