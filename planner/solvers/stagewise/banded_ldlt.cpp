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
      l_(a_.size(), 0.0), d_(size, 0.0), dinv_(size, 0.0), work_(half_bandwidth + 1, 0.0) {
  if (size < 1 || half_bandwidth < 0) throw std::invalid_argument("banded ldlt: needs size >= 1, bandwidth >= 0");
}

void BandedLdlt::set_zero() { std::fill(a_.begin(), a_.end(), 0.0); }

namespace {

// Row-oriented (left-looking): row i of L from rows i-b..i-1 already done. kB > 0 fixes
// the bandwidth at compile time (the loops then unroll); 0 takes b at run time.
template <int kB>
Inertia factor_band(int n, int b_runtime, const double* a, double* l, double* d, double* dinv, double* work) {
  const int b = kB > 0 ? kB : b_runtime;
  const int w = b + 1;
  Inertia inertia;
  for (int i = 0; i < n; ++i) {
    const int j0 = std::max(0, i - b);
    const double* arow = a + static_cast<size_t>(i) * w;
    double* lrow = l + static_cast<size_t>(i) * w;
    double scale = 0.0;
    for (int j = j0; j <= i; ++j) {
      double t = arow[j - i + b];
      scale = std::max(scale, std::abs(t));
      // sum over k in [j0, j): L(i,k) D(k) L(j,k), with work holding L(i,k) D(k)
      const double* ljrow = l + static_cast<size_t>(j) * w;
      for (int k = j0; k < j; ++k) t -= work[k - i + b] * ljrow[k - j + b];
      if (j < i) {
        lrow[j - i + b] = t * dinv[j];  // a division per entry would cost more than the rest
        work[j - i + b] = t;  // L(i,j) D(j)
      } else {
        d[i] = t;
      }
    }
    if (std::abs(d[i]) <= kZeroPivotRelative * std::max(scale, 1.0)) {
      if (inertia.zero++ == 0) inertia.first_zero = i;
      d[i] = d[i] < 0.0 ? -kZeroPivotRelative : kZeroPivotRelative;  // keeps solve() finite
    } else {
      ++(d[i] > 0.0 ? inertia.positive : inertia.negative);
    }
    dinv[i] = 1.0 / d[i];
  }
  return inertia;
}

}  // namespace

Inertia BandedLdlt::factor() {
  double* l = l_.data();
  double* d = d_.data();
  double* dinv = dinv_.data();
  double* work = work_.data();
  switch (b_) {
    case 8: return factor_band<8>(n_, b_, a_.data(), l, d, dinv, work);
    case 12: return factor_band<12>(n_, b_, a_.data(), l, d, dinv, work);
    case 16: return factor_band<16>(n_, b_, a_.data(), l, d, dinv, work);
    default: return factor_band<0>(n_, b_, a_.data(), l, d, dinv, work);
  }
}

void BandedLdlt::solve(double* x) const {
  const int w = b_ + 1;
  for (int i = 0; i < n_; ++i) {  // L y = x
    const double* lrow = &l_[static_cast<size_t>(i) * w];
    double t = x[i];
    for (int j = std::max(0, i - b_); j < i; ++j) t -= lrow[j - i + b_] * x[j];
    x[i] = t;
  }
  for (int i = 0; i < n_; ++i) x[i] *= dinv_[i];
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
