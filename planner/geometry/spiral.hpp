#pragma once
// A quintic polynomial spiral: heading theta(s) on [0, length] is the quintic Hermite
// interpolant of (theta, kappa, dkappa) at both ends (paper, Phase I).
#include <array>
#include <utility>

namespace inlane {

struct SpiralEnd {
  double theta = 0.0;
  double kappa = 0.0;
  double dkappa = 0.0;
};

class QuinticSpiral {
 public:
  QuinticSpiral() = default;
  // length > 0 and all values finite; throws std::invalid_argument otherwise.
  QuinticSpiral(const SpiralEnd& start, const SpiralEnd& end, double length);

  double length() const { return length_; }
  double theta(double s) const;
  double kappa(double s) const;
  double dkappa(double s) const;
  double d2kappa(double s) const;
  // (integral of cos theta, integral of sin theta) over [0, s], Gauss-Legendre
  // (spiral_basis::kQuadratureNodes nodes, the smoother's own rule).
  std::pair<double, double> displacement(double s) const;
  // theta(s) = sum_j c_j s^j
  const std::array<double, 6>& coefficients() const { return c_; }

 private:
  std::array<double, 6> c_{};
  double length_ = 0.0;
};

}  // namespace inlane
