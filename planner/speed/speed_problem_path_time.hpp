#pragma once
// s_i in s_free(t_i) = [s_min_i, s_max_i] as softenable rows (the hard form is a plain
// variable bound, set by SpeedProblem). One logical row per grid point with a finite side.
#include <vector>

#include "planner/speed/speed_problem_soft_rows.hpp"

namespace inlane {

class PathTimeConstraints : public SoftenableConstraintSet {
 public:
  PathTimeConstraints(SpeedLayout layout, std::vector<int> points, std::vector<double> s_min,
                      std::vector<double> s_max, int slack_begin = -1);
  const char* name() const override { return "path_time"; }

 protected:
  int logical_count() const override { return static_cast<int>(points_.size()); }
  void logical_bounds(int k, double& lower, double& upper) const override;
  double logical_value(const double* x, int k) const override;
  void logical_columns(int k, std::vector<int>& cols) const override;
  void logical_gradient(const double* x, int k, double* values) const override;

 private:
  SpeedLayout layout_;
  std::vector<int> points_;
  std::vector<double> s_min_, s_max_;  // per grid point
};

}  // namespace inlane
