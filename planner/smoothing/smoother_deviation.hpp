#pragma once
// Each knot stays within a disc of radius max_deviation around its input (DESIGN.md:
// a disc, not a box), written scaled: ((x - x^)^2 + (y - y^)^2) / r^2 <= 1.
#include <vector>

#include "planner/geometry/point2.hpp"
#include "planner/smoothing/smoother_layout.hpp"
#include "planner/smoothing/smoother_sparsity.hpp"

namespace inlane {

class SmootherDeviation {
 public:
  SmootherDeviation(const SmootherLayout& layout, std::vector<Point2> centres, double radius_m,
                    SparsityPattern& jacobian, HessianPatternBuilder& hessian);

  void values(const double* x, double* g) const;
  void jacobian_values(const double* x, double* values) const;
  void add_hessian(const double* lambda, double* values) const;

 private:
  SmootherLayout layout_;
  std::vector<Point2> centres_;
  double inverse_r2_ = 1.0;
  int jacobian_begin_ = 0;  // per knot: x, y
  std::vector<int> hessian_x_;
  std::vector<int> hessian_y_;
};

}  // namespace inlane
