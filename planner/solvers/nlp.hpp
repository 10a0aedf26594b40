#pragma once
// One nonlinear program, described once and handed to any solver adapter
// (ipopt_solver.hpp, slsqp_solver.hpp):
//   min f(x)  s.t.  x_L <= x <= x_U,  g_L <= g(x) <= g_U.
// Equalities have g_L == g_U. Derivatives are exact; sparsity patterns are fixed at
// construction and values are written into them in place (ifopt style).
#include <vector>

namespace inlane {

// Bounds at or beyond this magnitude mean "unbounded" (Ipopt's convention, 1e19).
constexpr double kNlpInfinity = 1e20;

// Triplet (row, col) positions of the nonzeros; values come in the same order.
struct SparsityPattern {
  std::vector<int> rows;
  std::vector<int> cols;
  int nonzeros() const { return static_cast<int>(rows.size()); }
};

class NlpProblem {
 public:
  virtual ~NlpProblem() = default;

  virtual int num_variables() const = 0;
  virtual int num_constraints() const = 0;
  virtual void variable_bounds(double* lower, double* upper) const = 0;
  virtual void constraint_bounds(double* lower, double* upper) const = 0;
  virtual void initial_point(double* x) const = 0;

  virtual double objective(const double* x) const = 0;
  virtual void objective_gradient(const double* x, double* gradient) const = 0;
  virtual void constraints(const double* x, double* g) const = 0;

  virtual const SparsityPattern& jacobian_pattern() const = 0;
  virtual void jacobian_values(const double* x, double* values) const = 0;

  // Lower triangle (row >= col) of sigma * Hess f + sum_j lambda_j * Hess g_j.
  virtual const SparsityPattern& hessian_pattern() const = 0;
  virtual void hessian_values(const double* x, double sigma, const double* lambda,
                              double* values) const = 0;
};

}  // namespace inlane
