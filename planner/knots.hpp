#pragma once
// Knot preparation for Phase I: SUMO lane shapes are dense and irregular (points 0.1 m
// to 100 m apart, duplicates, colinear runs). This turns such a polyline into knots at
// about a given spacing that keep its shape:
//   - consecutive points closer than merge_distance_m are merged;
//   - corners (a heading change above corner_angle_rad at one vertex) stay knots;
//   - between corners, knots are evenly spaced in arc length along the polyline,
//     as close to spacing_m as an integer count allows (the paper: 17 over 150 m).
#include <optional>
#include <string>
#include <vector>

#include "planner/point2.hpp"

namespace inlane {

struct KnotSettings {
  std::optional<double> spacing_m;  // none: the (merged) points are the knots as they are
  double corner_angle_rad = 0.35;   // about 20 degrees
  double merge_distance_m = 1e-3;
};

// Empty when points can be prepared; otherwise one line naming the point or field.
std::string validate_polyline(const std::vector<Point2>& points, const KnotSettings& settings = {});

// Throws std::invalid_argument with validate_polyline's message on bad input.
std::vector<Point2> prepare_knots(const std::vector<Point2>& points, const KnotSettings& settings = {});

// Consecutive points closer than merge_distance_m collapsed to the first of them.
std::vector<Point2> merge_duplicates(const std::vector<Point2>& points, double merge_distance_m);

// Total length of the polyline.
double polyline_length(const std::vector<Point2>& points);

}  // namespace inlane
