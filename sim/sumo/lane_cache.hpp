#pragma once
// Lanes never change during a run: read each from libsumo once.
#include <string>
#include <unordered_map>

#include "sim/sumo/lane_info.hpp"

namespace inlane::sim {

class LaneCache {
 public:
  const LaneInfo& get(const std::string& lane_id);  // throws SumoError for unknown lanes
  LaneLookup lookup() {
    return [this](const std::string& id) -> const LaneInfo& { return get(id); };
  }

 private:
  std::unordered_map<std::string, LaneInfo> lanes_;
};

}  // namespace inlane::sim
