#include "sim/sumo/neighbour_relations.hpp"

#include <algorithm>
#include <exception>
#include <iterator>

namespace inlane::sim {
namespace {

bool meets_at_junction(LaneRelation r) { return r == LaneRelation::Merge || r == LaneRelation::Crossing; }
bool is_internal(const std::string& lane_id) { return !lane_id.empty() && lane_id[0] == ':'; }

// Along its chain from its front to the start of chain lane k.
double distance_to_chain_lane(const LaneChain& chain, int k, double lane_pos_m, const LaneLookup& lanes) {
  double d = -lane_pos_m;
  for (int i = 0; i < k && i < static_cast<int>(chain.lane_ids.size()); ++i) d += lanes(chain.lane_ids[i]).length_m;
  return std::max(d, 0.0);
}

}  // namespace

NeighbourRelations NeighbourRelationAssessor::assess(const WorldSnapshot& world, const GuideLineTracker& guide,
                                                     bool line_rebuilt, const LaneLookup& lanes) {
  if (line_rebuilt || !have_path_) {
    ego_path_ = make_ego_path_lanes(guide.lanes().lane_ids(), lanes);
    have_path_ = true;
  }
  try {
    place_ego(ego_path_, world.ego.lane_id, world.ego.lane_pos_m, world.ego.length_m, lanes);
  } catch (const std::exception&) {
    ego_path_.ego_index = -1;  // a lane we cannot look up: nothing is Behind
  }
  world_ego_lane_ = world.ego.lane_id;
  NeighbourRelations out;
  if (world.neighbours.empty()) return out;
  const auto& ego = world.ego;
  const double reach = ego.lane_pos_m + options_.ego_max_speed_mps * options_.horizon_s;
  const LaneChain ego_chain = chain_lanes(ego.lane_id, ego.continuation_lanes, lanes, ego.route_edges_ahead, reach);
  out.ego_entry = next_junction_entry(ego_chain.lane_ids, priority_);
  // SUMO makes a yielding car wait at the end of the lane before the link (the stop line,
  // or a wait point inside the junction for a left turn).
  if (out.ego_entry) {
    const auto end = guide.s_of(out.ego_entry->from_lane, lanes(out.ego_entry->from_lane).length_m);
    if (end) out.yield_line_s = *end - options_.stop_margin_m;
    out.ego_junction = junction_span(*out.ego_entry, ego_chain.lane_ids, guide, lanes);
  }
  out.neighbours.reserve(world.neighbours.size());
  for (const auto& n : world.neighbours) {
    out.neighbours.push_back(assess_one(n, guide, lanes, out.ego_entry));
    if (out.neighbours.back().lanes.relation == LaneRelation::None) ++out.dropped;
  }
  return out;
}

NeighbourAssessment NeighbourRelationAssessor::assess_one(const NeighbourState& n, const GuideLineTracker& guide,
                                                          const LaneLookup& lanes,
                                                          const std::optional<JunctionEntry>& ego_entry) const {
  NeighbourAssessment a;
  const double wanted = predicted_travel_m(n, options_.predictor) + n.length_m + 5.0;
  NeighbourLanes facts{n.lane_id, {}, n.change_target_lane, n.lateral_offset_m, n.lane_pos_m, n.length_m};
  try {
    a.chain = chain_lanes(n.lane_id, n.continuation_lanes, lanes, n.route_edges_ahead, n.lane_pos_m + wanted);
    facts.chain = a.chain.lane_ids;
  } catch (const std::exception&) {
    facts.lane_id.clear();  // lanes SUMO cannot report: the geometry-only rule
    a.chain = {};
  }
  a.chain_start_pos_m = n.lane_pos_m;
  a.lanes = classify_neighbour(ego_path_, facts, lanes);
  switch (a.lanes.relation) {
    case LaneRelation::None:
    case LaneRelation::Behind:
    case LaneRelation::Beside:
    case LaneRelation::GeometryOnly: return a;
    case LaneRelation::CutIn: {
      // Predicted along the lane it moves into, from the same lane position.
      const std::string& target = ego_path_.lane_ids[a.lanes.ego_lane_index];
      a.chain = chain_lanes(target, {}, lanes, n.route_edges_ahead, n.lane_pos_m + wanted);
      a.meet_distance_m = 0.0;
      return a;
    }
    case LaneRelation::Follow: a.meet_distance_m = 0.0; return a;
    case LaneRelation::Merge:
    case LaneRelation::Crossing: break;
  }
  a.meet_distance_m = distance_to_chain_lane(a.chain, a.lanes.chain_index, n.lane_pos_m, lanes);
  if (const auto s_meet = guide.s_of(ego_path_.lane_ids[a.lanes.ego_lane_index], 0.0))
    a.ego_meet_distance_m = *s_meet - guide.ego_s();
  if (ego_entry && meets_at_junction(a.lanes.relation))
    a.right_of_way = right_of_way(ego_entry, next_junction_entry(a.chain.lane_ids, priority_, ego_entry->junction_id));
  if (merges_behind(a, is_internal(n.lane_id), is_internal(world_ego_lane_), options_.merge_order_margin_m)) {
    a.lanes.relation = LaneRelation::Behind;
    return a;
  }
  set_window(a, guide, lanes);
  return a;
}

std::optional<JunctionSpan> junction_span(const JunctionEntry& entry, const std::vector<std::string>& lane_ids,
                                          const GuideLineTracker& guide, const LaneLookup& lanes) {
  if (is_internal(entry.from_lane)) return std::nullopt;
  const auto via = std::find(lane_ids.begin(), lane_ids.end(), entry.via_lane);
  if (via == lane_ids.end()) return std::nullopt;
  auto last = via;
  while (std::next(last) != lane_ids.end() && junction_of_lane(*std::next(last)) == entry.junction_id) ++last;
  bool has_foes = false;
  for (auto it = via; it != std::next(last); ++it) has_foes = has_foes || !lanes(*it).internal_foes.empty();
  const auto entry_s = guide.s_of(entry.from_lane, lanes(entry.from_lane).length_m);
  const auto exit_s = guide.s_of(*last, lanes(*last).length_m);
  if (!entry_s || !exit_s || *exit_s < *entry_s) return std::nullopt;
  return JunctionSpan{entry.junction_id, *entry_s, *exit_s, has_foes};
}

bool merges_behind(const NeighbourAssessment& a, bool neighbour_inside, bool ego_inside, double margin_m) {
  // Inside the junction (either car on an internal lane) the merge goes by distance to
  // it; before it, by the links' priorities (right_of_way; a car with priority is
  // yielded to however far it is) and the path-time graph.
  if (a.lanes.relation != LaneRelation::Merge || a.right_of_way == RightOfWay::Obstacle) return false;
  if (a.ego_meet_distance_m < 0.0 || !(neighbour_inside || ego_inside)) return false;
  return a.meet_distance_m > a.ego_meet_distance_m + margin_m;
}

void NeighbourRelationAssessor::set_window(NeighbourAssessment& a, const GuideLineTracker& guide,
                                           const LaneLookup& lanes) const {
  int first = a.lanes.ego_lane_index;
  // A merge conflicts from the junction on: the ego's internal lane before the shared one.
  if (a.lanes.relation == LaneRelation::Merge && first > 0 && lanes(ego_path_.lane_ids[first - 1]).internal()) --first;
  const std::string& from_lane = ego_path_.lane_ids[first];
  int last = a.lanes.ego_lane_index;
  // A crossing's zone spans every ego lane its conflicting lane is a foe of (consecutive
  // internal lanes of one junction).
  if (a.lanes.relation == LaneRelation::Crossing && a.lanes.chain_index >= 0) {
    const auto it = ego_path_.foe_to_last_ego_lane.find(a.chain.lane_ids[a.lanes.chain_index]);
    if (it != ego_path_.foe_to_last_ego_lane.end()) last = std::max(last, it->second);
  }
  const std::string& to_lane = ego_path_.lane_ids[last];
  const auto s_from = guide.s_of(from_lane, 0.0);
  if (s_from) a.block_from_s = *s_from - options_.conflict_margin_m;
  if (a.lanes.relation != LaneRelation::Crossing) return;
  const auto s_to = guide.s_of(to_lane, lanes(to_lane).length_m);
  if (s_to) a.block_to_s = *s_to + options_.conflict_margin_m;
}

}  // namespace inlane::sim
