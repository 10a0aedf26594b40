#include "sim/sumo/lane_cache.hpp"

#include <libsumo/libsumo.h>

#include "sim/sumo/sumo_session.hpp"

namespace inlane::sim {
namespace {

std::string link_key(const std::string& from_lane, const std::string& via_lane) { return from_lane + '\n' + via_lane; }

}  // namespace

const LaneInfo& LaneCache::get(const std::string& lane_id) {
  auto found = lanes_.find(lane_id);
  if (found != lanes_.end()) return found->second;
  if (frozen_) throw SumoError("SUMO lane '" + lane_id + "': not in the network");
  return load(lane_id);
}

const LaneInfo& LaneCache::load(const std::string& lane_id) {
  LaneInfo info;
  info.id = lane_id;
  try {
    for (const auto& p : libsumo::Lane::getShape(lane_id).value) info.shape.push_back({p.x, p.y});
    info.length_m = libsumo::Lane::getLength(lane_id);
    info.edge_id = libsumo::Lane::getEdgeID(lane_id);
    info.max_speed_mps = libsumo::Lane::getMaxSpeed(lane_id);
    for (const auto& link : libsumo::Lane::getLinks(lane_id))
      info.links.push_back({link.approachedLane, link.approachedInternal, link.hasPrio});
    if (info.internal()) info.internal_foes = libsumo::Lane::getInternalFoes(lane_id);
  } catch (const libsumo::TraCIException& e) {
    throw SumoError("SUMO lane '" + lane_id + "': " + e.what());
  }
  return lanes_.insert_or_assign(lane_id, std::move(info)).first->second;
}

size_t LaneCache::preload() {
  if (frozen_) return lanes_.size();
  std::vector<std::string> ids;
  try {
    ids = libsumo::Lane::getIDList();
  } catch (const libsumo::TraCIException& e) {
    throw SumoError(std::string("SUMO lane list: ") + e.what());
  }
  lanes_.reserve(ids.size());
  for (const std::string& id : ids)
    if (lanes_.count(id) == 0) load(id);
  try {
    signal_ids_ = libsumo::TrafficLight::getIDList();
    for (size_t k = 0; k < signal_ids_.size(); ++k) {
      const auto links = libsumo::TrafficLight::getControlledLinks(signal_ids_[k]);
      for (size_t index = 0; index < links.size(); ++index)
        for (const libsumo::TraCILink& link : links[index]) {
          // The link is known by its via lane (internal) or, without one, its target.
          signal_links_[link_key(link.fromLane, link.viaLane.empty() ? link.toLane : link.viaLane)] = {k, index};
          if (!link.viaLane.empty()) signal_links_[link_key(link.fromLane, link.toLane)] = {k, index};
        }
    }
  } catch (const libsumo::TraCIException& e) {
    throw SumoError(std::string("SUMO traffic lights: ") + e.what());
  }
  frozen_ = true;
  refresh_signals();
  return lanes_.size();
}

void LaneCache::refresh_signals() {
  signal_states_.resize(signal_ids_.size());
  try {
    for (size_t k = 0; k < signal_ids_.size(); ++k)
      signal_states_[k] = libsumo::TrafficLight::getRedYellowGreenState(signal_ids_[k]);
  } catch (const libsumo::TraCIException& e) {
    throw SumoError(std::string("SUMO traffic light state: ") + e.what());
  }
}

std::optional<bool> LaneCache::link_priority(const std::string& from_lane, const std::string& via_lane) {
  if (!frozen_) {  // not preloaded: ask SUMO (as the lanes, lazily)
    get(from_lane);
    return sumo_link_priority(from_lane, via_lane);
  }
  if (auto found = signal_links_.find(link_key(from_lane, via_lane)); found != signal_links_.end()) {
    const std::string& state = signal_states_[found->second.first];
    const size_t index = found->second.second;
    if (index < state.size()) return state[index] >= 'A' && state[index] <= 'Z';
  }
  for (const LaneLink& link : get(from_lane).links)
    if (link.via_lane == via_lane || link.to_lane == via_lane) return link.has_priority;
  return std::nullopt;
}

}  // namespace inlane::sim
