#pragma once
// Position continuity of the Phase I spirals, per segment i (DESIGN.md):
//   x_{i+1} - x_i - ds_i * sum_k w_k cos theta_i(xi_k) = 0,   the same with sin for y,
// the plain difference (never squared) with the Gauss-Legendre rule of spiral_basis, so
// the resulting GuideLine reproduces these positions to rounding.
#include <array>
#include <vector>

#include "planner/smoothing/smoother_layout.hpp"
#include "planner/smoothing/smoother_spiral_jet.hpp"
#include "planner/smoothing/smoother_sparsity.hpp"
#include "planner/geometry/spiral_basis.hpp"

namespace inlane {

class SmootherContinuity {
 public:
  SmootherContinuity(const SmootherLayout& layout, SparsityPattern& jacobian, HessianPatternBuilder& hessian);

  void values(const double* x, double* g) const;
  void jacobian_values(const double* x, double* values) const;
  // Adds sum over its rows of lambda_row * Hess g_row.
  void add_hessian(const double* x, const double* lambda, double* values) const;

 private:
  static constexpr int kParams = SmootherLayout::kSegmentParams;
  static constexpr int kLowerTriangle = kParams * (kParams + 1) / 2;
  static constexpr int kEntriesPerRow = kParams + 2;

  SmootherLayout layout_;
  int jacobian_begin_ = 0;  // per segment: x row (7 params, x_i, x_{i+1}), then y row
  std::vector<std::array<int, kLowerTriangle>> hessian_index_;
  std::array<SpiralJetBasis, spiral_basis::kQuadratureNodes> basis_;  // theta at the rule's nodes
};

}  // namespace inlane
