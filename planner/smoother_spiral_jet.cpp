#include "planner/smoother_spiral_jet.hpp"

#include "planner/spiral_basis.hpp"

namespace inlane {

namespace {

// ds^e for small integer e (ds > 0), cheaper and exact compared with std::pow.
double integer_power(double ds, int e) {
  double result = 1.0;
  const double base = e < 0 ? 1.0 / ds : ds;
  for (int k = 0; k < (e < 0 ? -e : e); ++k) result *= base;
  return result;
}

}  // namespace

SpiralJet spiral_jet(const std::array<double, SpiralJet::kParams>& params, double xi, int derivative_order) {
  const double ds = params[SmootherLayout::kDsParam];
  SpiralJet jet;
  double d_ds = 0.0;
  double d2_ds2 = 0.0;
  for (int a = 0; a < spiral_basis::kBasisCount; ++a) {
    const int e = spiral_basis::kLengthPower[a] - derivative_order;
    const double alpha = spiral_basis::hermite(a, derivative_order, xi);
    const double power = integer_power(ds, e);  // ds^e and its ds-derivatives
    const double power_1 = e * integer_power(ds, e - 1);
    const double power_2 = e * (e - 1) * integer_power(ds, e - 2);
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

}  // namespace inlane
