#include "planner/smoothing/smoother_spiral_jet.hpp"

#include "planner/geometry/spiral_basis.hpp"

namespace inlane {

namespace {

// ds^e for small integer e (ds > 0), cheaper and exact compared with std::pow.
double integer_power(double ds, int e) {
  double result = 1.0;
  const double base = e < 0 ? 1.0 / ds : ds;
  for (int k = 0; k < (e < 0 ? -e : e); ++k) result *= base;
  return result;
}

// ds^(j - r - 2), j = 0..4: every power a jet of order r needs (exponents e - 2 .. e for
// e = kLengthPower - r in -r .. 2 - r).
std::array<double, 5> powers(double ds, int r) {
  std::array<double, 5> p{};
  p[0] = integer_power(ds, -r - 2);
  for (int j = 1; j < 5; ++j) p[j] = p[j - 1] * ds;
  return p;
}

}  // namespace

SpiralJetBasis spiral_jet_basis(double xi, int derivative_order) {
  SpiralJetBasis basis;
  basis.derivative_order = derivative_order;
  for (int a = 0; a < spiral_basis::kBasisCount; ++a) basis.alpha[a] = spiral_basis::hermite(a, derivative_order, xi);
  return basis;
}

SpiralJet spiral_jet(const std::array<double, SpiralJet::kParams>& params, const SpiralJetBasis& basis) {
  const int r = basis.derivative_order;
  const auto p = powers(params[SmootherLayout::kDsParam], r);
  SpiralJet jet;
  double d_ds = 0.0;
  double d2_ds2 = 0.0;
  for (int a = 0; a < spiral_basis::kBasisCount; ++a) {
    const int e = spiral_basis::kLengthPower[a] - r;
    const double alpha = basis.alpha[a];
    const double power = p[e + r + 2];  // ds^e and its ds-derivatives
    const double power_1 = e * p[e + r + 1];
    const double power_2 = e * (e - 1) * p[e + r];
    jet.value += alpha * power * params[a];
    jet.gradient[a] = alpha * power;
    jet.hessian_ds[a] = alpha * power_1;
    d_ds += alpha * power_1 * params[a];
    d2_ds2 += alpha * power_2 * params[a];
  }
  jet.gradient[SmootherLayout::kDsParam] = d_ds;
  jet.hessian_ds[SmootherLayout::kDsParam] = d2_ds2;
  return jet;
}

double spiral_jet_value(const std::array<double, SpiralJet::kParams>& params, const SpiralJetBasis& basis) {
  const int r = basis.derivative_order;
  const auto p = powers(params[SmootherLayout::kDsParam], r);
  double value = 0.0;
  for (int a = 0; a < spiral_basis::kBasisCount; ++a)
    value += basis.alpha[a] * p[spiral_basis::kLengthPower[a] + 2] * params[a];
  return value;
}

}  // namespace inlane
