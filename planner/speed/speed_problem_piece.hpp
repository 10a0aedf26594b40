#pragma once
// Building blocks of the Phase II NLP (ifopt style): each constraint set and cost term
// knows its own values and exact derivatives with a fixed sparsity, and is tested alone.
// Variables are x = [s_0..s_{n-1}, v_0..v_{n-1}, a_0..a_{n-1}, slacks...].
#include <vector>

namespace inlane {

struct SpeedLayout {
  int n = 0;  // grid points
  int s(int i) const { return i; }
  int v(int i) const { return n + i; }
  int a(int i) const { return 2 * n + i; }
  int state_count() const { return 3 * n; }
};

// Triplets appended by a piece; rows are local to the piece, columns global.
struct Triplets {
  std::vector<int> rows;
  std::vector<int> cols;
  void add(int r, int c) {
    rows.push_back(r);
    cols.push_back(c);
  }
};

class SpeedConstraintSet {
 public:
  // How condensing (speed_condensed_problem.hpp) treats the set: continuity equalities
  // hold identically once the jerks are the unknowns, jerk rows become variable bounds.
  enum class Role { Continuity, JerkRate, General };

  virtual ~SpeedConstraintSet() = default;
  virtual const char* name() const = 0;
  virtual Role role() const { return Role::General; }
  virtual int rows() const = 0;
  virtual void bounds(double* lower, double* upper) const = 0;
  virtual void values(const double* x, double* g) const = 0;
  virtual void jacobian_structure(Triplets& out) const = 0;  // unique entries
  virtual void jacobian_values(const double* x, double* values) const = 0;
  // Lower triangle (row >= col) of sum_j lambda_j Hess g_j; linear sets have none.
  virtual void hessian_structure(Triplets& /*out*/) const {}
  virtual void hessian_values(const double* /*x*/, const double* /*lambda*/, double* /*values*/) const {}
};

class SpeedCostTerm {
 public:
  virtual ~SpeedCostTerm() = default;
  virtual const char* name() const = 0;
  virtual double value(const double* x) const = 0;
  virtual void add_gradient(const double* x, double* gradient) const = 0;
  virtual void hessian_structure(Triplets& out) const = 0;  // lower triangle, global indices
  virtual void hessian_values(const double* x, double sigma, double* values) const = 0;
};

}  // namespace inlane
