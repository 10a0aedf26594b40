#include "planner/smoothing/smoother_continuity.hpp"

#include <cmath>

#include "planner/smoothing/smoother_spiral_jet.hpp"
#include "planner/geometry/spiral_basis.hpp"

namespace inlane {

namespace {

constexpr int kDs = SmootherLayout::kDsParam;

std::array<double, SpiralJet::kParams> gather(const SmootherLayout& layout, int segment, const double* x) {
  std::array<double, SpiralJet::kParams> params{};
  const auto index = layout.segment_params(segment);
  for (int a = 0; a < SpiralJet::kParams; ++a) params[a] = x[index[a]];
  return params;
}

int lower(int a, int b) { return a >= b ? a * (a + 1) / 2 + b : b * (b + 1) / 2 + a; }

}  // namespace

SmootherContinuity::SmootherContinuity(const SmootherLayout& layout, SparsityPattern& jacobian,
                                       HessianPatternBuilder& hessian)
    : layout_(layout), jacobian_begin_(jacobian.nonzeros()) {
  for (int k = 0; k < spiral_basis::kQuadratureNodes; ++k)
    basis_[k] = spiral_jet_basis(spiral_basis::unit_quadrature().nodes[k], 0);
  for (int i = 0; i < layout.segments(); ++i) {
    const auto params = layout.segment_params(i);
    for (int row : {layout.continuity_x_row(i), layout.continuity_y_row(i)}) {
      for (int a = 0; a < kParams; ++a) append_entry(jacobian, row, params[a]);
      const bool is_x = row == layout.continuity_x_row(i);
      append_entry(jacobian, row, is_x ? layout.x(i) : layout.y(i));
      append_entry(jacobian, row, is_x ? layout.x(i + 1) : layout.y(i + 1));
    }
    std::array<int, kLowerTriangle> index{};
    for (int a = 0; a < kParams; ++a)
      for (int b = 0; b <= a; ++b) index[lower(a, b)] = hessian.entry(params[a], params[b]);
    hessian_index_.push_back(index);
  }
}

void SmootherContinuity::values(const double* x, double* g) const {
  const auto& rule = spiral_basis::unit_quadrature();
  for (int i = 0; i < layout_.segments(); ++i) {
    const auto params = gather(layout_, i, x);
    double sum_cos = 0.0;
    double sum_sin = 0.0;
    for (int k = 0; k < spiral_basis::kQuadratureNodes; ++k) {
      const double theta = spiral_jet_value(params, basis_[k]);
      sum_cos += rule.weights[k] * std::cos(theta);
      sum_sin += rule.weights[k] * std::sin(theta);
    }
    const double ds = params[kDs];
    g[layout_.continuity_x_row(i)] = x[layout_.x(i + 1)] - x[layout_.x(i)] - ds * sum_cos;
    g[layout_.continuity_y_row(i)] = x[layout_.y(i + 1)] - x[layout_.y(i)] - ds * sum_sin;
  }
}

void SmootherContinuity::jacobian_values(const double* x, double* values) const {
  const auto& rule = spiral_basis::unit_quadrature();
  double* out = values + jacobian_begin_;
  for (int i = 0; i < layout_.segments(); ++i) {
    const auto params = gather(layout_, i, x);
    const double ds = params[kDs];
    std::array<double, kParams> d_x{};  // d(ds * sum w cos theta) / dp
    std::array<double, kParams> d_y{};
    for (int k = 0; k < spiral_basis::kQuadratureNodes; ++k) {
      const SpiralJet jet = spiral_jet(params, basis_[k]);
      const double w = rule.weights[k];
      const double c = std::cos(jet.value);
      const double s = std::sin(jet.value);
      for (int a = 0; a < kParams; ++a) {
        d_x[a] -= w * ds * s * jet.gradient[a];
        d_y[a] += w * ds * c * jet.gradient[a];
      }
      d_x[kDs] += w * c;
      d_y[kDs] += w * s;
    }
    for (int a = 0; a < kParams; ++a) *out++ = -d_x[a];
    *out++ = -1.0;
    *out++ = 1.0;
    for (int a = 0; a < kParams; ++a) *out++ = -d_y[a];
    *out++ = -1.0;
    *out++ = 1.0;
  }
}

void SmootherContinuity::add_hessian(const double* x, const double* lambda, double* values) const {
  // lambda_x * Hess(-F) + lambda_y * Hess(-G) with F, G the cos and sin integrals:
  //   sum_k w_k [u_k (d_a6 g_b + d_b6 g_a + ds H_ab) + ds v_k g_a g_b],
  //   u_k = lambda_x sin - lambda_y cos,  v_k = lambda_x cos + lambda_y sin.
  const auto& rule = spiral_basis::unit_quadrature();
  for (int i = 0; i < layout_.segments(); ++i) {
    const double lx = lambda[layout_.continuity_x_row(i)];
    const double ly = lambda[layout_.continuity_y_row(i)];
    if (lx == 0.0 && ly == 0.0) continue;
    const auto params = gather(layout_, i, x);
    const double ds = params[kDs];
    std::array<double, kLowerTriangle> local{};
    for (int k = 0; k < spiral_basis::kQuadratureNodes; ++k) {
      const SpiralJet jet = spiral_jet(params, basis_[k]);
      const double w = rule.weights[k];
      const double c = std::cos(jet.value);
      const double s = std::sin(jet.value);
      const double u = w * (lx * s - ly * c);
      const double v = w * ds * (lx * c + ly * s);
      const auto& g = jet.gradient;
      for (int a = 0; a < kParams; ++a)
        for (int b = 0; b <= a; ++b) local[lower(a, b)] += v * g[a] * g[b];
      // Entries in the ds row: a == 6 (b <= 6).
      for (int b = 0; b < kParams; ++b) {
        double mixed = ds * jet.hessian_ds[b] + g[b];
        if (b == kDs) mixed += g[kDs];
        local[lower(kDs, b)] += u * mixed;
      }
    }
    const auto& index = hessian_index_[i];
    for (int e = 0; e < kLowerTriangle; ++e) values[index[e]] += local[e];
  }
}

}  // namespace inlane
