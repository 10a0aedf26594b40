#pragma once
// Knot preparation for Phase I: SUMO lane shapes are dense and irregular (points 0.1 m
// to 100 m apart, duplicates, colinear runs). This turns such a polyline into knots at
// about a given spacing that keep its shape:
//   - consecutive points closer than merge_distance_m are merged;
//   - lane joints that step back (drop_backtracks: the next lane starts a few cm behind
//     the last one's end) are removed, else they read as two 180 degree corners;
//   - corners (a heading change above corner_angle_rad at one vertex) stay knots;
//   - between corners, knots are evenly spaced in arc length along the polyline,
//     as close to spacing_m as an integer count allows (the paper: 17 over 150 m);
//   - optionally (max_turn_per_knot_rad) denser where the heading turns fast: the local
//     spacing is at most max_turn_per_knot_rad / |kappa| (kappa of the polyline as SUMO
//     draws it, planner/geometry/lane_curvature.hpp, its largest value within spacing_m / 2), at
//     least min_spacing_m, so a tight junction lane or a hairpin gets knots every few
//     metres and the guide line's curvature follows the lane's inside the arc;
//   - optionally (round_coarse_arcs) a polyline that samples an arc coarsely (OSM: a
//     radius 10 m turn drawn by vertices 9 m apart) is first refined by points on the arc
//     through its vertices rather than on the chords (see refine_coarse_arcs), else knots
//     between the vertices would pull the line onto the chords, 1 m inside the road.
#include <optional>
#include <string>
#include <vector>

#include "planner/geometry/point2.hpp"

namespace inlane {

struct KnotSettings {
  std::optional<double> spacing_m;  // none: the (merged) points are the knots as they are
  double corner_angle_rad = 0.35;   // about 20 degrees
  double merge_distance_m = 1e-3;
  // A vertex where the line reverses (turns > 90 degrees) next to a segment shorter than
  // this is a lane-joint artifact, dropped (0: kept).
  double max_backtrack_m = 1.0;
  std::optional<double> max_turn_per_knot_rad;  // none: spacing_m everywhere
  double min_spacing_m = 1.0;
  bool round_coarse_arcs = false;
};

// Points of a polyline that samples arcs coarsely, with points inserted on segments both
// of whose vertices turn the same way by similar amounts (an arc, not a corner between
// straights). Each vertex gets a tangent: the circle through it and its neighbours, or
// the straight's direction where a neighbour does not turn (the arc starts there); each
// such segment becomes the blend cos^2(pi t / 2) C1(t) + sin^2(pi t / 2) C2(t) of the
// circles through its ends tangent to either end's tangent, which is that circle when
// the vertices lie on one, and the chord on straights. Vertices are kept.
// Pieces also are at most max_piece_m long: on a long chord (a10kw's 240042212: 97 m,
// turning 0.13 rad) pieces by turn alone left one point in the middle, turning 0.065 rad,
// which Phase I (knots 8 m apart, 0.1 m deviation) rounded as a corner, kappa 0.005
// against the arc's 0.0013.
std::vector<Point2> refine_coarse_arcs(const std::vector<Point2>& points, double max_piece_turn_rad = 0.08,
                                       double max_piece_m = 4.0);

// Empty when points can be prepared; otherwise one line naming the point or field.
std::string validate_polyline(const std::vector<Point2>& points, const KnotSettings& settings = {});

// Throws std::invalid_argument with validate_polyline's message on bad input.
std::vector<Point2> prepare_knots(const std::vector<Point2>& points, const KnotSettings& settings = {});

// Consecutive points closer than merge_distance_m collapsed to the first of them.
std::vector<Point2> merge_duplicates(const std::vector<Point2>& points, double merge_distance_m);

// The polyline without its backtracks: a vertex at which the line turns by more than
// 90 degrees while one of its two segments is shorter than max_backtrack_m is dropped,
// repeatedly. SUMO ends one lane and starts the next a few centimetres apart, sometimes
// behind the first one's end (Braunschweig 166445406_1 -> 166445405_1: 0.03 m back);
// kept, such a pair is two reversing corners 3 cm apart, knots pointing backwards, and
// a zig-zag guide line (kappa 7 1/m on a straight). No drivable lane reverses within a
// metre; a hairpin drawn with short segments turns less than 90 degrees at each vertex.
std::vector<Point2> drop_backtracks(const std::vector<Point2>& points, double max_backtrack_m);

// Total length of the polyline.
double polyline_length(const std::vector<Point2>& points);

}  // namespace inlane
