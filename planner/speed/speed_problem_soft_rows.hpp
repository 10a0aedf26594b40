#pragma once
// A constraint set whose rows can be softened for infeasible starts: each logical
// constraint lo <= h_k(x) <= hi gets one slack sigma_k >= 0 and becomes
//   h_k - sigma_k <= hi   and/or   h_k + sigma_k >= lo   (only the finite sides),
// with the L1 penalty w * sum sigma_k in the objective (SlackPenalty). With a penalty
// above the multipliers' size this is an exact penalty: a feasible problem keeps its
// solution, an infeasible one gets the least (L1) violation.
#include <vector>

#include "planner/speed/speed_problem_piece.hpp"

namespace inlane {

class SoftenableConstraintSet : public SpeedConstraintSet {
 public:
  int rows() const override { return static_cast<int>(rows_.size()); }
  int slack_count() const { return slack_begin_ < 0 ? 0 : logical_count(); }
  int slack_begin() const { return slack_begin_; }
  void bounds(double* lower, double* upper) const override;
  void values(const double* x, double* g) const override;
  void jacobian_structure(Triplets& out) const override;
  void jacobian_values(const double* x, double* values) const override;
  void hessian_structure(Triplets& out) const override;
  void hessian_values(const double* x, const double* lambda, double* values) const override;

  // Largest violation of the logical constraints at x (slacks ignored).
  double violation(const double* x) const;
  // Sets this set's slacks in x to the violation of each logical constraint.
  void fit_slacks(double* x) const;

 protected:
  // Call at the end of the derived constructor. slack_begin < 0: hard rows.
  void build_rows(int slack_begin);

  virtual int logical_count() const = 0;
  virtual void logical_bounds(int k, double& lower, double& upper) const = 0;
  virtual double logical_value(const double* x, int k) const = 0;
  virtual void logical_columns(int k, std::vector<int>& cols) const = 0;
  virtual void logical_gradient(const double* x, int k, double* values) const = 0;
  // Lower-triangle Hessian entries of h_k (global indices), distinct across k.
  virtual void logical_hessian_structure(int /*k*/, Triplets& /*out*/) const {}
  virtual void logical_hessian_values(const double* /*x*/, int /*k*/, double /*weight*/, double* /*values*/) const {}

 private:
  struct Row {
    int k = 0;
    int side = 0;  // 0: hard two-sided row, +1: upper side, -1: lower side
  };
  std::vector<Row> rows_;
  std::vector<int> columns_per_logical_;  // count of state columns of each k
  std::vector<int> hessian_per_logical_;
  int slack_begin_ = -1;
};

}  // namespace inlane
