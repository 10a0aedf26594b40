#pragma once
// Phase I objective (paper, Phase I):
//   w_length * sum ds + sum over m equally spaced internal points of every segment of
//   w_kappa kappa^2 + w_dkappa dkappa^2 + w_d2kappa d2kappa^2,
// each segment's curvature terms times its chord / mean chord (1 for evenly spaced
// knots; on uneven ones the sum then approximates the integral). The knot anchor term
// is a separate piece (smoother_anchor.hpp).
#include <array>
#include <vector>

#include "planner/smoothing/smoother_layout.hpp"
#include "planner/smoothing/smoother_spiral_jet.hpp"
#include "planner/smoothing/smoother_sparsity.hpp"

namespace inlane {

// Defaults chosen on the paper's U-turn and 108 deg bend (tests/unit/planner/smoother_test.cpp):
// curvature within 10% of the arc's and Ipopt in 8-11 iterations. They apply in the
// solver's frame (smoother_frame.hpp), i.e. as if knots were 150 m / 16 apart.
// anchor = 0 gives exactly the paper's objective.
struct SmootherWeights {
  double length = 1.0;
  double kappa = 1.0;
  double dkappa = 3000.0;
  double d2kappa = 1e4;
  double anchor = 1.0;      // per m^2 of knot displacement (smoother_anchor.hpp)
  int internal_points = 5;  // m per segment
};

class SmootherObjective {
 public:
  // segment_scale: a constant factor per segment on its curvature terms (empty: all 1).
  SmootherObjective(const SmootherLayout& layout, const SmootherWeights& weights, HessianPatternBuilder& hessian,
                    std::vector<double> segment_scale = {});

  double value(const double* x) const;
  void gradient(const double* x, double* gradient) const;  // overwrites all entries
  void add_hessian(const double* x, double sigma, double* values) const;

 private:
  static constexpr int kParams = SmootherLayout::kSegmentParams;
  static constexpr int kLowerTriangle = kParams * (kParams + 1) / 2;

  SmootherLayout layout_;
  SmootherWeights weights_;
  // The basis at each internal point for each weighted order (kappa, dkappa, d2kappa),
  // with that order's weight.
  struct Term {
    SpiralJetBasis basis;
    double weight = 0.0;
  };
  std::vector<Term> terms_;
  std::vector<double> segment_scale_;
  std::array<double, 4> order_weight_{};  // by derivative order of theta: 1 kappa, 2 dkappa, 3 d2kappa
  std::vector<std::array<int, kLowerTriangle>> hessian_index_;
};

}  // namespace inlane
