#include "planner/speed/speed_problem_centripetal.hpp"

#include <utility>

namespace inlane {

CentripetalConstraints::CentripetalConstraints(SpeedLayout layout, const GridCurvature& curvature,
                                               double ac_max_mps2, std::vector<int> points,
                                               int slack_begin)
    : layout_(layout), curvature_(curvature), ac_max_(ac_max_mps2), points_(std::move(points)) {
  build_rows(slack_begin);
}

void CentripetalConstraints::logical_bounds(int, double& lower, double& upper) const {
  lower = -ac_max_;
  upper = ac_max_;
}

double CentripetalConstraints::logical_value(const double* x, int k) const {
  const int i = points_[k];
  const double v = x[layout_.v(i)];
  return v * v * curvature_.at(i, x[layout_.s(i)]).kappa;
}

void CentripetalConstraints::logical_columns(int k, std::vector<int>& cols) const {
  cols.push_back(layout_.s(points_[k]));
  cols.push_back(layout_.v(points_[k]));
}

void CentripetalConstraints::logical_gradient(const double* x, int k, double* values) const {
  const int i = points_[k];
  const double v = x[layout_.v(i)];
  const CurvatureJet c = curvature_.at(i, x[layout_.s(i)]);
  values[0] = v * v * c.dkappa;   // d/ds
  values[1] = 2.0 * v * c.kappa;  // d/dv
}

void CentripetalConstraints::logical_hessian_structure(int k, Triplets& out) const {
  const int i = points_[k];
  out.add(layout_.s(i), layout_.s(i));
  out.add(layout_.v(i), layout_.s(i));
  out.add(layout_.v(i), layout_.v(i));
}

void CentripetalConstraints::logical_hessian_values(const double* x, int k, double weight, double* values) const {
  const int i = points_[k];
  const double v = x[layout_.v(i)];
  const CurvatureJet c = curvature_.at(i, x[layout_.s(i)]);
  values[0] = weight * v * v * c.d2kappa;
  values[1] = weight * 2.0 * v * c.dkappa;
  values[2] = weight * 2.0 * c.kappa;
}

}  // namespace inlane
