#pragma once
// The same Phase II problem with the dynamics eliminated, for dense SLSQP: the unknowns
// are the n-1 interval jerks (plus the full problem's slacks); states are the affine map
// x = c + T u of them (the continuity equalities hold identically, jerk rows become
// variable bounds). Every other value and derivative is the full problem's, chained
// through T, so there is one model, not two.
#include <vector>

#include "planner/solvers/nlp.hpp"
#include "planner/speed/speed_problem.hpp"

namespace inlane {

class SpeedCondensedProblem : public NlpProblem {
 public:
  explicit SpeedCondensedProblem(const SpeedProblem& full);

  int num_variables() const override { return num_u_; }
  int num_constraints() const override { return static_cast<int>(rows_.size()); }
  void variable_bounds(double* lower, double* upper) const override;
  void constraint_bounds(double* lower, double* upper) const override;
  void initial_point(double* u) const override;
  double objective(const double* u) const override;
  void objective_gradient(const double* u, double* gradient) const override;
  void constraints(const double* u, double* g) const override;
  const SparsityPattern& jacobian_pattern() const override { return jacobian_; }
  void jacobian_values(const double* u, double* values) const override;
  const SparsityPattern& hessian_pattern() const override { return hessian_; }
  void hessian_values(const double* u, double sigma, const double* lambda, double* values) const override;

  // The full problem's x at u.
  std::vector<double> full_point(const double* u) const;
  // u from a full point (jerks from the accelerations, slacks copied).
  std::vector<double> condensed_point(const std::vector<double>& x) const;
  const SpeedProblem& full() const { return full_; }

 private:
  // A row of the condensed problem: a kept full-problem row, or a bound on a state.
  struct Row {
    int full_row = -1;    // >= 0: row of the full problem
    int state = -1;       // >= 0: a state variable with a finite bound
    double lower = 0.0, upper = 0.0;
  };
  double T(int state, int jerk) const { return t_[static_cast<size_t>(state) * jerks_ + jerk]; }
  void expand(const double* u, std::vector<double>& x) const;

  const SpeedProblem& full_;
  int jerks_ = 0;      // n - 1
  int num_u_ = 0;      // jerks + slacks
  std::vector<double> c_;  // states at zero jerk
  std::vector<double> t_;  // d state / d jerk, dense (states x jerks), lower triangular in time
  std::vector<Row> rows_;
  std::vector<int> full_row_used_;  // full rows kept, in order
  SparsityPattern jacobian_, hessian_;
  std::vector<int> row_jac_begin_;  // first Jacobian entry of each condensed row
  mutable std::vector<double> x_, grad_, full_g_, full_jac_, full_lambda_, full_hess_;
};

}  // namespace inlane
