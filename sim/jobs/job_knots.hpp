#pragma once
// The knots of an offline job (smooth, plan): the CSV read, the polyline checked and
// prepared (planner/geometry/knots.hpp), and its size kept to what Phase I solves in
// seconds. Without the limits a file of 10^6 points smoothed for minutes in gigabytes.
#include <string>
#include <vector>

#include "planner/geometry/knots.hpp"

namespace inlane::sim {

constexpr int kMaxJobKnots = 10000;          // Phase I: about 3 s on this project's machine
constexpr double kMaxJobLength_m = 1e6;      // Phase II's envelope samples the whole road

// Throws std::runtime_error naming the file (and the line or point) on bad input.
std::vector<Point2> read_job_knots(const std::string& path, const KnotSettings& settings = {});

}  // namespace inlane::sim
