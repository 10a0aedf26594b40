#include "planner/smoothing/smoother_anchor.hpp"

#include <utility>

namespace inlane {

SmootherAnchor::SmootherAnchor(const SmootherLayout& layout, std::vector<Point2> centres, double weight,
                               HessianPatternBuilder& hessian)
    : layout_(layout), centres_(std::move(centres)), weight_(weight) {
  for (int i = 0; i < layout.knots; ++i) {
    hessian_x_.push_back(hessian.entry(layout.x(i), layout.x(i)));
    hessian_y_.push_back(hessian.entry(layout.y(i), layout.y(i)));
  }
}

double SmootherAnchor::value(const double* x) const {
  double total = 0.0;
  for (int i = 0; i < layout_.knots; ++i) {
    const double dx = x[layout_.x(i)] - centres_[i].x;
    const double dy = x[layout_.y(i)] - centres_[i].y;
    total += dx * dx + dy * dy;
  }
  return weight_ * total;
}

void SmootherAnchor::add_gradient(const double* x, double* gradient) const {
  for (int i = 0; i < layout_.knots; ++i) {
    gradient[layout_.x(i)] += 2.0 * weight_ * (x[layout_.x(i)] - centres_[i].x);
    gradient[layout_.y(i)] += 2.0 * weight_ * (x[layout_.y(i)] - centres_[i].y);
  }
}

void SmootherAnchor::add_hessian(double sigma, double* values) const {
  for (int i = 0; i < layout_.knots; ++i) {
    values[hessian_x_[i]] += 2.0 * sigma * weight_;
    values[hessian_y_[i]] += 2.0 * sigma * weight_;
  }
}

}  // namespace inlane
