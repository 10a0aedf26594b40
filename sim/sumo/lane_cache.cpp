#include "sim/sumo/lane_cache.hpp"

#include <libsumo/libsumo.h>

#include "sim/sumo/sumo_session.hpp"

namespace inlane::sim {

const LaneInfo& LaneCache::get(const std::string& lane_id) {
  auto found = lanes_.find(lane_id);
  if (found != lanes_.end()) return found->second;
  LaneInfo info;
  info.id = lane_id;
  try {
    for (const auto& p : libsumo::Lane::getShape(lane_id).value) info.shape.push_back({p.x, p.y});
    info.length_m = libsumo::Lane::getLength(lane_id);
    info.edge_id = libsumo::Lane::getEdgeID(lane_id);
    info.max_speed_mps = libsumo::Lane::getMaxSpeed(lane_id);
    for (const auto& link : libsumo::Lane::getLinks(lane_id))
      info.links.push_back({link.approachedLane, link.approachedInternal});
    if (info.internal()) info.internal_foes = libsumo::Lane::getInternalFoes(lane_id);
  } catch (const libsumo::TraCIException& e) {
    throw SumoError("SUMO lane '" + lane_id + "': " + e.what());
  }
  return lanes_.emplace(lane_id, std::move(info)).first->second;
}

}  // namespace inlane::sim
