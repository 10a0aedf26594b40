#pragma once
// Quintic Hermite basis on xi in [0, 1] and the Gauss-Legendre rule shared by the
// spiral (positions by quadrature) and the smoother (continuity constraints), so that
// the guide line reproduces the smoother's constraints to rounding.
//
// theta(xi) = H0 theta0 + H1 L kappa0 + H2 L^2 dkappa0 + H3 theta1 + H4 L kappa1 + H5 L^2 dkappa1
#include <array>

namespace inlane::spiral_basis {

constexpr int kBasisCount = 6;
// Power of the length L multiplying each end value in theta(xi): theta, kappa, dkappa.
constexpr std::array<int, kBasisCount> kLengthPower = {0, 1, 2, 0, 1, 2};

// r-th derivative (0..3) in xi of basis a at xi.
double hermite(int a, int r, double xi);

// Coefficients of basis a as a polynomial in xi (xi^0 .. xi^5).
const std::array<double, 6>& hermite_coefficients(int a);

// Gauss-Legendre rule mapped to [0, 1] (weights sum to 1).
constexpr int kQuadratureNodes = 10;
struct QuadratureRule {
  std::array<double, kQuadratureNodes> nodes{};
  std::array<double, kQuadratureNodes> weights{};
};
const QuadratureRule& unit_quadrature();

}  // namespace inlane::spiral_basis
