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
  // Any of the above, but where it meets the path is behind the ego's front: on one of
  // the ego's lanes behind it, merging into or crossing a lane the ego has already
  // reached, or cutting in behind it. The ego cannot drive backwards, and the other
  // driver keeps its gap (SUMO's car following and junction model): it never bounds
  // the ego's plan, wherever its footprint projects (a guide line's kink can put a car
  // that waits behind the ego ahead of it on the line, and the two wait for each other).
  Behind,
  // On the path lane of the ego's own edge while the ego drives another lane of that
  // edge (its guide line runs on the lane it is to change to): ahead of the ego or not,
  // SUMO's lane-change model finds the gap and SUMO's safe speed keeps the ego behind
  // its own lane's leader; waiting for a car in the other lane stalled the ego where
  // SUMO's driver drives on (osm-town comfort: 78 s to the end of the run).
  Beside,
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
  std::unordered_map<std::string, int> foe_to_last_ego_lane;  // a foe of several ego lanes
  std::unordered_map<std::string, int> last_index_of_lane;  // a lane the path passes twice
  // Where the ego is on the path (place_ego, every step): index of its lane in lane_ids
  // (-1: not on the path, e.g. mid lane change; then nothing is classified Behind), its
  // front's lane position and its length.
  int ego_index = -1;
  double ego_lane_pos_m = 0.0;
  double ego_length_m = 0.0;
  // The ego is on another lane of the edge of lane_ids[ego_index] (its guide line runs on
  // the lane it is to change to): a car on that path lane is Beside, or Behind when on
  // an earlier path lane.
  bool ego_beside = false;
  bool has(const std::string& lane_id) const { return index_of_lane.count(lane_id) > 0; }
};
// Throws std::out_of_range (from `lanes`) for an unknown lane.
EgoPathLanes make_ego_path_lanes(const std::vector<std::string>& lane_ids, const LaneLookup& lanes);
// Sets ego_index (the first occurrence of lane_id; not on the path: the first path lane
// of its edge, ego_beside), ego_lane_pos_m and ego_length_m. Throws std::out_of_range
// (from `lanes`) for an unknown lane.
void place_ego(EgoPathLanes& ego, const std::string& lane_id, double lane_pos_m, double length_m,
               const LaneLookup& lanes);

// What SUMO says about a neighbour's lanes.
struct NeighbourLanes {
  std::string lane_id;              // empty: SUMO reports none
  std::vector<std::string> chain;   // the lanes it drives within the horizon, lane_id first
  // The lane SUMO's lane-change model wants it on next (beside lane_id; empty: none).
  std::string change_target_lane;
  // Lateral offset from its lane's centre, m, positive to the left (SUMO's sign).
  double lateral_offset_m = 0.0;
  double lane_pos_m = 0.0;  // its front's position on lane_id
  double length_m = 5.0;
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
// lanes a foe of an ego internal lane -> Crossing; else None. Then, with the ego placed,
// Follow, CutIn, Merge and Crossing become Behind when they meet the path behind the
// ego: Follow on an earlier lane, or on the ego's lane with its front behind the ego's
// (the ego beside its path lane: on that lane, Beside);
// CutIn into an earlier lane, or into the ego's lane with its front behind the ego's
// rear; Merge into a lane the ego is on or past; Crossing an ego lane the ego is past.
RelationResult classify_neighbour(const EgoPathLanes& ego, const NeighbourLanes& neighbour,
                                  const LaneLookup& lanes);

// "edge_2" -> "edge_1" (offset -1) or "edge_3" (+1): the lane beside it; empty when the
// index would be negative or the id has no index.
std::string lane_beside(const std::string& lane_id, int offset);

}  // namespace inlane::sim
