#pragma once
// One spiral quantity at a fixed xi in [0, 1] of a segment (heading, curvature or a
// curvature derivative), with its exact first and second derivatives in the segment's
// seven parameters p = (theta0, kappa0, dkappa0, theta1, kappa1, dkappa1, ds).
//
// The r-th s-derivative of theta is q = sum_a H_a^(r)(xi) ds^(e_a - r) p_a with
// e = (0, 1, 2, 0, 1, 2): linear in the end values, a power of ds each. So its Hessian
// is nonzero only in the ds row/column.
#include <array>

#include "planner/smoothing/smoother_layout.hpp"

namespace inlane {

struct SpiralJet {
  static constexpr int kParams = SmootherLayout::kSegmentParams;
  double value = 0.0;
  std::array<double, kParams> gradient{};
  // d2q / (dp_a dds) for a < 6; entry 6 is d2q / dds2. All other second derivatives are 0.
  std::array<double, kParams> hessian_ds{};

  // Full Hessian entry (symmetric).
  double hessian(int a, int b) const {
    if (a == SmootherLayout::kDsParam) return hessian_ds[b];
    if (b == SmootherLayout::kDsParam) return hessian_ds[a];
    return 0.0;
  }
};

// The Hermite basis at one xi for one derivative order (0 theta, 1 kappa, 2 dkappa,
// 3 d2kappa): the smoother evaluates jets at a fixed set of xi, so it computes these once.
struct SpiralJetBasis {
  std::array<double, 6> alpha{};  // H_a^(r)(xi)
  int derivative_order = 0;
};
SpiralJetBasis spiral_jet_basis(double xi, int derivative_order);

SpiralJet spiral_jet(const std::array<double, SpiralJet::kParams>& params, const SpiralJetBasis& basis);
// The value alone (no derivatives).
double spiral_jet_value(const std::array<double, SpiralJet::kParams>& params, const SpiralJetBasis& basis);

inline SpiralJet spiral_jet(const std::array<double, SpiralJet::kParams>& params, double xi, int derivative_order) {
  return spiral_jet(params, spiral_jet_basis(xi, derivative_order));
}

}  // namespace inlane
