#pragma once
// libsumo -> WorldSnapshot. Neighbours come from a context subscription around the ego
// (SUMO finds vehicles within the radius; we never loop over every vehicle).
#include <string>
#include <vector>

#include "sim/sumo/lane_cache.hpp"
#include "sim/sumo/world_snapshot.hpp"

namespace inlane::sim {

struct WorldReaderOptions {
  double neighbour_radius_m = 150.0;
  double leader_range_m = 250.0;
  double signal_range_m = 400.0;
};

// What became of the ego in the last step.
enum class EgoPresence { NotYetDeparted, Driving, Arrived, Teleported, Vanished };
const char* to_string(EgoPresence presence);

class SumoWorldReader {
 public:
  SumoWorldReader(std::string ego_id, const WorldReaderOptions& options, LaneCache& lanes);

  // Call once after every SUMO step, before read().
  EgoPresence update_presence();
  // The snapshot of the current step; only while the ego is Driving. Throws SumoError.
  WorldSnapshot read();
  // Ego collisions SUMO reported in the last step (each counted once per step).
  int ego_collisions_last_step() const;
  const std::string& ego_id() const { return ego_id_; }
  // True when the ego's last route edge was reached (an arrival there is the normal end).
  bool on_last_route_edge() const { return last_route_index_ + 1 >= last_route_size_ && last_route_size_ > 0; }
  // An arrival after the last read() is at the end of the route: on the last edge, or
  // close enough to the end of a last edge that one step (step_s) took it over it (a
  // 0.2 m last edge is entered and left within one step: it is never seen on it).
  bool arrival_at_route_end(double step_s) const;

 private:
  std::vector<std::string> continuation_of(const std::string& vehicle_id, const std::string& lane_id);

  std::string ego_id_;
  WorldReaderOptions options_;
  LaneCache& lanes_;
  bool departed_ = false;
  bool subscribed_ = false;
  int last_route_index_ = 0;
  int last_route_size_ = 0;
  // At the last read(): the front's distance to the end of the route when the last edge
  // is the only one ahead (the junction lanes before it not counted; else infinite),
  // and the speed.
  double last_to_route_end_m_ = 0.0;
  double last_speed_mps_ = 0.0;
};

}  // namespace inlane::sim
