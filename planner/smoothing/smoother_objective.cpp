#include "planner/smoothing/smoother_objective.hpp"

#include "planner/smoothing/smoother_spiral_jet.hpp"

#include <utility>

namespace inlane {

namespace {

int lower(int a, int b) { return a >= b ? a * (a + 1) / 2 + b : b * (b + 1) / 2 + a; }

std::array<double, SpiralJet::kParams> gather(const SmootherLayout& layout, int segment, const double* x) {
  std::array<double, SpiralJet::kParams> params{};
  const auto index = layout.segment_params(segment);
  for (int a = 0; a < SpiralJet::kParams; ++a) params[a] = x[index[a]];
  return params;
}

}  // namespace

SmootherObjective::SmootherObjective(const SmootherLayout& layout, const SmootherWeights& weights,
                                     HessianPatternBuilder& hessian, std::vector<double> segment_scale)
    : layout_(layout), weights_(weights), segment_scale_(std::move(segment_scale)),
      order_weight_{0.0, weights.kappa, weights.dkappa, weights.d2kappa} {
  if (segment_scale_.empty()) segment_scale_.assign(layout.segments(), 1.0);
  for (int j = 1; j <= weights.internal_points; ++j)
    for (int order = 1; order <= 3; ++order)
      if (order_weight_[order] != 0.0)
        terms_.push_back({spiral_jet_basis(static_cast<double>(j) / (weights.internal_points + 1), order),
                          order_weight_[order]});
  for (int i = 0; i < layout.segments(); ++i) {
    const auto params = layout.segment_params(i);
    std::array<int, kLowerTriangle> index{};
    for (int a = 0; a < kParams; ++a)
      for (int b = 0; b <= a; ++b) index[lower(a, b)] = hessian.entry(params[a], params[b]);
    hessian_index_.push_back(index);
  }
}

double SmootherObjective::value(const double* x) const {
  double total = 0.0;
  for (int i = 0; i < layout_.segments(); ++i) {
    const auto params = gather(layout_, i, x);
    total += weights_.length * params[SmootherLayout::kDsParam];
    for (const Term& term : terms_) {
      const double q = spiral_jet_value(params, term.basis);
      total += segment_scale_[i] * term.weight * q * q;
    }
  }
  return total;
}

void SmootherObjective::gradient(const double* x, double* gradient) const {
  for (int v = 0; v < layout_.variables(); ++v) gradient[v] = 0.0;
  for (int i = 0; i < layout_.segments(); ++i) {
    const auto params = gather(layout_, i, x);
    const auto index = layout_.segment_params(i);
    gradient[index[SmootherLayout::kDsParam]] += weights_.length;
    for (const Term& term : terms_) {
      const SpiralJet jet = spiral_jet(params, term.basis);
      const double scale = 2.0 * segment_scale_[i] * term.weight * jet.value;
      for (int a = 0; a < kParams; ++a) gradient[index[a]] += scale * jet.gradient[a];
    }
  }
}

void SmootherObjective::add_hessian(const double* x, double sigma, double* values) const {
  if (sigma == 0.0) return;
  for (int i = 0; i < layout_.segments(); ++i) {
    const auto params = gather(layout_, i, x);
    std::array<double, kLowerTriangle> local{};
    for (const Term& term : terms_) {
      // Hess (w q^2) = 2 w (grad q grad q^T + q Hess q); Hess q lives in the ds row.
      const SpiralJet jet = spiral_jet(params, term.basis);
      const double w = 2.0 * sigma * segment_scale_[i] * term.weight;
      for (int a = 0; a < kParams; ++a)
        for (int b = 0; b <= a; ++b) local[lower(a, b)] += w * jet.gradient[a] * jet.gradient[b];
      for (int b = 0; b < kParams; ++b) local[lower(SmootherLayout::kDsParam, b)] += w * jet.value * jet.hessian_ds[b];
    }
    const auto& index = hessian_index_[i];
    for (int e = 0; e < kLowerTriangle; ++e) values[index[e]] += local[e];
  }
}

}  // namespace inlane
