#include "planner/solvers/stagewise/banded_ldlt.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace inlane {
namespace {

// A pivot this small relative to its column's size is taken as zero (singular matrix).
constexpr double kZeroPivotRelative = 1e-14;

std::vector<int> full_band(int size, int half_bandwidth) {
  std::vector<int> first(std::max(size, 0));
  for (int i = 0; i < size; ++i) first[i] = std::max(0, i - half_bandwidth);
  return first;
}

}  // namespace

BandedLdlt::BandedLdlt(int size, int half_bandwidth)
    : BandedLdlt(size, half_bandwidth, full_band(size, half_bandwidth)) {}

BandedLdlt::BandedLdlt(int size, int half_bandwidth, std::vector<int> first_column)
    : n_(size), b_(half_bandwidth), first_(std::move(first_column)) {
  if (size < 1 || half_bandwidth < 0) throw std::invalid_argument("banded ldlt: needs size >= 1, bandwidth >= 0");
  if (static_cast<int>(first_.size()) != size) throw std::invalid_argument("banded ldlt: one first column per row");
  for (int i = 0; i < size; ++i)
    if (first_[i] < std::max(0, i - b_) || first_[i] > i)
      throw std::invalid_argument("banded ldlt: a row's first column outside the band");
  a_.assign(static_cast<size_t>(size) * (half_bandwidth + 1), 0.0);
  l_.assign(a_.size(), 0.0);  // entries before a row's first column stay 0
  d_.assign(size, 0.0), dinv_.assign(size, 0.0), work_.assign(half_bandwidth + 1, 0.0);
}

// Only the envelope: add() never touches the entries before a row's first column.
void BandedLdlt::set_zero() {
  const int w = b_ + 1;
  for (int i = 0; i < n_; ++i) {
    double* row = a_.data() + static_cast<size_t>(i) * w - i + b_;
    std::fill(row + first_[i], row + i + 1, 0.0);
  }
}

// Row-oriented (left-looking): row i of L from rows first(i)..i-1 already done. The
// products skipped outside the envelope are exact zeros, so the factor is bitwise the
// one of the whole band.
Inertia BandedLdlt::factor() {
  const int b = b_, w = b + 1;
  const int* first = first_.data();
  const double* a = a_.data();
  double* l = l_.data();
  double* d = d_.data();
  double* dinv = dinv_.data();
  double* work = work_.data();
  Inertia inertia;
  for (int i = 0; i < n_; ++i) {
    const int j0 = first[i];
    const double* arow = a + static_cast<size_t>(i) * w;
    double* lrow = l + static_cast<size_t>(i) * w;
    double* wrow = work - i + b;  // wrow[k] = L(i,k) D(k)
    double scale = 0.0;
    for (int j = j0; j < i; ++j) {
      double t = arow[j - i + b];
      scale = std::max(scale, std::abs(t));
      // sum over k in [first(i), j) of L(i,k) D(k) L(j,k); L(j,k) = 0 before first(j)
      const double* ljrow = l + static_cast<size_t>(j) * w - j + b;
      for (int k = std::max(j0, first[j]); k < j; ++k) t -= wrow[k] * ljrow[k];
      lrow[j - i + b] = t * dinv[j];  // a division per entry would cost more than the rest
      wrow[j] = t;
    }
    double t = arow[b];
    scale = std::max(scale, std::abs(t));
    const double* lii = lrow - i + b;
    for (int k = j0; k < i; ++k) t -= wrow[k] * lii[k];
    d[i] = t;
    if (std::abs(t) <= kZeroPivotRelative * std::max(scale, 1.0)) {
      if (inertia.zero++ == 0) inertia.first_zero = i;
      d[i] = t < 0.0 ? -kZeroPivotRelative : kZeroPivotRelative;  // keeps solve() finite
    } else {
      ++(t > 0.0 ? inertia.positive : inertia.negative);
    }
    dinv[i] = 1.0 / d[i];
  }
  return inertia;
}

void BandedLdlt::solve(double* x) const {
  const int b = b_, w = b + 1;
  const int* first = first_.data();
  for (int i = 0; i < n_; ++i) {  // L y = x
    const double* lrow = l_.data() + static_cast<size_t>(i) * w - i + b;
    double t = x[i];
    for (int j = first[i]; j < i; ++j) t -= lrow[j] * x[j];
    x[i] = t;
  }
  for (int i = 0; i < n_; ++i) x[i] *= dinv_[i];
  for (int i = n_ - 1; i >= 0; --i) {  // L^T x = y: column i of L^T is row i of L
    const double* lrow = l_.data() + static_cast<size_t>(i) * w - i + b;
    const double xi = x[i];
    for (int j = first[i]; j < i; ++j) x[j] -= lrow[j] * xi;
  }
}

void BandedLdlt::multiply(const double* x, double* out) const {
  const int b = b_, w = b + 1;
  const int* first = first_.data();
  std::fill(out, out + n_, 0.0);
  for (int i = 0; i < n_; ++i) {
    const double* arow = a_.data() + static_cast<size_t>(i) * w - i + b;
    double sum = arow[i] * x[i];
    const double xi = x[i];
    for (int j = first[i]; j < i; ++j) {
      sum += arow[j] * x[j];
      out[j] += arow[j] * xi;
    }
    out[i] += sum;
  }
}

}  // namespace inlane
