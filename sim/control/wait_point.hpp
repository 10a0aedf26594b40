#pragma once
// A neighbour's wait point inside a junction: where SUMO makes a car that must yield at
// an internal junction wait (the front at the end of the internal lane before it: a left
// turn's or a U-turn's), and whether it waits there for the ego. Where that point lies in
// the ego's path the planner predicts the car standing there as an obstacle
// (planner_controller.cpp), so that the ego waits before the junction rather than
// entering it and standing behind the car on its foe lane, each waiting for the other.
#include <optional>
#include <string>

#include "sim/sumo/lane_info.hpp"
#include "sim/sumo/lane_sequence.hpp"
#include "sim/sumo/right_of_way.hpp"

namespace inlane::sim {

struct WaitPoint {
  double distance_m = 0.0;    // along its chain from its front
  bool has_priority = false;  // of its link there
  std::string next_lane;      // the internal lane that link leads into
};

// Along the chain (its front at lane_pos_m on the chain's first lane): the end of the
// first internal lane whose link into the next chain lane passes an internal junction;
// nullopt when its lanes have none (or no lanes are known).
std::optional<WaitPoint> wait_point_ahead(double lane_pos_m, const LaneChain& chain, const LaneLookup& lanes);

// Whether a car at `wait` waits there for the ego: its link there has no priority and
// the lane it leads into has the ego's internal lane into that junction among its foes
// (SUMO's internal junction at the point checks that lane and its approach). The links'
// priorities alone do not say it where both enter by minor links (osm-town 1560223962:
// the U-turn, link 15, and the left turn, link 10, are both 'm'; link 15's response
// bits yield to link 10, and its internal junction lists the left turn's lane).
bool waits_for_ego_at(const WaitPoint& wait, const std::optional<JunctionEntry>& ego_entry, const LaneLookup& lanes);

}  // namespace inlane::sim
