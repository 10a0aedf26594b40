#pragma once
// Static lane data (shape, length, speed limit, links) as plain structs.
#include <functional>
#include <string>
#include <vector>

#include "sim/sumo/world_snapshot.hpp"

namespace inlane::sim {

struct LaneLink {
  std::string to_lane;   // the approached (normal) lane
  std::string via_lane;  // the internal junction lane in between, empty if none
  bool has_priority = false;  // SUMO's link priority (a major link: no need to yield)
};

struct LaneInfo {
  std::string id;
  std::string edge_id;
  std::vector<Point2> shape;
  double length_m = 0.0;  // SUMO's lane length (may differ from the shape's length)
  double max_speed_mps = 0.0;
  std::vector<LaneLink> links;
  // Internal lanes only: the internal lanes SUMO's junction logic makes foes of this one
  // (Lane::getInternalFoes: crossing and merging conflicts); empty for normal lanes.
  std::vector<std::string> internal_foes;
  bool internal() const { return !id.empty() && id[0] == ':'; }
};

// Looks a lane up by id; throws std::out_of_range for an unknown id.
using LaneLookup = std::function<const LaneInfo&(const std::string&)>;

}  // namespace inlane::sim
