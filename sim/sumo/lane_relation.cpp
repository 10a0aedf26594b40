#include "sim/sumo/lane_relation.hpp"

#include <cctype>
#include <cmath>
#include <stdexcept>

namespace inlane::sim {

const char* to_string(LaneRelation relation) {
  switch (relation) {
    case LaneRelation::None: return "none";
    case LaneRelation::Follow: return "follow";
    case LaneRelation::Merge: return "merge";
    case LaneRelation::Crossing: return "crossing";
    case LaneRelation::CutIn: return "cut_in";
    case LaneRelation::Behind: return "behind";
    case LaneRelation::Beside: return "beside";
    case LaneRelation::GeometryOnly: return "geometry_only";
  }
  return "unknown";
}

EgoPathLanes make_ego_path_lanes(const std::vector<std::string>& lane_ids, const LaneLookup& lanes) {
  EgoPathLanes ego;
  ego.lane_ids = lane_ids;
  for (size_t i = 0; i < lane_ids.size(); ++i) {
    ego.index_of_lane.emplace(lane_ids[i], static_cast<int>(i));
    ego.last_index_of_lane[lane_ids[i]] = static_cast<int>(i);
    const LaneInfo& info = lanes(lane_ids[i]);
    ego.edges.insert(info.edge_id);
    for (const auto& foe : info.internal_foes) {
      ego.foe_to_ego_lane.emplace(foe, static_cast<int>(i));
      ego.foe_to_last_ego_lane[foe] = static_cast<int>(i);
    }
  }
  return ego;
}

void place_ego(EgoPathLanes& ego, const std::string& lane_id, double lane_pos_m, double length_m,
               const LaneLookup& lanes) {
  const auto it = ego.index_of_lane.find(lane_id);
  ego.ego_index = it != ego.index_of_lane.end() ? it->second : -1;
  ego.ego_beside = false;
  if (ego.ego_index < 0 && !lane_id.empty()) {
    const std::string& edge = lanes(lane_id).edge_id;
    for (size_t i = 0; i < ego.lane_ids.size() && ego.ego_index < 0; ++i)
      if (lanes(ego.lane_ids[i]).edge_id == edge) {
        ego.ego_index = static_cast<int>(i);
        ego.ego_beside = true;
      }
  }
  ego.ego_lane_pos_m = lane_pos_m;
  ego.ego_length_m = length_m;
}

std::string lane_beside(const std::string& lane_id, int offset) {
  const auto sep = lane_id.rfind('_');
  if (sep == std::string::npos || sep + 1 >= lane_id.size()) return {};
  int index = 0;
  for (size_t i = sep + 1; i < lane_id.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(lane_id[i]))) return {};
    index = 10 * index + (lane_id[i] - '0');
  }
  if (index + offset < 0) return {};
  return lane_id.substr(0, sep + 1) + std::to_string(index + offset);
}

namespace {

// The lane it is moving into, if that lane is on the path: SUMO's target first, then a
// lateral offset towards the lane beside it (left for a positive offset).
int cut_in_lane(const EgoPathLanes& ego, const NeighbourLanes& n) {
  if (!n.change_target_lane.empty()) {
    const auto it = ego.index_of_lane.find(n.change_target_lane);
    if (it != ego.index_of_lane.end()) return it->second;
  }
  if (std::abs(n.lateral_offset_m) > kCutInOffsetM) {
    const auto it = ego.index_of_lane.find(lane_beside(n.lane_id, n.lateral_offset_m > 0.0 ? 1 : -1));
    if (it != ego.index_of_lane.end()) return it->second;
  }
  return -1;
}

// Whether a relation found by the topology rules meets the path behind the ego's front.
bool meets_behind(const EgoPathLanes& ego, const NeighbourLanes& n, const RelationResult& r) {
  if (ego.ego_index < 0 || r.ego_lane_index < 0) return false;
  // A lane the path passes again at or after the ego's lane may be met there.
  const std::string& lane = ego.lane_ids[r.ego_lane_index];
  if (ego.last_index_of_lane.at(lane) > ego.ego_index) return false;
  const bool earlier = r.ego_lane_index < ego.ego_index;
  const bool same = r.ego_lane_index == ego.ego_index;
  switch (r.relation) {
    case LaneRelation::Follow: return earlier || (same && n.lane_pos_m < ego.ego_lane_pos_m);
    case LaneRelation::CutIn:
      return earlier || (same && n.lane_pos_m < ego.ego_lane_pos_m - ego.ego_length_m);
    case LaneRelation::Merge: return earlier || same;  // it enters that lane at its start
    case LaneRelation::Crossing: {
      // Behind only when every ego lane its lanes conflict with is behind the ego's.
      for (const auto& lane_k : n.chain)
        if (const auto it = ego.foe_to_last_ego_lane.find(lane_k);
            it != ego.foe_to_last_ego_lane.end() && it->second >= ego.ego_index)
          return false;
      return earlier;
    }
    default: return false;
  }
}

RelationResult classify_by_topology(const EgoPathLanes& ego, const NeighbourLanes& n) {
  RelationResult out;
  if (const auto it = ego.index_of_lane.find(n.lane_id); it != ego.index_of_lane.end())
    return {LaneRelation::Follow, it->second, 0};
  if (const int target = cut_in_lane(ego, n); target >= 0) return {LaneRelation::CutIn, target, 0};
  // Merge: a later chain lane on the path (checked first: SUMO also makes merging
  // internal lanes foes, and a merging car stays on the path after the junction).
  for (size_t k = 1; k < n.chain.size(); ++k)
    if (const auto it = ego.index_of_lane.find(n.chain[k]); it != ego.index_of_lane.end())
      return {LaneRelation::Merge, it->second, static_cast<int>(k)};
  // Crossing: the first of its internal lanes that is a foe of an ego internal lane.
  for (size_t k = 0; k < n.chain.size(); ++k)
    if (const auto it = ego.foe_to_ego_lane.find(n.chain[k]); it != ego.foe_to_ego_lane.end())
      return {LaneRelation::Crossing, it->second, static_cast<int>(k)};
  return out;
}

}  // namespace

RelationResult classify_neighbour(const EgoPathLanes& ego, const NeighbourLanes& n, const LaneLookup& lanes) {
  // Geometry-only rule: without a lane we know, topology says nothing.
  try {
    if (n.lane_id.empty()) throw std::out_of_range("no lane");
    lanes(n.lane_id);
  } catch (const std::exception&) {
    RelationResult out;
    out.relation = LaneRelation::GeometryOnly;
    return out;
  }
  RelationResult out = classify_by_topology(ego, n);
  const bool on_beside_lane = ego.ego_beside && out.relation == LaneRelation::Follow && out.ego_lane_index == ego.ego_index;
  if (on_beside_lane)
    out.relation = LaneRelation::Beside;
  else if (meets_behind(ego, n, out))
    out.relation = LaneRelation::Behind;
  return out;
}

}  // namespace inlane::sim
