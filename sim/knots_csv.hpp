#pragma once
// Knot input for `inlane smooth`: a CSV whose header row contains the columns x and y
// (metres, map frame; any order; other columns are ignored). Blank lines are skipped.
#include <string>
#include <vector>

#include "planner/point2.hpp"

namespace inlane::sim {

// Throws std::runtime_error("FILE:LINE: field 'x': expected ...") on bad input.
std::vector<Point2> read_knots_csv(const std::string& path);

}  // namespace inlane::sim
