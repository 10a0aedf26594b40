#pragma once
// Lanes never change during a run: read each from libsumo once. Before planning runs on
// several threads, preload() reads every lane of the network; from then on the cache is
// read-only (safe to share between threads) and never calls libsumo, so that libsumo is
// called from the main thread alone. Link priorities at traffic lights change with the
// signal (SUMO: a link has priority while its state letter is upper case):
// refresh_signals() reads them, on the main thread, once a step.
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "sim/sumo/lane_info.hpp"
#include "sim/sumo/right_of_way.hpp"

namespace inlane::sim {

class LaneCache {
 public:
  // Throws SumoError for unknown lanes.
  const LaneInfo& get(const std::string& lane_id);
  LaneLookup lookup() {
    return [this](const std::string& id) -> const LaneInfo& { return get(id); };
  }
  // Every lane of the loaded network; then frozen (get() of an unknown id throws).
  // Returns the number of lanes.
  size_t preload();
  bool frozen() const { return frozen_; }
  // The current state of every traffic light (after preload; a SUMO step changes them).
  void refresh_signals();
  // SUMO's priority of the link from_lane -> via_lane (a normal or internal lane), from
  // the cached links; none when there is no such link.
  std::optional<bool> link_priority(const std::string& from_lane, const std::string& via_lane);
  LinkPriority link_priority_function() {
    return [this](const std::string& from, const std::string& via) { return link_priority(from, via); };
  }

 private:
  const LaneInfo& load(const std::string& lane_id);
  std::unordered_map<std::string, LaneInfo> lanes_;
  bool frozen_ = false;
  // Signalised links, "from\nvia" -> (index into signal_states_, link index), and each
  // traffic light's state string as of the last refresh.
  std::unordered_map<std::string, std::pair<size_t, size_t>> signal_links_;
  std::vector<std::string> signal_ids_;
  std::vector<std::string> signal_states_;
};

}  // namespace inlane::sim
