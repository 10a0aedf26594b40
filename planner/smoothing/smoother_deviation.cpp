#include "planner/smoothing/smoother_deviation.hpp"

#include <utility>

namespace inlane {

SmootherDeviation::SmootherDeviation(const SmootherLayout& layout, std::vector<Point2> centres, double radius_m,
                                     SparsityPattern& jacobian, HessianPatternBuilder& hessian)
    : layout_(layout), centres_(std::move(centres)), inverse_r2_(1.0 / (radius_m * radius_m)),
      jacobian_begin_(jacobian.nonzeros()) {
  for (int i = 0; i < layout.knots; ++i) {
    append_entry(jacobian, layout.disc_row(i), layout.x(i));
    append_entry(jacobian, layout.disc_row(i), layout.y(i));
    hessian_x_.push_back(hessian.entry(layout.x(i), layout.x(i)));
    hessian_y_.push_back(hessian.entry(layout.y(i), layout.y(i)));
  }
}

void SmootherDeviation::values(const double* x, double* g) const {
  for (int i = 0; i < layout_.knots; ++i) {
    const double dx = x[layout_.x(i)] - centres_[i].x;
    const double dy = x[layout_.y(i)] - centres_[i].y;
    g[layout_.disc_row(i)] = (dx * dx + dy * dy) * inverse_r2_;
  }
}

void SmootherDeviation::jacobian_values(const double* x, double* values) const {
  double* out = values + jacobian_begin_;
  for (int i = 0; i < layout_.knots; ++i) {
    *out++ = 2.0 * (x[layout_.x(i)] - centres_[i].x) * inverse_r2_;
    *out++ = 2.0 * (x[layout_.y(i)] - centres_[i].y) * inverse_r2_;
  }
}

void SmootherDeviation::add_hessian(const double* lambda, double* values) const {
  for (int i = 0; i < layout_.knots; ++i) {
    const double h = 2.0 * lambda[layout_.disc_row(i)] * inverse_r2_;
    values[hessian_x_[i]] += h;
    values[hessian_y_[i]] += h;
  }
}

}  // namespace inlane
