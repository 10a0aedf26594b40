#include "sim/control/sim_faults.hpp"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <cstdio>

#include "planner/solvers/fault_injection.hpp"

namespace inlane::sim {
namespace {

// How far ego_teleported moves the ego along its lane.
constexpr double kTeleport_m = 30.0;

std::string at_time(double t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, " at t = %.1f s", t);
  return buf;
}

// Each fault waits until it can bite (a leader to remove, room on the lane).
void remove_leader(const std::string& ego, double t) {
  const auto leader = libsumo::Vehicle::getLeader(ego, 250.0);
  if (leader.first.empty() || !fault::take_event(fault::Kind::LeaderRemoved)) return;
  libsumo::Vehicle::remove(leader.first);
  fault::note(fault::Kind::LeaderRemoved, "vehicle '" + leader.first + "' " + std::to_string(leader.second) +
                                              " m ahead of '" + ego + "' removed" + at_time(t));
}

void teleport_ego(const std::string& ego, double t) {
  const std::string lane = libsumo::Vehicle::getLaneID(ego);
  if (lane.empty() || lane[0] == ':') return;  // on a junction: wait for a normal lane
  const double pos = libsumo::Vehicle::getLanePosition(ego);
  const double to = pos + kTeleport_m;
  if (to > libsumo::Lane::getLength(lane) - 1.0 || !fault::take_event(fault::Kind::EgoTeleported)) return;
  libsumo::Vehicle::moveTo(ego, lane, to, libsumo::MOVE_TELEPORT);
  fault::note(fault::Kind::EgoTeleported,
              "'" + ego + "' moved from " + std::to_string(pos) + " to " + std::to_string(to) + " m on '" + lane + "'" +
                  at_time(t));
}

}  // namespace

void apply_sim_faults(double t_s, const std::string& ego_id) {
  if (!fault::enabled()) return;
  fault::set_time(t_s);
  if (ego_id.empty() || !libsumo::Simulation::isLoaded()) return;
  const auto departed = libsumo::Vehicle::getIDList();
  if (std::find(departed.begin(), departed.end(), ego_id) == departed.end()) return;
  if (fault::active(fault::Kind::LeaderRemoved)) remove_leader(ego_id, t_s);
  if (fault::active(fault::Kind::EgoTeleported)) teleport_ego(ego_id, t_s);
  if (fault::active(fault::Kind::SimEnd) && fault::take_event(fault::Kind::SimEnd)) {
    fault::note(fault::Kind::SimEnd, "SUMO closed" + at_time(t_s));
    libsumo::Simulation::close("inlane fault injection: sim_end");
  }
}

void apply_snapshot_faults(WorldSnapshot& world) {
  if (!fault::enabled() || !fault::active(fault::Kind::NeighbourRouteEmpty)) return;
  for (NeighbourState& n : world.neighbours) {
    n.route_edges_ahead.clear();
    n.continuation_lanes.clear();
    fault::note(fault::Kind::NeighbourRouteEmpty, "first: '" + n.id + "'");
  }
}

}  // namespace inlane::sim
