#include "sim/sumo/lane_sequence.hpp"

#include <algorithm>
#include <cmath>

namespace inlane::sim {
namespace {

// Chained internal lanes (internal junctions) are short; this only stops a bad net
// from looping forever.
constexpr int kMaxInternalChain = 8;

double shape_length(const std::vector<Point2>& shape) {
  double total = 0.0;
  for (size_t i = 1; i < shape.size(); ++i)
    total += std::hypot(shape[i].x - shape[i - 1].x, shape[i].y - shape[i - 1].y);
  return total;
}

// Points of `shape` from arc length s0 to s1 (both clamped), interpolated at the ends.
std::vector<Point2> cut_shape(const std::vector<Point2>& shape, double s0, double s1) {
  std::vector<Point2> out;
  if (shape.empty()) return out;
  const Polyline line(shape);
  if (line.empty()) return {shape.front()};
  s0 = std::clamp(s0, 0.0, line.length());
  s1 = std::clamp(s1, s0, line.length());
  out.push_back(line.point_at(s0));
  const auto& s = line.arc_lengths();
  for (size_t i = 0; i < s.size(); ++i)
    if (s[i] > s0 && s[i] < s1) out.push_back(line.points()[i]);
  out.push_back(line.point_at(s1));
  return out;
}

// Appends to `chain` the lanes leading from `from` to the normal lane `target`.
bool link_to(const std::string& from, const std::string& target, const LaneLookup& lanes,
             std::vector<std::string>& chain) {
  std::string current = from;
  for (int hop = 0; hop < kMaxInternalChain; ++hop) {
    const LaneInfo& info = lanes(current);
    const LaneLink* chosen = nullptr;
    for (const auto& link : info.links)
      if (link.to_lane == target) {
        chosen = &link;
        break;
      }
    if (chosen == nullptr) return false;
    if (chosen->via_lane.empty() || chosen->via_lane == current) {
      chain.push_back(target);
      return true;
    }
    chain.push_back(chosen->via_lane);
    current = chosen->via_lane;
  }
  return false;
}

}  // namespace

std::vector<std::string> LaneSequence::lane_ids() const {
  std::vector<std::string> ids;
  ids.reserve(lanes.size());
  for (const auto& lane : lanes) ids.push_back(lane.lane_id);
  return ids;
}

int LaneSequence::index_of(const std::string& lane_id, int from) const {
  for (int i = std::max(from, 0); i < static_cast<int>(lanes.size()); ++i)
    if (lanes[i].lane_id == lane_id) return i;
  return -1;
}

std::optional<double> LaneSequence::s_at(const std::string& lane_id, double lane_pos_m, int from) const {
  const int i = index_of(lane_id, from);
  if (i < 0) return std::nullopt;
  const LaneSpan& span = lanes[i];
  const double offset = (i == 0) ? first_lane_pos_m : 0.0;
  // The last lane may be cut short: scale lane positions, then clamp to the part kept.
  const double along = std::max(lane_pos_m - offset, 0.0) * span.path_m_per_lane_m;
  return span.start_s + std::min(along, span.shape_length_m);
}

double LaneSequence::speed_limit_at(double s) const {
  if (lanes.empty()) return 0.0;
  for (const auto& lane : lanes)
    if (s < lane.start_s + lane.shape_length_m) return lane.speed_limit_mps;
  return lanes.back().speed_limit_mps;
}

LaneChain chain_lanes(const std::string& current_lane, const std::vector<std::string>& continuation,
                      const LaneLookup& lanes, const std::vector<std::string>& route_edges_ahead,
                      double max_length_m) {
  LaneChain chain;
  chain.lane_ids.push_back(current_lane);
  double length = lanes(current_lane).length_m;
  size_t next = 0;
  if (!continuation.empty() && continuation.front() == current_lane) next = 1;
  for (; next < continuation.size() && length < max_length_m; ++next) {
    if (continuation[next].empty()) continue;
    const size_t before = chain.lane_ids.size();
    if (!link_to(chain.lane_ids.back(), continuation[next], lanes, chain.lane_ids)) {
      chain.complete = false;
      break;
    }
    for (size_t k = before; k < chain.lane_ids.size(); ++k) length += lanes(chain.lane_ids[k]).length_m;
  }
  // On an internal lane, reach the next normal lane first.
  for (int hop = 0; chain.complete && hop < kMaxInternalChain && lanes(chain.lane_ids.back()).internal(); ++hop) {
    const LaneInfo& info = lanes(chain.lane_ids.back());
    if (info.links.empty()) break;
    const LaneLink& link = info.links.front();
    chain.lane_ids.push_back(link.via_lane.empty() || link.via_lane == info.id ? link.to_lane : link.via_lane);
    length += lanes(chain.lane_ids.back()).length_m;
  }
  // Then the rest of the route, edge by edge.
  if (chain.complete) {
    const std::string& last_edge = lanes(chain.lane_ids.back()).edge_id;
    auto edge = std::find(route_edges_ahead.begin(), route_edges_ahead.end(), last_edge);
    edge = edge == route_edges_ahead.end() ? route_edges_ahead.begin() : edge + 1;
    if (!route_edges_ahead.empty() && lanes(chain.lane_ids.back()).edge_id == route_edges_ahead.back())
      edge = route_edges_ahead.end();
    for (; edge != route_edges_ahead.end() && length < max_length_m; ++edge) {
      const LaneInfo& from = lanes(chain.lane_ids.back());
      const LaneLink* into = nullptr;
      for (const auto& link : from.links)
        if (lanes(link.to_lane).edge_id == *edge) {
          into = &link;
          break;
        }
      if (into == nullptr) {
        chain.complete = false;
        break;
      }
      const size_t before = chain.lane_ids.size();
      if (!link_to(from.id, into->to_lane, lanes, chain.lane_ids)) {
        chain.complete = false;
        break;
      }
      for (size_t k = before; k < chain.lane_ids.size(); ++k) length += lanes(chain.lane_ids[k]).length_m;
    }
  }
  const std::string& final_edge = lanes(chain.lane_ids.back()).edge_id;
  chain.reaches_route_end = route_edges_ahead.empty() ? chain.complete : final_edge == route_edges_ahead.back();
  return chain;
}

LaneSequence make_lane_sequence(const std::vector<std::string>& lane_ids, const LaneLookup& lanes,
                                double start_lane_pos_m, double min_length_m) {
  LaneSequence seq;
  std::vector<Point2> points;
  double s = 0.0;
  for (size_t i = 0; i < lane_ids.size(); ++i) {
    const LaneInfo& info = lanes(lane_ids[i]);
    const double full = shape_length(info.shape);
    const double lane_length = info.length_m > 0.0 ? info.length_m : full;
    const double scale = lane_length > 0.0 ? full / lane_length : 1.0;
    double from = 0.0;
    if (i == 0) {
      seq.first_lane_pos_m = std::clamp(start_lane_pos_m, 0.0, lane_length);
      from = seq.first_lane_pos_m * scale;
    }
    double to = full;
    // Cut inside this lane: the path ends here. (Decided here, not by s >= min_length_m
    // below: to - from can round a hair short of min_length_m - s, and the next lane's
    // first point would then be appended, a chord to this lane's far end.)
    const bool cut = s + (to - from) > min_length_m;
    if (cut) to = std::min(full, from + (min_length_m - s));
    const auto piece = cut_shape(info.shape, from, to);
    LaneSpan span;
    span.lane_id = info.id;
    span.start_s = s;
    span.shape_length_m = std::max(to - from, 0.0);
    span.lane_length_m = lane_length;
    span.path_m_per_lane_m = scale;
    span.speed_limit_mps = info.max_speed_mps;
    span.internal = info.internal();
    seq.lanes.push_back(span);
    points.insert(points.end(), piece.begin(), piece.end());
    s += span.shape_length_m;
    if (cut || s >= min_length_m) break;
  }
  seq.path = Polyline(std::move(points));
  // Lane joints rarely coincide exactly; re-base the spans on the real arc length.
  if (!seq.path.empty() && s > 0.0) {
    const double ratio = seq.path.length() / s;
    for (auto& span : seq.lanes) {
      span.start_s *= ratio;
      span.shape_length_m *= ratio;
      span.path_m_per_lane_m *= ratio;
    }
  }
  return seq;
}

}  // namespace inlane::sim
