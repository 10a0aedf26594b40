#include "sim/control/wait_point.hpp"

#include <algorithm>

namespace inlane::sim {

std::optional<WaitPoint> wait_point_ahead(double lane_pos_m, const LaneChain& chain, const LaneLookup& lanes) {
  if (!lanes) return std::nullopt;
  double distance = -lane_pos_m;
  for (size_t k = 0; k + 1 < chain.lane_ids.size(); ++k) {
    const LaneInfo& lane = lanes(chain.lane_ids[k]);
    distance += lane.length_m;
    if (!lane.internal()) continue;
    for (const auto& link : lane.links)
      if (!link.via_lane.empty() && link.via_lane == chain.lane_ids[k + 1])
        return WaitPoint{std::max(distance, 0.0), link.has_priority, chain.lane_ids[k + 1]};
  }
  return std::nullopt;
}

bool waits_for_ego_at(const WaitPoint& wait, const std::optional<JunctionEntry>& ego_entry, const LaneLookup& lanes) {
  if (wait.has_priority || !ego_entry || !lanes || junction_of_lane(wait.next_lane) != ego_entry->junction_id)
    return false;
  const auto& foes = lanes(wait.next_lane).internal_foes;
  return std::find(foes.begin(), foes.end(), ego_entry->via_lane) != foes.end();
}

}  // namespace inlane::sim
