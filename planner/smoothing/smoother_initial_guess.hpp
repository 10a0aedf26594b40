#pragma once
// A Phase I starting point close to the optimum, which is what keeps Ipopt's iteration
// count (its cost) low: headings from chord directions, unwrapped; curvature from the
// circle through three consecutive knots; dkappa by central differences; ds from the
// arc length of the circle matching each chord's end headings.
#include <vector>

#include "planner/geometry/guide_line.hpp"
#include "planner/geometry/point2.hpp"

namespace inlane {

struct SmootherGuess {
  std::vector<GuideKnot> knots;  // x, y are the input points
  std::vector<double> segment_lengths;
};

// points: at least 2, consecutive points distinct (validated by the caller).
SmootherGuess smoother_initial_guess(const std::vector<Point2>& points);

// Angle a - b wrapped to (-pi, pi].
double wrapped_difference(double a, double b);

}  // namespace inlane
