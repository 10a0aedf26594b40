#pragma once
// LDL^T of a symmetric banded matrix without pivoting (for quasi-definite KKT systems,
// which have such a factorisation in any order). Storage is the lower band, row by row:
// entry (i, j), i - b <= j <= i, at i * (b + 1) + (j - i + b). Within the band only the
// envelope is touched: row i from its first nonzero column first(i) on (the factor has
// the matrix's envelope, so the zeros before first(i) stay zeros). Cost O(sum of the
// squared row widths) <= O(N b^2); all storage is allocated at construction.
#include <vector>

namespace inlane {

struct Inertia {
  int positive = 0;
  int negative = 0;
  int zero = 0;  // pivots below the singularity threshold
  int first_zero = -1;  // the position of the first of them
};

class BandedLdlt {
 public:
  // The whole band: first(i) = max(0, i - b).
  BandedLdlt(int size, int half_bandwidth);
  // first_column: per row, its first column that may be nonzero (i - b <= first(i) <= i);
  // add() must keep to it.
  BandedLdlt(int size, int half_bandwidth, std::vector<int> first_column);

  int size() const { return n_; }
  int half_bandwidth() const { return b_; }
  void set_zero();
  // Adds to entry (i, j) of the matrix; either triangle may be named.
  void add(int i, int j, double value) { a_[index(i, j)] += value; }
  // The storage slot of entry (i, j), for callers that add to the same entries often.
  int slot(int i, int j) const { return index(i, j); }
  void add_at_slot(int slot, double value) { a_[slot] += value; }
  double at(int i, int j) const { return a_[index(i, j)]; }

  // Factors the assembled matrix (kept: the factor goes into separate storage).
  Inertia factor();
  // Solves A x = rhs with the factor (in place).
  void solve(double* x) const;
  // out = A x with the assembled matrix.
  void multiply(const double* x, double* out) const;

 private:
  int index(int i, int j) const { return i >= j ? i * (b_ + 1) + (j - i + b_) : j * (b_ + 1) + (i - j + b_); }

  int n_, b_;
  std::vector<int> first_;    // first column of each row's envelope
  std::vector<double> a_;     // assembled matrix (lower band)
  std::vector<double> l_;     // unit lower factor (lower band; diagonal unused)
  std::vector<double> d_;     // pivots
  std::vector<double> dinv_;  // their inverses
  std::vector<double> work_;  // one row of L times D
};

}  // namespace inlane
