#pragma once
// `--obstacles FILE.csv`: predicted vehicles from a CSV with the header
// id,t,x,y,heading,length,width (columns in any order). x, y: the vehicle's CENTRE, m;
// heading: rad, counter-clockwise from +x, |heading| <= 2 pi (so degrees are caught);
// t: s on the planner's clock (0 = the plan's start); length, width: m, the same on
// every row of a vehicle. Rows of one vehicle are in increasing t; vehicles may
// interleave (e.g. written time step by time step). Blank lines are skipped. The
// planner interpolates the poses onto its grid (planner/obstacles/footprint.hpp snapshot_at).
// A file with only the header means no obstacles.
#include <string>
#include <vector>

#include "planner/obstacles/prediction.hpp"

namespace inlane::sim {

// Throws std::runtime_error("FILE:LINE: field 'F': expected ...") on bad input.
std::vector<PredictedVehicle> read_obstacles_csv(const std::string& path);

}  // namespace inlane::sim
