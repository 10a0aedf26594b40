#pragma once
// Objective term w_anchor * sum_i |p_i - p^_i|^2: a knot on a straight can slide along
// the road without changing length or curvature, a flat direction that makes Ipopt
// wander as the barrier fades. A small pull towards the input removes it.
#include <vector>

#include "planner/geometry/point2.hpp"
#include "planner/smoothing/smoother_layout.hpp"
#include "planner/smoothing/smoother_sparsity.hpp"

namespace inlane {

class SmootherAnchor {
 public:
  SmootherAnchor(const SmootherLayout& layout, std::vector<Point2> centres, double weight,
                 HessianPatternBuilder& hessian);

  double value(const double* x) const;
  void add_gradient(const double* x, double* gradient) const;
  void add_hessian(double sigma, double* values) const;

 private:
  SmootherLayout layout_;
  std::vector<Point2> centres_;
  double weight_ = 0.0;
  std::vector<int> hessian_x_;
  std::vector<int> hessian_y_;
};

}  // namespace inlane
