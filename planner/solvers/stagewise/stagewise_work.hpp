#pragma once
// The solver's workspace (internal to planner/solvers/stagewise/): the problem's fixed
// data, the iterate, the direction and the KKT factor, all sized at construction.
#include <chrono>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "planner/solvers/stagewise/banded_ldlt.hpp"
#include "planner/solvers/stagewise/kkt_ordering.hpp"
#include "planner/solvers/stagewise/stagewise_solver.hpp"

namespace inlane {

// One primal-dual point: variables x, inequality slacks s, row multipliers y (the
// NlpProblem's sign: L = f + y^T g), bound multipliers of x (zl, zu) and of s (vl, vu).
struct PrimalDual {
  std::vector<double> x, s, y, zl, zu, vl, vu;
  void resize(int n, int ni, int m);
};

struct StagewiseRestoration;  // stagewise_restoration.hpp

struct StagewiseWork {
  StagewiseWork(const NlpProblem& problem, const std::vector<int>& variable_stage, const StagewiseSettings& settings);
  ~StagewiseWork();

  // Problem data.
  const NlpProblem* nlp;  // the problem being solved (StagewiseSolver::reuse may change it)
  StagewiseSettings set;
  int n = 0, m = 0, ni = 0, n_rows = 0;  // n_rows: rows in the KKT system
  std::vector<int> stage;  // of each variable, as given at construction
  std::vector<double> xl, xu, gl, gu;
  std::vector<char> fixed, has_xl, has_xu, is_eq;
  std::vector<int> ineq_row, ineq_of;  // inequality -> row, row -> inequality (-1: none)
  std::vector<double> sl, su;          // bounds of each inequality's slack
  std::vector<char> has_sl, has_su;
  std::vector<int> row_begin, row_entry;  // Jacobian entries by row (CSR over the pattern)
  KktOrdering order;
  BandedLdlt kkt;
  // What the ordering was made for (StagewiseSolver::reuse): the patterns, and which
  // variables are fixed and which rows are equalities or left out.
  std::vector<int> pattern;
  std::vector<char> bounds_key;
  // The KKT storage slot of each Hessian and Jacobian entry (-1: not assembled: a fixed
  // variable's, a free row's), so that assembling is a scatter.
  std::vector<int> hes_slot, jac_slot;

  // Iterate, direction, trial point, evaluations at the iterate.
  PrimalDual it, d, d_saved;
  std::vector<double> xt, st, gt;
  double f = 0.0;
  std::vector<double> grad, g, jac, hes, grad_lagrangian;
  // Newton system pieces.
  std::vector<double> rhs, sol, sigma_s, r_s;
  // The rows' residuals the step is to remove: c(x) for equalities, g(x) - s for
  // inequalities; a second-order correction replaces them (stagewise_solver.cpp).
  std::vector<double> c_resid;
  // Ipopt's gradient-based objective scaling: f is multiplied by this (<= 1) so that
  // its largest gradient entry at the start is at most 100.
  double obj_scale = 1.0;
  double mu_cap = 0.1;  // the adaptive barrier's upper bound (set.mu_init, or a cold start's)
  double mu = 0.1, nu = 1.0, delta_w_last = 0.0, delta_c = 0.0;
  bool monotone = false;
  // Filter line search (stagewise_filter.cpp): (theta, barrier) pairs, capacity fixed.
  std::vector<std::pair<double, double>> filter;
  double theta_max = 0.0, theta_min = 0.0;
  // The filter line search in use: from the start when set.filter, else from the
  // iteration the l1 merit function stalls (stagewise_solver.cpp).
  bool filter_mode = false;
  int l1_shortened = 0;
  // Ipopt's watchdog (stagewise_filter.cpp): after kWatchdogTrigger shortened steps in a
  // row, full steps are taken for a few iterations from a stored point; when none of
  // them is acceptable to it, the line search goes back to that point and direction.
  struct Watchdog {
    bool active = false;
    int shortened = 0, trials = 0;
    PrimalDual start, direction;
    double theta = 0.0, phi = 0.0, slope = 0.0, mu = 0.0, alpha_max = 0.0;
  } watchdog;
  // The iterate with the least KKT error among those within the acceptable tolerance
  // and feasible (best_error: its error; infinity: none yet), returned when the solve
  // ends without converging, and the iteration it was seen at.
  PrimalDual best;
  double best_error = 0.0;
  int best_iteration = 0;
  int factorizations = 0;  // in the current solve (with the inertia corrections)
  // The restoration phase's problem and solver, made the first time one is needed.
  std::unique_ptr<StagewiseRestoration> resto;
  // Set on a restoration phase's own work: true at an iterate (after the first) that
  // ends the solve with success (stagewise_restoration.cpp).
  std::function<bool(const StagewiseWork&)> finished_early;

  void read_bounds();  // xl .. has_su from nlp (stagewise_solver.cpp)
  // stagewise_newton.cpp
  void evaluate();                        // f, grad, g, jac, hess at it.x with it.y
  bool factor_with_inertia_correction();  // false: regularisation failed
  void least_squares_multipliers();       // it.y for a cold start (needs grad, jac)
  void constraint_residuals();            // c_resid at the iterate
  void direction();                       // d from the factor and c_resid
  // stagewise_iterate.cpp
  void initialise(const SolveResult* warm, bool cold_barrier = false);
  void push_inside(double push);
  double kkt_error(double barrier);  // scaled, as Ipopt's E_mu
  double barrier(const double* x, const double* s) const;
  double barrier_at_iterate() const;  // needs f from evaluate() at it.x
  double log_slacks(const double* x, const double* s) const;
  double infeasibility(const double* gx, const double* s) const;
  double merit(const double* x, const double* s, const double* gx) const;
  double merit_slope() const;
  double max_step_primal(double tau) const;
  double max_step_dual(double tau) const;
  void take_step(double alpha, double alpha_z);
  void update_mu();
  void update_mu_value();
  double filter_line_search(double alpha_max, double tau);  // stagewise_filter.cpp; 0: failed
  double complementarity_average(double& min_product) const;
};

// The interior-point iteration on a workspace (StagewiseSolver::solve; stagewise_solver.cpp).
SolveResult solve_work(StagewiseWork& w, const SolveResult* warm_start);
// Ipopt's restoration phase from the iterate: true with the iterate moved to a point
// the filter accepts whose rows' l1 violation is at most `reduction` times the
// iterate's; iterations counts the phase's iterations (stagewise_restoration.cpp).
// Ipopt's required_infeasibility_reduction, after a failed line search:
constexpr double kRestorationReduction = 0.9;
bool restore(StagewiseWork& w, int& iterations, std::chrono::steady_clock::time_point t0,
             double reduction = kRestorationReduction);

}  // namespace inlane
