#pragma once
// The guide line's curvature jet at each grid point's s, remembered per point: the
// centripetal cost and rows ask for it at the same s_i up to eight times per solver
// iteration (cost and rows, value, gradient and Hessian, at the trial point and then at
// the same point as the iterate); one evaluation costs ~175 instructions, a tenth of
// a warm replan. Owned by one SpeedProblem, whose pieces share it; like the problem's
// Hessian scratch it is not for concurrent use (one problem per thread).
#include <limits>
#include <utility>
#include <vector>

#include "planner/speed/speed_envelope.hpp"

namespace inlane {

class GridCurvature {
 public:
  GridCurvature(CurvatureFunction curvature, int points)
      : curvature_(std::move(curvature)), s_(points, std::numeric_limits<double>::quiet_NaN()), jet_(points) {}

  // kappa and its derivatives at s, the position of grid point i (any s: a new one is
  // evaluated; NaN never matches, so it is passed on as it is).
  CurvatureJet at(int i, double s) const {
    if (!(s_[i] == s)) {
      jet_[i] = curvature_(s);
      s_[i] = s;
    }
    return jet_[i];
  }

 private:
  CurvatureFunction curvature_;
  mutable std::vector<double> s_;
  mutable std::vector<CurvatureJet> jet_;
};

}  // namespace inlane
