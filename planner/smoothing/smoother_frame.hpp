#pragma once
// The frame Phase I is solved in: origin at the first knot (map coordinates can be
// kilometres away) and lengths in units of mean_chord / kReferenceKnotSpacingM, so every
// input looks like the paper's (knots 150 m / 16 apart) to the solver. The spiral
// formulas are invariant under this scaling (kappa ds and dkappa ds^2 are unitless), so
// the weights keep their meaning at any knot spacing: without it, knots 100 m apart on a
// 500 m radius come out polygonal (the length term swamps the curvature terms) and
// Ipopt meets badly scaled variables (ds ~ 100, dkappa ~ 1e-6).
#include <algorithm>
#include <cmath>
#include <vector>

#include "planner/geometry/guide_line.hpp"
#include "planner/geometry/point2.hpp"
#include "planner/smoothing/smoother_problem.hpp"

namespace inlane {

constexpr double kReferenceKnotSpacingM = 150.0 / 16.0;

struct SmootherFrame {
  Point2 origin;
  double unit_m = 1.0;  // one solver length unit in metres

  // knots: at least 2 and not all coincident (validated by the caller).
  static SmootherFrame for_knots(const std::vector<Point2>& knots) {
    double total = 0.0;
    for (std::size_t i = 0; i + 1 < knots.size(); ++i)
      total += std::hypot(knots[i + 1].x - knots[i].x, knots[i + 1].y - knots[i].y);
    const double mean_chord = total / static_cast<double>(std::max<std::size_t>(1, knots.size() - 1));
    return {knots.front(), mean_chord > 0.0 ? mean_chord / kReferenceKnotSpacingM : 1.0};
  }

  Point2 to_local(const Point2& p) const { return {(p.x - origin.x) / unit_m, (p.y - origin.y) / unit_m}; }

  SmootherStartPose to_local(const SmootherStartPose& pose) const {
    SmootherStartPose local = pose;
    const Point2 p = to_local(Point2{pose.x, pose.y});
    local.x = p.x;
    local.y = p.y;
    if (local.kappa) *local.kappa *= unit_m;
    if (local.dkappa) *local.dkappa *= unit_m * unit_m;
    return local;
  }

  GuideKnot to_world(const GuideKnot& knot) const {
    return {origin.x + knot.x * unit_m, origin.y + knot.y * unit_m, knot.theta, knot.kappa / unit_m,
            knot.dkappa / (unit_m * unit_m)};
  }
};

}  // namespace inlane
