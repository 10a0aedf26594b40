#pragma once
// Knot input for `inlane smooth`: a CSV whose header row contains the columns x and y
// (or X and Y; metres, map frame; any order; other columns are ignored; fields may be
// double-quoted). Blank lines are skipped; every other row has as many fields as the header.
#include <string>
#include <vector>

#include "planner/geometry/point2.hpp"

namespace inlane::sim {

// |x|, |y| beyond this are refused: a map frame in metres (UTM northings reach 1e7 m);
// a road of 1e308 m would overflow every arc length and sample count after it.
constexpr double kMaxKnotCoordinate_m = 1e7;

// Throws std::runtime_error("FILE:LINE: field 'x': expected ...") on bad input.
std::vector<Point2> read_knots_csv(const std::string& path);

}  // namespace inlane::sim
