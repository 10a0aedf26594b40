#include "sim/control/lane_change_guard.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/sumo/polyline.hpp"
#include "sim/control/insertion_check.hpp"
#include "sim/sumo/lane_sequence.hpp"

namespace inlane::sim {
namespace {

// The neighbour of lane "EDGE_I" at index I + offset (empty for internal lanes or ids
// without an index).
std::string neighbour_lane(const std::string& lane_id, int offset) {
  if (lane_id.empty() || lane_id[0] == ':') return "";
  const auto cut = lane_id.rfind('_');
  if (cut == std::string::npos || cut + 1 >= lane_id.size()) return "";
  try {
    const int index = std::stoi(lane_id.substr(cut + 1)) + offset;
    return index < 0 ? "" : lane_id.substr(0, cut + 1) + std::to_string(index);
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace

LaneChangeGuard::LaneChangeGuard(const LaneChangeGuardOptions& options, LaneLookup lanes)
    : options_(options), lanes_(std::move(lanes)) {}

LaneChangeHazard LaneChangeGuard::assess(const EgoState& ego) {
  LaneChangeHazard out;
  if (ego.speed_mps <= 0.0) return out;
  out.left = unsafe(ego, neighbour_lane(ego.lane_id, +1));
  out.right = unsafe(ego, neighbour_lane(ego.lane_id, -1));
  return out;
}

const std::vector<CurvatureSpan>& LaneChangeGuard::lane_spans(const std::string& lane_id) {
  auto it = spans_.find(lane_id);
  if (it != spans_.end()) return it->second;
  const LaneInfo& lane = lanes_(lane_id);
  std::vector<CurvatureSpan> spans = polyline_curvature(simplify_polyline(lane.shape), 0.05, 0.0);
  const double shape_length = Polyline(lane.shape).length();
  const double scale = shape_length > 0.0 && lane.length_m > 0.0 ? lane.length_m / shape_length : 1.0;
  for (CurvatureSpan& span : spans) {
    span.s_begin_m *= scale;
    span.s_end_m *= scale;
  }
  return spans_.emplace(lane_id, std::move(spans)).first->second;
}

bool LaneChangeGuard::exists(const std::string& lane_id) {
  if (lane_id.empty() || missing_.count(lane_id) > 0) return false;
  try {
    lanes_(lane_id);
    return true;
  } catch (const std::exception&) {  // the lane cache's error for an unknown lane
    missing_.insert(lane_id);
    return false;
  }
}

bool LaneChangeGuard::unsafe(const EgoState& ego, const std::string& target) {
  if (!exists(target)) return false;
  {
    const LaneInfo& lane = lanes_(target);
    const LaneInfo& own = lanes_(ego.lane_id);
    if (lane.edge_id != own.edge_id) return false;
    const double v = ego.speed_mps;
    const double brake = std::max(0.5, -options_.limits.a_min_mps2);
    const double reach = v * (1.0 + v / brake) + 20.0;  // beyond where braking stops the car
    // The same lane position on the neighbour (parallel lanes, lengths may differ a little).
    const double pos = own.length_m > 0.0 ? ego.lane_pos_m * lane.length_m / own.length_m : ego.lane_pos_m;
    const LaneChain chain = chain_lanes(target, {}, lanes_, ego.route_edges_ahead, pos + reach);
    // The lanes' spans from the car on (s = 0 at pos on the target lane).
    std::vector<CurvatureSpan> ahead;
    double offset = -pos;
    for (const std::string& id : chain.lane_ids) {
      for (const CurvatureSpan& span : lane_spans(id))
        if (span.s_end_m + offset > 0.0) ahead.push_back({span.s_begin_m + offset, span.s_end_m + offset, span.kappa});
      offset += lanes_(id).length_m;
      if (offset > reach) break;
    }
    if (ahead.empty()) return false;
    const CurvatureFunction kappa = [&ahead](double s) { return CurvatureJet{curvature_at(ahead, s), 0.0, 0.0}; };
    const MotionState state{0.0, v, std::clamp(ego.accel_mps2, options_.limits.a_min_mps2, options_.limits.a_max_mps2)};
    return lateral_excess_when_braking(state, options_.limits, kappa, options_.horizon_s, options_.dt_s) >
           -options_.margin_mps2;
  }
}

}  // namespace inlane::sim
