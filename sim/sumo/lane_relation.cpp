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
    case LaneRelation::GeometryOnly: return "geometry_only";
  }
  return "unknown";
}

EgoPathLanes make_ego_path_lanes(const std::vector<std::string>& lane_ids, const LaneLookup& lanes) {
  EgoPathLanes ego;
  ego.lane_ids = lane_ids;
  for (size_t i = 0; i < lane_ids.size(); ++i) {
    ego.index_of_lane.emplace(lane_ids[i], static_cast<int>(i));
    const LaneInfo& info = lanes(lane_ids[i]);
    ego.edges.insert(info.edge_id);
    for (const auto& foe : info.internal_foes) ego.foe_to_ego_lane.emplace(foe, static_cast<int>(i));
  }
  return ego;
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

}  // namespace

RelationResult classify_neighbour(const EgoPathLanes& ego, const NeighbourLanes& n, const LaneLookup& lanes) {
  RelationResult out;
  // Geometry-only rule: without a lane we know, topology says nothing.
  try {
    if (n.lane_id.empty()) throw std::out_of_range("no lane");
    lanes(n.lane_id);
  } catch (const std::exception&) {
    out.relation = LaneRelation::GeometryOnly;
    return out;
  }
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

}  // namespace inlane::sim
