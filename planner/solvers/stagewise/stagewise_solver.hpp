#pragma once
// A primal-dual interior-point solver for any NlpProblem whose rows and Hessian couple
// neighbouring stages only (an optimal control problem on a grid), beside Ipopt:
//   - log barrier on variable bounds and on inequality rows through slacks s = g(x);
//   - the Newton system with the bound multipliers and the row slacks eliminated,
//     [W + Sx + dw I, J^T; J, -D] (Sx: bound barrier terms, D: dc on equalities, the
//     inverse slack barrier term on inequalities), ordered stage by stage
//     (kkt_ordering.hpp) so that it is banded, and factored by a banded LDL^T without
//     pivoting in O(N b^2) (quasi-definite: the equality rows carry a 1e-9, which
//     leaves the step inexact by 1e-9 |dy|); negative pivots give the inertia, and dw grows
//     (Ipopt's rule) until it is right;
//   - fraction-to-boundary; an l1 merit function with Armijo backtracking, or Ipopt's
//     filter line search; Ipopt's second-order correction; the LOQO-adaptive or the
//     monotone (Fiacco-McCormick) barrier; Ipopt's objective scaling and least-squares
//     starting multipliers; Ipopt's restoration phase where the filter finds no step.
// Everything is allocated at construction; solve() allocates only its result (and a
// restoration phase, where one is needed: stagewise_restoration.hpp). No
// global or static mutable state: solvers on different problems run in parallel threads.
#include <chrono>
#include <functional>
#include <memory>
#include <vector>

#include "planner/solvers/nlp.hpp"
#include "planner/solvers/solve_result.hpp"
#include "planner/solvers/stagewise/kkt_ordering.hpp"

namespace inlane {

struct StagewiseWork;  // stagewise_work.hpp

// One iteration, for a caller's trace (tests, tools; the solver itself prints nothing).
struct StagewiseIteration {
  int iteration = 0;
  double mu = 0.0, error = 0.0, alpha = 0.0, alpha_max = 0.0, delta_w = 0.0, nu = 0.0;
  double objective = 0.0;  // scaled
  double infeasibility = 0.0;  // l1 norm of the rows' residuals
  bool restoration = false;    // an iteration of the restoration phase (its own problem)
};

struct StagewiseSettings {
  int max_iterations = 100;
  double tolerance = 1e-8;  // scaled KKT error, as Ipopt's tol
  // Ipopt's acceptable_tol / acceptable_iter: this error held for so many iterations in a
  // row also ends the solve (status Solved_To_Acceptable_Level, success).
  double acceptable_tolerance = 1e-6;
  int acceptable_iterations = 15;
  // Both ends also need the rows' residuals (unscaled) below this (Ipopt's
  // constr_viol_tol): a warm start can meet a loose tolerance at its first point.
  double constraint_violation_tolerance = 1e-6;
  double max_wall_ms = 0.0; // 0: none; checked after every iteration
  bool adaptive_mu = true;  // LOQO's centring rule; false: monotone barrier
  // Ipopt's filter line search instead of the l1 merit function.
  bool filter = false;
  double mu_init = 0.1;     // monotone start (and adaptive upper cap)
  double bound_push = 1e-2; // relative distance the start is pushed inside its bounds
  // Ipopt's restoration phase where the filter line search finds no step: minimise the
  // rows' l1 violation near the point, then go on from a point the filter accepts.
  bool restoration = true;
  int max_half_bandwidth = 64;
  std::function<void(const StagewiseIteration&)> on_iteration;  // empty: no trace
};

class StagewiseSolver {
 public:
  // variable_stage: the stage of each variable (see kkt_ordering.hpp). The problem must
  // outlive the solver; its patterns are read once here.
  StagewiseSolver(const NlpProblem& problem, const std::vector<int>& variable_stage, StagewiseSettings settings = {});
  ~StagewiseSolver();
  StagewiseSolver(const StagewiseSolver&) = delete;
  StagewiseSolver& operator=(const StagewiseSolver&) = delete;

  // From problem.initial_point(), or from warm_start's x (and its multipliers when they
  // have the problem's sizes). Never throws for solver trouble: success=false, status.
  SolveResult solve(const SolveResult* warm_start = nullptr);

  // Points the solver at another problem of the same structure (sizes, Jacobian and
  // Hessian patterns, the same variables fixed by their bounds, the same equality and
  // free rows) with these settings, keeping the ordering and the storage (a tenth of a
  // warm replan to build); its stages are taken to be the old ones. False (and the
  // solver unchanged) when the structure differs: build a new solver then.
  bool reuse(const NlpProblem& problem, const StagewiseSettings& settings);

  const KktOrdering& ordering() const;
  // Heap bytes held by the workspace (constant after construction).
  size_t workspace_bytes() const;

 private:
  std::unique_ptr<StagewiseWork> w_;
};

}  // namespace inlane
