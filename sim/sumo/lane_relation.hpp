#pragma once
// Who can be on the ego's path: a neighbour's relation to the ego's lanes, decided from
// SUMO's topology (lanes, links, foe internal lanes, lane-change state) before any
// footprint is predicted. OSM nets put bridges, tunnels and parallel roads metres from
// the ego's lanes; their vehicles share no lane and no junction with it and never block,
// however close their 2-D footprints come. Pure: plain lane data (lane_info.hpp).
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "sim/sumo/lane_info.hpp"

namespace inlane::sim {

enum class LaneRelation {
  None,      // shares no lane and no junction conflict with the ego's path: never blocks
  Follow,    // on one of the ego's lanes (ahead or behind the ego)
  Merge,     // its lanes lead into one of the ego's lanes (it joins the path at a junction)
  Crossing,  // one of its internal lanes is a foe of one of the ego's internal lanes
  CutIn,     // on a lane beside the ego's, changing into it (lane-change state, offset)
  // SUMO reports no lane for it (or one we cannot look up): geometry is the only evidence,
  // so its footprint is intersected with the guide line everywhere, as before topology.
  GeometryOnly,
};
const char* to_string(LaneRelation relation);

// The ego's path: the lanes under its guide line, in order (the few behind it included).
struct EgoPathLanes {
  std::vector<std::string> lane_ids;
  std::unordered_map<std::string, int> index_of_lane;  // lane id -> index in lane_ids
  std::unordered_set<std::string> edges;               // edges of those lanes
  // Internal lane that is a foe of an ego internal lane -> that ego lane's index.
  std::unordered_map<std::string, int> foe_to_ego_lane;
  bool has(const std::string& lane_id) const { return index_of_lane.count(lane_id) > 0; }
};
// Throws std::out_of_range (from `lanes`) for an unknown lane.
EgoPathLanes make_ego_path_lanes(const std::vector<std::string>& lane_ids, const LaneLookup& lanes);

// What SUMO says about a neighbour's lanes.
struct NeighbourLanes {
  std::string lane_id;              // empty: SUMO reports none
  std::vector<std::string> chain;   // the lanes it drives within the horizon, lane_id first
  // The lane SUMO's lane-change model wants it on next (beside lane_id; empty: none).
  std::string change_target_lane;
  // Lateral offset from its lane's centre, m, positive to the left (SUMO's sign).
  double lateral_offset_m = 0.0;
};

struct RelationResult {
  LaneRelation relation = LaneRelation::None;
  // Index in the ego's lane_ids where it meets the path: the lane it is on (Follow), the
  // first shared lane (Merge), the ego's foe internal lane (Crossing), the target (CutIn);
  // -1 for None and GeometryOnly.
  int ego_lane_index = -1;
  // Index in the neighbour's chain of its lane that meets the path (-1: none).
  int chain_index = -1;
};

// A lateral offset beyond this towards a lane beside its own counts as moving into it
// (SUMO's sublane / continuous lane-change models; the default model jumps lanes).
constexpr double kCutInOffsetM = 0.5;

// Rules, first match wins: no known lane -> GeometryOnly; its lane on the path -> Follow;
// a lane change into a path lane (target lane, or an offset towards a path lane beside
// its own) -> CutIn; a later lane of its chain on the path -> Merge; one of its internal
// lanes a foe of an ego internal lane -> Crossing; else None.
RelationResult classify_neighbour(const EgoPathLanes& ego, const NeighbourLanes& neighbour,
                                  const LaneLookup& lanes);

// "edge_2" -> "edge_1" (offset -1) or "edge_3" (+1): the lane beside it; empty when the
// index would be negative or the id has no index.
std::string lane_beside(const std::string& lane_id, int offset);

}  // namespace inlane::sim
