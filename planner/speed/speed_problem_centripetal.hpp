#pragma once
// The paper's key constraint: |v_i^2 kappa(s_i)| <= ac_max at every free grid point,
// with kappa(s) the guide line's closed-form curvature, so that the constraint is
// differentiable in s (exact first and second derivatives through kappa', kappa'').
#include <vector>

#include "planner/speed/speed_grid_curvature.hpp"
#include "planner/speed/speed_problem_soft_rows.hpp"

namespace inlane {

class CentripetalConstraints : public SoftenableConstraintSet {
 public:
  // points: grid indices constrained (the fixed initial point is left out by callers).
  // curvature: the problem's, outliving this set.
  CentripetalConstraints(SpeedLayout layout, const GridCurvature& curvature, double ac_max_mps2,
                         std::vector<int> points, int slack_begin = -1);
  const char* name() const override { return "centripetal"; }

 protected:
  int logical_count() const override { return static_cast<int>(points_.size()); }
  void logical_bounds(int k, double& lower, double& upper) const override;
  double logical_value(const double* x, int k) const override;
  void logical_columns(int k, std::vector<int>& cols) const override;
  void logical_gradient(const double* x, int k, double* values) const override;
  void logical_hessian_structure(int k, Triplets& out) const override;
  void logical_hessian_values(const double* x, int k, double weight, double* values) const override;

 private:
  SpeedLayout layout_;
  const GridCurvature& curvature_;
  double ac_max_;
  std::vector<int> points_;
};

}  // namespace inlane
