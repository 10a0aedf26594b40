#include "planner/solvers/stagewise/banded_ldlt.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace inlane {
namespace {

// A pivot this small relative to its column's size is taken as zero (singular matrix).
constexpr double kZeroPivotRelative = 1e-14;

}  // namespace

BandedLdlt::BandedLdlt(int size, int half_bandwidth)
    : n_(size), b_(half_bandwidth), a_(static_cast<size_t>(size) * (half_bandwidth + 1), 0.0),
      l_(a_.size(), 0.0), d_(size, 0.0), work_(half_bandwidth + 1, 0.0) {
  if (size < 1 || half_bandwidth < 0) throw std::invalid_argument("banded ldlt: needs size >= 1, bandwidth >= 0");
}

void BandedLdlt::set_zero() { std::fill(a_.begin(), a_.end(), 0.0); }

// Row-oriented (left-looking): row i of L from rows i-b..i-1 already done.
Inertia BandedLdlt::factor() {
  Inertia inertia;
  const int w = b_ + 1;
  for (int i = 0; i < n_; ++i) {
    const int j0 = std::max(0, i - b_);
    const double* arow = &a_[static_cast<size_t>(i) * w];
    double* lrow = &l_[static_cast<size_t>(i) * w];
    double scale = 0.0;
    for (int j = j0; j <= i; ++j) {
      double t = arow[j - i + b_];
      scale = std::max(scale, std::abs(t));
      // sum over k in [max(j0, j - b), j): L(i,k) D(k) L(j,k); work holds L(i,k) D(k)
      const double* ljrow = &l_[static_cast<size_t>(j) * w];
      const int k0 = std::max(j0, j - b_);
      for (int k = k0; k < j; ++k) t -= work_[k - i + b_] * ljrow[k - j + b_];
      if (j < i) {
        lrow[j - i + b_] = t / d_[j];
        work_[j - i + b_] = t;  // L(i,j) D(j)
      } else {
        d_[i] = t;
      }
    }
    if (std::abs(d_[i]) <= kZeroPivotRelative * std::max(scale, 1.0)) {
      ++inertia.zero;
      d_[i] = d_[i] < 0.0 ? -kZeroPivotRelative : kZeroPivotRelative;  // keeps solve() finite
    } else if (d_[i] > 0.0) {
      ++inertia.positive;
    } else {
      ++inertia.negative;
    }
  }
  return inertia;
}

void BandedLdlt::solve(double* x) const {
  const int w = b_ + 1;
  for (int i = 0; i < n_; ++i) {  // L y = x
    const double* lrow = &l_[static_cast<size_t>(i) * w];
    double t = x[i];
    for (int j = std::max(0, i - b_); j < i; ++j) t -= lrow[j - i + b_] * x[j];
    x[i] = t;
  }
  for (int i = 0; i < n_; ++i) x[i] /= d_[i];
  for (int i = n_ - 1; i >= 0; --i) {  // L^T x = y: column i of L^T is row i of L
    const double* lrow = &l_[static_cast<size_t>(i) * w];
    const double xi = x[i];
    for (int j = std::max(0, i - b_); j < i; ++j) x[j] -= lrow[j - i + b_] * xi;
  }
}

void BandedLdlt::multiply(const double* x, double* out) const {
  const int w = b_ + 1;
  std::fill(out, out + n_, 0.0);
  for (int i = 0; i < n_; ++i) {
    const double* arow = &a_[static_cast<size_t>(i) * w];
    out[i] += arow[b_] * x[i];
    for (int j = std::max(0, i - b_); j < i; ++j) {
      out[i] += arow[j - i + b_] * x[j];
      out[j] += arow[j - i + b_] * x[i];
    }
  }
}

}  // namespace inlane
