#include "planner/speed/speed_problem_path_time.hpp"

#include <utility>

namespace inlane {

PathTimeConstraints::PathTimeConstraints(SpeedLayout layout, std::vector<int> points, std::vector<double> s_min,
                                         std::vector<double> s_max, int slack_begin)
    : layout_(layout), points_(std::move(points)), s_min_(std::move(s_min)), s_max_(std::move(s_max)) {
  build_rows(slack_begin);
}

void PathTimeConstraints::logical_bounds(int k, double& lower, double& upper) const {
  lower = s_min_[points_[k]];
  upper = s_max_[points_[k]];
}

double PathTimeConstraints::logical_value(const double* x, int k) const { return x[layout_.s(points_[k])]; }

void PathTimeConstraints::logical_columns(int k, std::vector<int>& cols) const {
  cols.push_back(layout_.s(points_[k]));
}

void PathTimeConstraints::logical_gradient(const double*, int, double* values) const { values[0] = 1.0; }

}  // namespace inlane
