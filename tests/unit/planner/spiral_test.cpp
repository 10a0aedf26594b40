// QuinticSpiral: Hermite end conditions, closed-form derivatives, quadrature positions.
#include "planner/geometry/spiral.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "planner/geometry/spiral_basis.hpp"

namespace inlane {
namespace {

constexpr double kTight = 1e-9;

TEST(SpiralBasis, HermiteEndConditions) {
  // Basis a carries derivative (a % 3) at end (a / 3): value 1 there, 0 for the others.
  for (int a = 0; a < spiral_basis::kBasisCount; ++a) {
    for (int r = 0; r < 3; ++r) {
      const double at0 = spiral_basis::hermite(a, r, 0.0);
      const double at1 = spiral_basis::hermite(a, r, 1.0);
      EXPECT_NEAR(at0, (a < 3 && a == r) ? 1.0 : 0.0, kTight) << "a=" << a << " r=" << r;
      EXPECT_NEAR(at1, (a >= 3 && a - 3 == r) ? 1.0 : 0.0, kTight) << "a=" << a << " r=" << r;
    }
  }
}

TEST(SpiralBasis, QuadratureIntegratesPolynomialsExactly) {
  const auto& rule = spiral_basis::unit_quadrature();
  double weight_sum = 0.0;
  for (double w : rule.weights) weight_sum += w;
  EXPECT_NEAR(weight_sum, 1.0, 1e-14);
  for (int degree = 0; degree < 2 * spiral_basis::kQuadratureNodes; ++degree) {
    double integral = 0.0;
    for (int k = 0; k < spiral_basis::kQuadratureNodes; ++k) integral += rule.weights[k] * std::pow(rule.nodes[k], degree);
    EXPECT_NEAR(integral, 1.0 / (degree + 1), 1e-13) << "degree " << degree;
  }
}

TEST(QuinticSpiral, MeetsEndValues) {
  const SpiralEnd start{0.3, -0.05, 0.01};
  const SpiralEnd end{1.1, 0.12, -0.02};
  const double length = 12.5;
  const QuinticSpiral spiral(start, end, length);
  EXPECT_NEAR(spiral.theta(0.0), start.theta, kTight);
  EXPECT_NEAR(spiral.kappa(0.0), start.kappa, kTight);
  EXPECT_NEAR(spiral.dkappa(0.0), start.dkappa, kTight);
  EXPECT_NEAR(spiral.theta(length), end.theta, kTight);
  EXPECT_NEAR(spiral.kappa(length), end.kappa, kTight);
  EXPECT_NEAR(spiral.dkappa(length), end.dkappa, kTight);
  EXPECT_DOUBLE_EQ(spiral.length(), length);
}

TEST(QuinticSpiral, DerivativesMatchFiniteDifferences) {
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const double length = 1.0 + 20.0 * (value(generator) + 1.0);
    const QuinticSpiral spiral({value(generator), 0.2 * value(generator), 0.05 * value(generator)},
                               {value(generator), 0.2 * value(generator), 0.05 * value(generator)}, length);
    const double h = 1e-5 * length;
    for (double fraction : {0.1, 0.37, 0.5, 0.81}) {
      const double s = fraction * length;
      EXPECT_NEAR(spiral.kappa(s), (spiral.theta(s + h) - spiral.theta(s - h)) / (2 * h), 1e-7);
      EXPECT_NEAR(spiral.dkappa(s), (spiral.kappa(s + h) - spiral.kappa(s - h)) / (2 * h), 1e-7);
      EXPECT_NEAR(spiral.d2kappa(s), (spiral.dkappa(s + h) - spiral.dkappa(s - h)) / (2 * h), 1e-7);
    }
  }
}

TEST(QuinticSpiral, ConstantCurvatureIsACircleArc) {
  const double radius = 15.0;
  const double length = 20.0;
  const double theta0 = 0.4;
  const QuinticSpiral spiral({theta0, 1.0 / radius, 0.0}, {theta0 + length / radius, 1.0 / radius, 0.0}, length);
  for (double s : {0.0, 3.0, 10.0, 17.5, 20.0}) {
    EXPECT_NEAR(spiral.kappa(s), 1.0 / radius, kTight);
    EXPECT_NEAR(spiral.dkappa(s), 0.0, kTight);
    const auto [dx, dy] = spiral.displacement(s);
    // Chord of a circle from heading theta0, turning by s / radius.
    const double phi = s / radius;
    EXPECT_NEAR(dx, radius * (std::sin(theta0 + phi) - std::sin(theta0)), 1e-10);
    EXPECT_NEAR(dy, radius * (std::cos(theta0) - std::cos(theta0 + phi)), 1e-10);
  }
}

TEST(QuinticSpiral, StraightHasZeroCurvature) {
  const QuinticSpiral spiral({-2.0, 0.0, 0.0}, {-2.0, 0.0, 0.0}, 30.0);
  for (double s : {0.0, 7.0, 30.0}) {
    EXPECT_EQ(spiral.kappa(s), 0.0);
    const auto [dx, dy] = spiral.displacement(s);
    EXPECT_NEAR(dx, s * std::cos(-2.0), 1e-12);
    EXPECT_NEAR(dy, s * std::sin(-2.0), 1e-12);
  }
}

TEST(QuinticSpiral, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(QuinticSpiral({0, 0, 0}, {0, 0, 0}, 0.0), std::invalid_argument);
  EXPECT_THROW(QuinticSpiral({0, 0, 0}, {0, 0, 0}, -1.0), std::invalid_argument);
  EXPECT_THROW(QuinticSpiral({0, 0, 0}, {0, 0, 0}, nan), std::invalid_argument);
  EXPECT_THROW(QuinticSpiral({0, 0, 0}, {0, 0, 0}, inf), std::invalid_argument);
  EXPECT_THROW(QuinticSpiral({nan, 0, 0}, {0, 0, 0}, 1.0), std::invalid_argument);
  EXPECT_THROW(QuinticSpiral({0, 0, 0}, {0, inf, 0}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace inlane
