#pragma once
// The restoration phase of the stagewise interior-point solver (internal to
// planner/solvers/stagewise/), as Ipopt's (Waechter & Biegler 2006, section 3.3): where
// the filter line search finds no acceptable step, the problem
//   min  rho sum_r (p_r + n_r) + zeta/2 sum_j (D_j (x_j - xR_j))^2
//   s.t. gl <= g(x) - p + n <= gu,  xl <= x <= xu,  p, n >= 0
// (xR: the point where the line search failed, D_j = min(1, 1 / |xR_j|), zeta =
// sqrt(mu)) is solved from xR by the same solver, until the original rows' l1
// violation has fallen to a fraction of its value at xR at a point the original filter
// accepts. Each row's p and n join the latest stage of its columns, so the problem is
// stage-wise as the original is. Softened Phase II problems need it: from an infeasible
// start their line search was cut to 1e-4 steps for twenty iterations and then failed
// where Ipopt's restoration phase went on (1.5 % of the random softened problems).
// Unlike an iteration the phase allocates: its problem and workspace the first time one
// is needed (then kept, with the outer solver), its result and exit test each time.
#include <vector>

#include "planner/solvers/nlp.hpp"
#include "planner/solvers/stagewise/stagewise_work.hpp"

namespace inlane {

class RestorationNlp : public NlpProblem {
 public:
  // The rows with p and n: those in the outer solver's KKT system (equalities and
  // inequalities; free rows pass through).
  explicit RestorationNlp(const StagewiseWork& outer);

  // The problem whose rows are restored (same structure as at construction).
  void set_base(const NlpProblem* base) { base_ = base; }
  // The reference point xR (its size: the base's variables), the proximity weight zeta
  // and p, n at the start (one per row with p and n).
  void set_reference(const double* x_ref, double zeta, const std::vector<double>& p, const std::vector<double>& n);
  int pair_count() const { return static_cast<int>(pair_row_.size()); }
  const std::vector<int>& pair_row() const { return pair_row_; }
  // Stage of each variable: xR's as the outer solver's, p and n of a row the latest of
  // its columns'.
  std::vector<int> variable_stages(const std::vector<int>& outer_stage) const;

  int num_variables() const override { return n_ + 2 * pair_count(); }
  int num_constraints() const override { return m_; }
  void variable_bounds(double* lower, double* upper) const override;
  void constraint_bounds(double* lower, double* upper) const override { base_->constraint_bounds(lower, upper); }
  void initial_point(double* x) const override;
  double objective(const double* x) const override;
  void objective_gradient(const double* x, double* gradient) const override;
  void constraints(const double* x, double* g) const override;
  const SparsityPattern& jacobian_pattern() const override { return jac_; }
  void jacobian_values(const double* x, double* values) const override;
  const SparsityPattern& hessian_pattern() const override { return hes_; }
  void hessian_values(const double* x, double sigma, const double* lambda, double* values) const override;

  static constexpr double kRho = 1000.0;  // Ipopt's resto_penalty_parameter

 private:
  const NlpProblem* base_;
  int n_, m_, base_jac_, base_hes_;  // base sizes and nonzeros
  std::vector<int> pair_row_;        // the row of each (p, n)
  SparsityPattern jac_, hes_;
  std::vector<double> x_ref_, weight_;  // xR, zeta D^2
  std::vector<double> p0_, n0_;
};

// The restoration problem and the workspace that solves it, kept by the outer solver.
struct StagewiseRestoration {
  explicit StagewiseRestoration(const StagewiseWork& outer);
  RestorationNlp nlp;
  StagewiseWork work;
  SolveResult start;  // the warm start handed to work (sizes fixed)
  std::vector<double> p, n;
};

}  // namespace inlane
