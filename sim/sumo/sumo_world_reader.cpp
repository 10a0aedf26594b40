#include "sim/sumo/sumo_world_reader.hpp"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/control/sim_faults.hpp"
#include "sim/sumo/lane_relation.hpp"
#include "sim/sumo/sumo_session.hpp"

namespace inlane::sim {
namespace {

namespace ls = libsumo;

// SUMO angles are degrees clockwise from north; ours are radians CCW from +x.
double heading_from_sumo_angle(double angle_deg) { return (90.0 - angle_deg) * M_PI / 180.0; }

bool contains(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

double as_double(const ls::TraCIResults& results, int key, double fallback) {
  const auto it = results.find(key);
  if (it == results.end()) return fallback;
  const auto* value = dynamic_cast<const ls::TraCIDouble*>(it->second.get());
  return value != nullptr ? value->value : fallback;
}

std::string as_string(const ls::TraCIResults& results, int key) {
  const auto it = results.find(key);
  if (it == results.end()) return {};
  const auto* value = dynamic_cast<const ls::TraCIString*>(it->second.get());
  return value != nullptr ? value->value : std::string();
}

ls::TraCIPosition as_position(const ls::TraCIResults& results, int key) {
  const auto it = results.find(key);
  if (it == results.end()) return {};
  const auto* value = dynamic_cast<const ls::TraCIPosition*>(it->second.get());
  return value != nullptr ? *value : ls::TraCIPosition();
}

const std::vector<int> kNeighbourVariables = {ls::VAR_POSITION, ls::VAR_SPEED, ls::VAR_ACCELERATION,
                                              ls::VAR_ANGLE, ls::VAR_LANE_ID, ls::VAR_LANEPOSITION,
                                              ls::VAR_LENGTH, ls::VAR_WIDTH, ls::VAR_LANEPOSITION_LAT};

// Lane-change state bits (SUMO's LaneChangeAction, utils/common/SUMOVehicleClass.h; not in
// TraCIConstants.h): the direction it wants, and whether a gap blocks the change.
constexpr int kLcaLeft = 1 << 1;
constexpr int kLcaRight = 1 << 2;
constexpr int kLcaBlocked = 0x1f << 9;  // blocked by left/right leader/follower, overlapping

// The lane beside `lane_id` the vehicle changes into now (wanted and not blocked).
std::string change_target(const std::string& vehicle_id, const std::string& lane_id) {
  for (const int direction : {1, -1}) {
    const int state = ls::Vehicle::getLaneChangeState(vehicle_id, direction).second;
    const int wanted = direction > 0 ? kLcaLeft : kLcaRight;
    if ((state & wanted) != 0 && (state & kLcaBlocked) == 0) return lane_beside(lane_id, direction);
  }
  return {};
}

// Red, yellow, red-yellow: a vehicle is expected to stop (SUMO's link state letters).
bool is_stop_signal(char state) {
  return state == 'r' || state == 'R' || state == 'y' || state == 'Y' || state == 'u';
}

std::vector<std::string> route_after(const std::string& vehicle_id, int route_index) {
  std::vector<std::string> route = ls::Vehicle::getRoute(vehicle_id);
  const size_t first = static_cast<size_t>(std::max(route_index + 1, 0));
  if (first >= route.size()) return {};
  return std::vector<std::string>(route.begin() + static_cast<long>(first), route.end());
}

}  // namespace

const char* to_string(EgoPresence presence) {
  switch (presence) {
    case EgoPresence::NotYetDeparted: return "not yet departed";
    case EgoPresence::Driving: return "driving";
    case EgoPresence::Arrived: return "arrived";
    case EgoPresence::Teleported: return "teleported";
    case EgoPresence::Vanished: return "vanished";
  }
  return "unknown";
}

SumoWorldReader::SumoWorldReader(std::string ego_id, const WorldReaderOptions& options, LaneCache& lanes)
    : ego_id_(std::move(ego_id)), options_(options), lanes_(lanes) {}

bool SumoWorldReader::arrival_at_route_end(double step_s) const {
  if (on_last_route_edge()) return true;
  // The step's travel with a margin (SUMO's acceleration, the lane position's rounding).
  return last_to_route_end_m_ <= last_speed_mps_ * step_s + 1.0;
}

EgoPresence SumoWorldReader::update_presence() {
  try {
    if (!departed_) {
      if (!contains(ls::Simulation::getDepartedIDList(), ego_id_)) return EgoPresence::NotYetDeparted;
      departed_ = true;
    }
    if (contains(ls::Simulation::getArrivedIDList(), ego_id_)) return EgoPresence::Arrived;
    if (contains(ls::Simulation::getStartingTeleportIDList(), ego_id_)) return EgoPresence::Teleported;
    if (!subscribed_) {
      ls::Vehicle::subscribeContext(ego_id_, ls::CMD_GET_VEHICLE_VARIABLE, options_.neighbour_radius_m,
                                    kNeighbourVariables);
      subscribed_ = true;
    }
    // A vehicle that is neither arrived nor teleporting but gone was removed (TraCI,
    // collision action "remove", ...).
    if (ls::Vehicle::getLaneID(ego_id_).empty()) return EgoPresence::Vanished;
    return EgoPresence::Driving;
  } catch (const ls::TraCIException& e) {
    return EgoPresence::Vanished;
  }
}

std::vector<std::string> SumoWorldReader::continuation_of(const std::string& vehicle_id, const std::string& lane_id) {
  const auto best = ls::Vehicle::getBestLanes(vehicle_id);
  for (const auto& entry : best)
    if (entry.laneID == lane_id) return entry.continuationLanes;
  // On an internal lane SUMO reports the lanes after the junction: take the entry of the
  // lane this internal lane leads to.
  if (!lane_id.empty() && lane_id[0] == ':') {
    std::string current = lane_id;
    for (int hop = 0; hop < 8; ++hop) {
      const LaneInfo& info = lanes_.get(current);
      if (info.links.empty()) break;
      const std::string& next = info.links.front().to_lane;
      for (const auto& entry : best)
        if (entry.laneID == next) return entry.continuationLanes;
      if (info.links.front().via_lane.empty() || info.links.front().via_lane == current) break;
      current = info.links.front().via_lane;
    }
    if (!best.empty()) return best.front().continuationLanes;
  }
  return {};
}

WorldSnapshot SumoWorldReader::read() {
  WorldSnapshot w;
  try {
    w.time_s = ls::Simulation::getTime();
    EgoState& e = w.ego;
    e.id = ego_id_;
    const auto pos = ls::Vehicle::getPosition(ego_id_);
    e.x = pos.x;
    e.y = pos.y;
    e.heading_rad = heading_from_sumo_angle(ls::Vehicle::getAngle(ego_id_));
    e.speed_mps = ls::Vehicle::getSpeed(ego_id_);
    e.accel_mps2 = ls::Vehicle::getAcceleration(ego_id_);
    e.length_m = ls::Vehicle::getLength(ego_id_);
    e.width_m = ls::Vehicle::getWidth(ego_id_);
    e.min_gap_m = ls::Vehicle::getMinGap(ego_id_);
    e.lane_id = ls::Vehicle::getLaneID(ego_id_);
    e.lane_pos_m = ls::Vehicle::getLanePosition(ego_id_);
    e.edge_id = ls::Vehicle::getRoadID(ego_id_);
    e.route_index = ls::Vehicle::getRouteIndex(ego_id_);
    e.route_edges_ahead = route_after(ego_id_, e.route_index);
    e.route_size = e.route_index + 1 + static_cast<int>(e.route_edges_ahead.size());
    e.allowed_speed_mps = ls::Vehicle::getAllowedSpeed(ego_id_);
    e.continuation_lanes = continuation_of(ego_id_, e.lane_id);
    for (const auto& entry : ls::Vehicle::getBestLanes(ego_id_))
      if (entry.bestLaneOffset == 0 && entry.allowsContinuation) {
        e.best_lane_id = entry.laneID;
        e.best_continuation_lanes = entry.continuationLanes;
        break;
      }
    // Edges where a neighbour's lane change can bring it onto the ego's lanes.
    std::vector<std::string> ego_edges = {e.edge_id};
    for (size_t i = 0; i < e.route_edges_ahead.size() && i < 3; ++i) ego_edges.push_back(e.route_edges_ahead[i]);
    last_route_index_ = e.route_index;
    last_route_size_ = e.route_size;
    last_speed_mps_ = e.speed_mps;
    last_to_route_end_m_ = std::numeric_limits<double>::infinity();
    if (e.route_edges_ahead.size() == 1 && !e.lane_id.empty())
      last_to_route_end_m_ = lanes_.get(e.lane_id).length_m - e.lane_pos_m + lanes_.get(e.route_edges_ahead[0] + "_0").length_m;

    for (const auto& [id, vars] : ls::Vehicle::getContextSubscriptionResults(ego_id_)) {
      if (id == ego_id_) continue;
      NeighbourState n;
      n.id = id;
      const auto p = as_position(vars, ls::VAR_POSITION);
      n.x = p.x;
      n.y = p.y;
      n.heading_rad = heading_from_sumo_angle(as_double(vars, ls::VAR_ANGLE, 0.0));
      n.speed_mps = as_double(vars, ls::VAR_SPEED, 0.0);
      n.accel_mps2 = as_double(vars, ls::VAR_ACCELERATION, 0.0);
      n.length_m = as_double(vars, ls::VAR_LENGTH, 5.0);
      n.width_m = as_double(vars, ls::VAR_WIDTH, 1.8);
      n.lane_id = as_string(vars, ls::VAR_LANE_ID);
      n.lane_pos_m = as_double(vars, ls::VAR_LANEPOSITION, 0.0);
      n.lateral_offset_m = as_double(vars, ls::VAR_LANEPOSITION_LAT, 0.0);
      // Teleporting vehicles have no lane: they are nowhere on the road.
      if (n.lane_id.empty() || !std::isfinite(n.x) || std::abs(n.x) > 1e12) continue;
      try {
        n.continuation_lanes = continuation_of(id, n.lane_id);
        if (contains(ego_edges, lanes_.get(n.lane_id).edge_id)) n.change_target_lane = change_target(id, n.lane_id);
        n.route_edges_ahead = route_after(id, ls::Vehicle::getRouteIndex(id));
        for (const auto& tls : ls::Vehicle::getNextTLS(id)) {
          if (is_stop_signal(tls.state)) n.red_light_ahead_m = tls.dist;
          break;  // only the next light matters within a horizon
        }
      } catch (const ls::TraCIException&) {
        // Gone since the step's subscription results (removed by a TraCI client, e.g.
        // another attached one; INLANE_FAULT=leader_removed): it is nowhere now.
        continue;
      }
      w.neighbours.push_back(std::move(n));
    }

    for (const auto& tls : ls::Vehicle::getNextTLS(ego_id_)) {
      if (tls.dist > options_.signal_range_m) continue;
      if (is_stop_signal(tls.state)) w.signals.push_back({tls.id, tls.dist, tls.state});
    }
    for (const auto& stop : ls::Vehicle::getNextStops(ego_id_)) {
      // Waypoints (speed > 0) are passed, not served.
      if (stop.speed > 0.0) continue;
      w.stops.push_back({stop.lane, stop.endPos, stop.duration});
    }

    const auto leader = ls::Vehicle::getLeader(ego_id_, options_.leader_range_m);
    if (!leader.first.empty()) {
      try {
        w.leader_speed_mps = ls::Vehicle::getSpeed(leader.first);
        w.leader_id = leader.first;
        // getLeader measures from the ego's front bumper + minGap to the leader's rear.
        w.leader_gap_m = leader.second + e.min_gap_m;
      } catch (const ls::TraCIException&) {
        w.leader_speed_mps = 0.0;  // removed since the step (as above): no leader
      }
    }
    apply_snapshot_faults(w);  // test-only (INLANE_FAULT); nothing otherwise
  } catch (const ls::TraCIException& ex) {
    throw SumoError(std::string("SUMO while reading the world: ") + ex.what());
  }
  return w;
}

int SumoWorldReader::ego_collisions_last_step() const {
  int count = 0;
  try {
    for (const auto& c : ls::Simulation::getCollisions())
      if (c.collider == ego_id_ || c.victim == ego_id_) ++count;
  } catch (const ls::TraCIException&) {
  }
  return count;
}

}  // namespace inlane::sim
