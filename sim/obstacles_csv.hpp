#pragma once
// `--obstacles FILE.csv`: predicted vehicles from a CSV with the header
// id,t,x,y,heading,length,width (centre x, y in m; heading in rad; t in s), rows of one
// vehicle in increasing t. Errors name the file, the line and the field.
#include <string>
#include <vector>

#include "planner/prediction.hpp"

namespace inlane::sim {

// Throws std::runtime_error("FILE:LINE: field 'F': expected ...") on bad input.
std::vector<PredictedVehicle> read_obstacles_csv(const std::string& path);

}  // namespace inlane::sim
