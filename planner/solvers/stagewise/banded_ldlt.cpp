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
// the bandwidth at compile time: rows past the first b then have loops of fixed trip
// counts, which the compiler unrolls (half the instructions of a warm replan's
// factorisations); 0 takes b at run time. The same operations in the same order either
// way, so the factor is bitwise the same.
template <int kB>
Inertia factor_band(int n, int b_runtime, const double* a, double* l, double* d, double* dinv, double* work) {
  const int b = kB > 0 ? kB : b_runtime;
  const int w = b + 1;
  Inertia inertia;
  const auto pivot = [&](int i, double scale) {
    if (std::abs(d[i]) <= kZeroPivotRelative * std::max(scale, 1.0)) {
      if (inertia.zero++ == 0) inertia.first_zero = i;
      d[i] = d[i] < 0.0 ? -kZeroPivotRelative : kZeroPivotRelative;  // keeps solve() finite
    } else {
      ++(d[i] > 0.0 ? inertia.positive : inertia.negative);
    }
    dinv[i] = 1.0 / d[i];
  };
  for (int i = 0; i < n; ++i) {
    const int j0 = std::max(0, i - b);
    const double* arow = a + static_cast<size_t>(i) * w;
    double* lrow = l + static_cast<size_t>(i) * w;
    double scale = 0.0;
    if (kB > 0 && i >= kB) {  // full band: j = i - kB + jj, k = i - kB + kk
      for (int jj = 0; jj < kB; ++jj) {
        double t = arow[jj];
        scale = std::max(scale, std::abs(t));
        const double* ljrow = l + static_cast<size_t>(i - kB + jj) * w;
        for (int kk = 0; kk < jj; ++kk) t -= work[kk] * ljrow[kk - jj + kB];
        lrow[jj] = t * dinv[i - kB + jj];
        work[jj] = t;
      }
      double t = arow[kB];
      scale = std::max(scale, std::abs(t));
      for (int kk = 0; kk < kB; ++kk) t -= work[kk] * lrow[kk];
      d[i] = t;
      pivot(i, scale);
      continue;
    }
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
    pivot(i, scale);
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

namespace {

// The triangular solves, kB > 0: the bandwidth fixed at compile time (as factor_band).
template <int kB>
void solve_band(int n, int b_runtime, const double* l, const double* dinv, double* x) {
  const int b = kB > 0 ? kB : b_runtime;
  const int w = b + 1;
  for (int i = 0; i < n; ++i) {  // L y = x
    const double* lrow = l + static_cast<size_t>(i) * w;
    double t = x[i];
    if (kB > 0 && i >= kB) {
      for (int jj = 0; jj < kB; ++jj) t -= lrow[jj] * x[i - kB + jj];
    } else {
      for (int j = std::max(0, i - b); j < i; ++j) t -= lrow[j - i + b] * x[j];
    }
    x[i] = t;
  }
  for (int i = 0; i < n; ++i) x[i] *= dinv[i];
  for (int i = n - 1; i >= 0; --i) {  // L^T x = y: column i of L^T is row i of L
    const double* lrow = l + static_cast<size_t>(i) * w;
    const double xi = x[i];
    if (kB > 0 && i >= kB) {
      for (int jj = 0; jj < kB; ++jj) x[i - kB + jj] -= lrow[jj] * xi;
    } else {
      for (int j = std::max(0, i - b); j < i; ++j) x[j] -= lrow[j - i + b] * xi;
    }
  }
}

}  // namespace

void BandedLdlt::solve(double* x) const {
  switch (b_) {
    case 8: return solve_band<8>(n_, b_, l_.data(), dinv_.data(), x);
    case 12: return solve_band<12>(n_, b_, l_.data(), dinv_.data(), x);
    case 16: return solve_band<16>(n_, b_, l_.data(), dinv_.data(), x);
    default: return solve_band<0>(n_, b_, l_.data(), dinv_.data(), x);
  }
}

namespace {

template <int kB>
void multiply_band(int n, int b_runtime, const double* a, const double* x, double* out) {
  const int b = kB > 0 ? kB : b_runtime;
  const int w = b + 1;
  std::fill(out, out + n, 0.0);
  for (int i = 0; i < n; ++i) {
    const double* arow = a + static_cast<size_t>(i) * w;
    out[i] += arow[b] * x[i];
    if (kB > 0 && i >= kB) {
      for (int jj = 0; jj < kB; ++jj) {
        out[i] += arow[jj] * x[i - kB + jj];
        out[i - kB + jj] += arow[jj] * x[i];
      }
      continue;
    }
    for (int j = std::max(0, i - b); j < i; ++j) {
      out[i] += arow[j - i + b] * x[j];
      out[j] += arow[j - i + b] * x[i];
    }
  }
}

}  // namespace

void BandedLdlt::multiply(const double* x, double* out) const {
  switch (b_) {
    case 8: return multiply_band<8>(n_, b_, a_.data(), x, out);
    case 12: return multiply_band<12>(n_, b_, a_.data(), x, out);
    case 16: return multiply_band<16>(n_, b_, a_.data(), x, out);
    default: return multiply_band<0>(n_, b_, a_.data(), x, out);
  }
}

}  // namespace inlane
