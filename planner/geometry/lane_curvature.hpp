#pragma once
// Curvature of a lane polyline as SUMO draws it. A polyline's curvature is zero on its
// segments and infinite at its vertices; SUMO moves a car along the segments, so the
// turn at a vertex is what the car feels around it. Method: vertex i turns by phi_i
// (signed, between its incoming and outgoing segment); that turn is spread evenly over
// the vertex's half segments, [S_i - l_(i-1)/2, S_i + l_i/2], i.e.
//     kappa_i = phi_i / ((l_(i-1) + l_i) / 2)
// on that span (the spans of consecutive vertices tile the polyline). Junction internal
// lanes have several vertices within a few metres: each gets its own short span, so a
// 90 degree turn drawn by five points 2 m apart reads as kappa ~ 0.2 there, where knots
// 8 m apart would not see it. Points closer than merge_distance_m are merged first (lane
// joints repeat a point to within centimetres; a 1 cm segment would make any turn at it
// look infinitely sharp), then points within tolerance_m of the chord of their kept
// neighbours are dropped (Douglas-Peucker): SUMO writes shapes to 1 cm, and a curve drawn
// by points 1 m apart rounded to 1 cm turns by +-0.02 rad at each, a noise of +-0.02 1/m
// that is no geometry (the mountain net's R = 110 m bends read 0.03 without this); a lane
// cut mid-segment, or colinear points, must not halve the next vertex's span either.
#include <vector>

#include "planner/geometry/point2.hpp"

namespace inlane {

// kappa on [s_begin_m, s_end_m) of the polyline's arc length (1/m, left turns > 0).
struct CurvatureSpan {
  double s_begin_m = 0.0;
  double s_end_m = 0.0;
  double kappa = 0.0;
};

// One span per turning interior vertex, in order; s is the arc length along `points` as given
// (merged points' segments count), so it matches a Polyline of the same points. Fewer
// than 3 distinct points: no spans (a straight line).
std::vector<CurvatureSpan> polyline_curvature(const std::vector<Point2>& points, double merge_distance_m = 0.05,
                                              double tolerance_m = 0.02);

// The points of `points` that Douglas-Peucker keeps at tolerance_m (both ends always).
// polyline_curvature simplifies the whole polyline; a caller joining several lanes
// simplifies each lane alone instead, so that a lane reads the same whatever the
// polyline starts with (then tolerance_m = 0 for the joined line).
std::vector<Point2> simplify_polyline(const std::vector<Point2>& points, double tolerance_m = 0.02);

// kappa at arc length s of a span list sorted by s (0 outside every span).
double curvature_at(const std::vector<CurvatureSpan>& spans, double s);

// The heading change of each interior vertex of points (signed, rad), 0 at both ends.
std::vector<double> vertex_turns(const std::vector<Point2>& points);

}  // namespace inlane
