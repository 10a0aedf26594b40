#include "sim/io/stall_log.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/io/atomic_file.hpp"
#include "sim/io/steps_csv.hpp"

namespace inlane::sim {
namespace {

bool foe_holds_at_junction(const NeighbourRelations& relations, const WorldSnapshot& world, double ego_s) {
  const bool ego_inside = !world.ego.lane_id.empty() && world.ego.lane_id[0] == ':';
  const bool ego_at_line = relations.yield_line_s && *relations.yield_line_s - ego_s <= kStallExcuseRangeM;
  if (!ego_inside && !ego_at_line) return false;
  for (size_t i = 0; i < relations.neighbours.size(); ++i) {
    const NeighbourAssessment& a = relations.neighbours[i];
    const LaneRelation r = a.lanes.relation;
    if (r != LaneRelation::Crossing && r != LaneRelation::Merge) continue;
    if (a.right_of_way == RightOfWay::Ego) continue;
    const NeighbourState& n = world.neighbours[i];
    const double v = n.speed_mps;
    // Without priority known, a foe standing before its link does not take the junction
    // from the ego (if SUMO's junction model holds the ego for it, sumo_held says so).
    const bool inside = !n.lane_id.empty() && n.lane_id[0] == ':';
    if (a.right_of_way == RightOfWay::Unknown && v < kStallSpeedMps && !inside) continue;
    if (a.meet_distance_m <= std::max(kStallExcuseRangeM, kFoeLookaheadS * v)) return true;
    // A foe with priority also holds the ego while it arrives before the ego, from rest,
    // could clear the conflict and leave it the lookahead's gap: SUMO's junction model
    // kept a10kw's town27 at rest (4.7 m before its merge) for town26, 17 m and 5.8 s
    // away at 2.9 m/s, even when the plan went (the plan then commanded 1-2 m/s).
    if (a.right_of_way == RightOfWay::Obstacle && v >= kStallSpeedMps && a.ego_meet_distance_m >= 0.0) {
      const double clear_s = std::sqrt(2.0 * (a.ego_meet_distance_m + world.ego.length_m) / kClearAccelMps2);
      if (a.meet_distance_m <= v * (kFoeLookaheadS + clear_s)) return true;
    }
  }
  return false;
}

// A car merging into the ego's lanes whose front is nearer the merge point than the
// ego's: it enters first, so it is the ego's leader there, although libsumo's getLeader
// (which looks along the ego's own lanes) does not report it yet.
bool merging_leader(const NeighbourRelations& relations, const WorldSnapshot& world) {
  for (size_t i = 0; i < relations.neighbours.size(); ++i) {
    const NeighbourAssessment& a = relations.neighbours[i];
    if (a.lanes.relation != LaneRelation::Merge || a.ego_meet_distance_m < 0.0) continue;
    const double gap = a.ego_meet_distance_m - a.meet_distance_m - world.neighbours[i].length_m;
    if (a.meet_distance_m < a.ego_meet_distance_m && gap <= kStallExcuseRangeM) return true;
  }
  return false;
}

// Waiting before an intersection whose far side has no room: a leader beyond it (or in
// it) nearer than the junction's length plus the ego's length and min gap (SUMO's
// drivers do not enter then either; sim/control/keep_clear.hpp).
bool exit_blocked(const NeighbourRelations& relations, const WorldSnapshot& world, double ego_s) {
  if (!relations.ego_junction || !relations.ego_junction->has_foes || world.leader_gap_m < 0.0) return false;
  const JunctionSpan& span = *relations.ego_junction;
  if (span.entry_s - ego_s > kStallExcuseRangeM) return false;
  const double room_needed = span.exit_s - ego_s + world.ego.length_m + world.ego.min_gap_m;
  return world.leader_gap_m <= room_needed + kStallExcuseRangeM;
}

}  // namespace

std::string stand_reason(const WorldSnapshot& world, const NeighbourRelations& relations, double ego_s,
                         bool sumo_held) {
  if (sumo_held) return "sumo_rules";
  if (world.leader_gap_m >= 0.0 && world.leader_gap_m <= kStallExcuseRangeM) return "leader";
  if (merging_leader(relations, world)) return "merging_leader";
  for (const auto& signal : world.signals)
    if (signal.distance_m <= kStallExcuseRangeM) return "signal";
  for (const auto& stop : world.stops)
    if (stop.lane_id == world.ego.lane_id && stop.end_pos_m - world.ego.lane_pos_m <= kStallExcuseRangeM)
      return "stop";
  if (foe_holds_at_junction(relations, world, ego_s)) return "junction_foe";
  if (exit_blocked(relations, world, ego_s)) return "junction_exit";
  return {};
}

void StallLog::add(bool stalled, double t_s, double step_s, double s_m, double x, double y,
                   const std::string& held_by, double bound_ahead_m) {
  if (!stalled) {
    finish();
    return;
  }
  if (!open_) {
    current_ = StallRecord{t_s - step_s, t_s, s_m, x, y, held_by, bound_ahead_m};
    open_ = true;
  }
  current_.t_end_s = t_s;
}

void StallLog::finish() {
  if (open_ && current_.duration_s() >= kMinStallS - 1e-9) stalls_.push_back(current_);
  open_ = false;
}

double StallLog::stalled_s() const {
  double total = 0.0;
  for (const auto& s : stalls_) total += s.duration_s();
  return total;
}

void StallLog::write_csv(const std::string& path) const {
  std::ostringstream out;
  out << "t_start,t_end,duration,s,x,y,held_by,bound_ahead_m\n";
  for (const auto& s : stalls_)
    out << csv_number(s.t_start_s) << ',' << csv_number(s.t_end_s) << ',' << csv_number(s.duration_s()) << ','
        << csv_number(s.s_m) << ',' << csv_number(s.x) << ',' << csv_number(s.y) << ',' << s.held_by << ','
        << csv_number(s.bound_ahead_m) << '\n';
  write_file_atomically(path, out.str());
}

}  // namespace inlane::sim
