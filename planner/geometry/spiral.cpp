#include "planner/geometry/spiral.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "planner/geometry/spiral_basis.hpp"

namespace inlane {

namespace {

void require_finite(double value, const char* field) {
  if (!std::isfinite(value)) throw std::invalid_argument(std::string("QuinticSpiral: ") + field + " is not finite");
}

}  // namespace

QuinticSpiral::QuinticSpiral(const SpiralEnd& start, const SpiralEnd& end, double length) : length_(length) {
  require_finite(start.theta, "start.theta");
  require_finite(start.kappa, "start.kappa");
  require_finite(start.dkappa, "start.dkappa");
  require_finite(end.theta, "end.theta");
  require_finite(end.kappa, "end.kappa");
  require_finite(end.dkappa, "end.dkappa");
  if (!(length > 0.0) || !std::isfinite(length))
    throw std::invalid_argument("QuinticSpiral: length must be finite and > 0, got " + std::to_string(length));
  // Hermite data in xi = s / length: derivatives in xi carry powers of the length.
  const double l2 = length * length;
  const std::array<double, 6> data = {start.theta, length * start.kappa, l2 * start.dkappa,
                                      end.theta,   length * end.kappa,   l2 * end.dkappa};
  double scale = 1.0;  // 1 / length^j turns xi^j into s^j
  for (int j = 0; j < 6; ++j) {
    double b = 0.0;
    for (int a = 0; a < spiral_basis::kBasisCount; ++a) b += data[a] * spiral_basis::hermite_coefficients(a)[j];
    c_[j] = b * scale;
    scale /= length;
  }
}

double QuinticSpiral::theta(double s) const {
  return ((((c_[5] * s + c_[4]) * s + c_[3]) * s + c_[2]) * s + c_[1]) * s + c_[0];
}

double QuinticSpiral::kappa(double s) const {
  return (((5.0 * c_[5] * s + 4.0 * c_[4]) * s + 3.0 * c_[3]) * s + 2.0 * c_[2]) * s + c_[1];
}

double QuinticSpiral::dkappa(double s) const {
  return ((20.0 * c_[5] * s + 12.0 * c_[4]) * s + 6.0 * c_[3]) * s + 2.0 * c_[2];
}

double QuinticSpiral::d2kappa(double s) const { return (60.0 * c_[5] * s + 24.0 * c_[4]) * s + 6.0 * c_[3]; }

std::pair<double, double> QuinticSpiral::displacement(double s) const {
  const auto& rule = spiral_basis::unit_quadrature();
  double dx = 0.0;
  double dy = 0.0;
  for (int k = 0; k < spiral_basis::kQuadratureNodes; ++k) {
    const double t = theta(rule.nodes[k] * s);
    dx += rule.weights[k] * std::cos(t);
    dy += rule.weights[k] * std::sin(t);
  }
  return {dx * s, dy * s};
}

}  // namespace inlane
