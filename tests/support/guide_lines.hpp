#pragma once
// Guide lines built from exact knots for tests: a straight, a circle arc, a chain of
// spirals whose knot positions are integrated (so the line is exactly continuous), and
// a hairpin (straight, 180-degree turn, straight back).
#include <cmath>
#include <vector>

#include "planner/geometry/guide_line.hpp"
#include "planner/geometry/spiral.hpp"

namespace inlane::test_lines {

inline constexpr double kPi = 3.14159265358979323846;

// From (0, 0) along +x.
inline GuideLine straight_line(double length_m) {
  return GuideLine({{0, 0, 0, 0, 0}, {length_m, 0, 0, 0, 0}}, {length_m});
}

// Circle arc of radius_m from (0, 0) heading +x, turning left, in equal pieces.
inline GuideLine circle_arc(double radius_m, double angle_rad, int pieces) {
  std::vector<GuideKnot> knots;
  std::vector<double> lengths(pieces, radius_m * angle_rad / pieces);
  for (int i = 0; i <= pieces; ++i) {
    const double phi = angle_rad * i / pieces;
    knots.push_back({radius_m * std::sin(phi), radius_m * (1.0 - std::cos(phi)), phi, 1.0 / radius_m, 0.0});
  }
  return GuideLine(knots, lengths);
}

// The knots' x, y are overwritten (except the first's) by integrating each segment's
// spiral from the previous knot; theta, kappa, dkappa are kept.
inline GuideLine chained_line(std::vector<GuideKnot> knots, const std::vector<double>& lengths) {
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    const QuinticSpiral spiral({knots[i].theta, knots[i].kappa, knots[i].dkappa},
                               {knots[i + 1].theta, knots[i + 1].kappa, knots[i + 1].dkappa}, lengths[i]);
    const auto [dx, dy] = spiral.displacement(lengths[i]);
    knots[i + 1].x = knots[i].x + dx;
    knots[i + 1].y = knots[i].y + dy;
  }
  return GuideLine(knots, lengths);
}

// straight_m along +x from (0, 0), one segment turning 180 degrees left over turn_m
// (kappa 0 at both ends), straight_m back along -x.
inline GuideLine hairpin_line(double straight_m, double turn_m) {
  return chained_line({{0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}, {0, 0, kPi, 0, 0}, {0, 0, kPi, 0, 0}},
                      {straight_m, turn_m, straight_m});
}

}  // namespace inlane::test_lines
