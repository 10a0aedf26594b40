#include "planner/geometry/spiral_basis.hpp"

#include <boost/math/quadrature/gauss.hpp>

namespace inlane::spiral_basis {

namespace {

// Standard quintic Hermite basis, coefficients of xi^0..xi^5.
constexpr std::array<std::array<double, 6>, kBasisCount> kHermite = {{
    {1.0, 0.0, 0.0, -10.0, 15.0, -6.0},
    {0.0, 1.0, 0.0, -6.0, 8.0, -3.0},
    {0.0, 0.0, 0.5, -1.5, 1.5, -0.5},
    {0.0, 0.0, 0.0, 10.0, -15.0, 6.0},
    {0.0, 0.0, 0.0, -4.0, 7.0, -3.0},
    {0.0, 0.0, 0.0, 0.5, -1.0, 0.5},
}};

QuadratureRule make_rule() {
  using Rule = boost::math::quadrature::gauss<double, kQuadratureNodes>;
  const auto& abscissa = Rule::abscissa();
  const auto& weights = Rule::weights();
  // Boost stores the non-negative half of the symmetric rule on [-1, 1].
  QuadratureRule rule;
  int k = 0;
  for (std::size_t i = 0; i < abscissa.size(); ++i) {
    const double t = abscissa[i];
    const double w = weights[i];
    if (t == 0.0) {
      rule.nodes[k] = 0.5;
      rule.weights[k++] = 0.5 * w;
      continue;
    }
    rule.nodes[k] = 0.5 * (1.0 - t);
    rule.weights[k++] = 0.5 * w;
    rule.nodes[k] = 0.5 * (1.0 + t);
    rule.weights[k++] = 0.5 * w;
  }
  return rule;
}

}  // namespace

const std::array<double, 6>& hermite_coefficients(int a) { return kHermite[a]; }

double hermite(int a, int r, double xi) {
  const auto& c = kHermite[a];
  double value = 0.0;
  for (int j = 5; j >= r; --j) {
    double factor = 1.0;  // j! / (j - r)!
    for (int q = 0; q < r; ++q) factor *= (j - q);
    value = value * xi + factor * c[j];
  }
  return value;
}

const QuadratureRule& unit_quadrature() {
  static const QuadratureRule rule = make_rule();
  return rule;
}

}  // namespace inlane::spiral_basis
