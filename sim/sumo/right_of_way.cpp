#include "sim/sumo/right_of_way.hpp"

#include <libsumo/libsumo.h>

namespace inlane::sim {

std::string junction_of_lane(const std::string& lane_id) {
  if (lane_id.size() < 2 || lane_id[0] != ':') return {};
  // ":J_e_l": drop the lane index, then the edge index (junction ids may hold '_').
  const auto lane_sep = lane_id.rfind('_');
  if (lane_sep == std::string::npos || lane_sep < 2) return {};
  const auto edge_sep = lane_id.rfind('_', lane_sep - 1);
  if (edge_sep == std::string::npos || edge_sep < 2) return {};
  return lane_id.substr(1, edge_sep - 1);
}

std::optional<JunctionEntry> next_junction_entry(const std::vector<std::string>& lane_ids,
                                                 const LinkPriority& priority, const std::string& only_junction) {
  for (size_t i = 0; i + 1 < lane_ids.size(); ++i) {
    const std::string junction = junction_of_lane(lane_ids[i + 1]);
    if (junction.empty()) continue;
    if (!only_junction.empty() && junction != only_junction) return std::nullopt;
    const std::optional<bool> has_priority = priority(lane_ids[i], lane_ids[i + 1]);
    if (!has_priority) continue;  // not a link SUMO knows (e.g. within one internal edge)
    return JunctionEntry{junction, lane_ids[i], lane_ids[i + 1], *has_priority};
  }
  return std::nullopt;
}

RightOfWay right_of_way(const std::optional<JunctionEntry>& ego, const std::optional<JunctionEntry>& neighbour) {
  if (!ego || !neighbour || ego->junction_id != neighbour->junction_id) return RightOfWay::Unknown;
  if (junction_of_lane(neighbour->from_lane) == neighbour->junction_id) return RightOfWay::Unknown;  // inside it
  if (ego->has_priority == neighbour->has_priority) return RightOfWay::Unknown;
  return neighbour->has_priority ? RightOfWay::Obstacle : RightOfWay::Ego;
}

std::optional<bool> sumo_link_priority(const std::string& from_lane, const std::string& via_lane) {
  for (const auto& link : libsumo::Lane::getLinks(from_lane))
    if (link.approachedInternal == via_lane || link.approachedLane == via_lane) return link.hasPrio;
  return std::nullopt;
}

}  // namespace inlane::sim
