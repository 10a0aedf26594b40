#include "sim/control/guide_line_tracker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "planner/geometry/knots.hpp"
#include "planner/geometry/lane_jogs.hpp"
#include "planner/geometry/line_projector.hpp"
#include "planner/solvers/fault_injection.hpp"
#include "sim/control/insertion_check.hpp"

namespace inlane::sim {
namespace {
// The old line passes this close to the new line's first point when both follow the
// same lanes.
constexpr double kContinuationTolerance_m = 0.5;
// Lane joints that step back by less than this are dropped (knots.hpp, drop_backtracks).
constexpr double kBacktrack_m = 1.0;
// A kept line (its rebuild failed) still covers the ego this close to it sideways.
constexpr double kCoverLateral_m = 2.0;
// The stand-in line when no build ever succeeded: straight along the ego's heading.
constexpr double kStubBehind_m = 5.0;
constexpr double kStubLength_m = 50.0;
// A deferred rebuild's bends count from a braking distance ahead of the ego (at this
// deceleration, below the envelope's 2 m/s^2 for the jerk-limited ramp-up), plus a
// reaction distance and a margin; sampled this finely.
constexpr double kDeferBrake_mps2 = 1.5;
constexpr double kDeferReaction_s = 1.0;
constexpr double kDeferMargin_m = 10.0;
constexpr double kDeferSample_m = 0.5;
// The lanes' curvature in path arc length, each lane's whole shape simplified alone
// (planner/geometry/lane_curvature.hpp), so that a lane reads the same in every build whatever
// part of it the path starts with; the first lane's part behind the path start lies at
// s < 0.
std::vector<CurvatureSpan> lane_curvature_of(const LaneSequence& lanes, const LaneLookup& lookup,
                                             bool extended) {
  std::vector<Point2> joined;  // joints repeat a point: polyline_curvature merges them
  for (const LaneSpan& lane : lanes.lanes) {
    const std::vector<Point2> shape = simplify_polyline(lookup(lane.lane_id).shape);
    joined.insert(joined.end(), shape.begin(), shape.end());
  }
  // Where the lanes end the path goes on straight: its last point ends the line.
  if (extended && !lanes.path.empty()) joined.push_back(lanes.path.points().back());
  const double behind = lanes.lanes.empty() ? 0.0 : lanes.first_lane_pos_m * lanes.lanes.front().path_m_per_lane_m;
  // Lateral jogs read as the lateral shift that Phase I bridges them with (lane_jogs.hpp).
  std::vector<CurvatureSpan> spans = lane_curvature_across_jogs(
      drop_backtracks(joined, kBacktrack_m), [&](double s) { return lanes.speed_limit_at(s - behind); });
  for (CurvatureSpan& span : spans) {
    span.s_begin_m -= behind;
    span.s_end_m -= behind;
  }
  return spans;
}

// The path with its coarse arcs rounded (knots.hpp, refine_coarse_arcs) as the first
// lane's whole shape reads them. Rounded from the path's own start, the first vertex
// after it counts as the start of a bend after a straight, and when the next one does not
// turn it stays a corner: car321 (a10kw, P = 0.1) changed lanes 7 m before a 3.5-degree
// vertex and its new line, which started past the vertex before, read kappa 0.0041 there
// against 0.0022 on a line built from before both (2.2 m/s^2 at 23.4 m/s). Phase I
// rounds again; the rounded stretches stay about as they are. The path itself when the
// first lane's vertices behind its start cannot be told apart.
std::vector<Point2> rounded_path(const LaneSequence& lanes, const LaneLookup& lookup) {
  const std::vector<Point2>& path = lanes.path.points();
  if (lanes.lanes.empty() || path.size() < 2 || lanes.first_lane_pos_m <= 0.0) return path;
  const LaneInfo& first = lookup(lanes.lanes.front().lane_id);
  const Polyline shape(first.shape);
  const double lane_length = first.length_m > 0.0 ? first.length_m : shape.length();
  if (shape.empty() || lane_length <= 0.0) return path;
  const double from = lanes.first_lane_pos_m * shape.length() / lane_length;  // shape arc length of path[0]
  std::vector<Point2> context;  // the first lane's vertices up to the start, then the path after it
  for (std::size_t i = 0; i < shape.points().size() && shape.arc_lengths()[i] <= from + 1e-6; ++i)
    context.push_back(shape.points()[i]);
  if (context.size() < 2) return path;
  const Point2 corner = context.back(), next = path[1];  // path[0] lies on the segment between them
  context.insert(context.end(), path.begin() + 1, path.end());
  const std::vector<Point2> rounded = refine_coarse_arcs(drop_backtracks(merge_duplicates(context, 1e-3), kBacktrack_m));
  const auto same = [](const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; };
  std::size_t a = 0;
  while (a < rounded.size() && !same(rounded[a], corner)) ++a;
  std::size_t b = a + 1;
  while (b < rounded.size() && !same(rounded[b], next)) ++b;
  if (b >= rounded.size()) return path;
  // path[0] at the same share of the rounded stretch's length as of the chord's.
  std::vector<double> along = {0.0};
  for (std::size_t i = a + 1; i <= b; ++i)
    along.push_back(along.back() + std::hypot(rounded[i].x - rounded[i - 1].x, rounded[i].y - rounded[i - 1].y));
  const double chord = std::hypot(next.x - corner.x, next.y - corner.y);
  const double share = chord > 0.0 ? std::hypot(path[0].x - corner.x, path[0].y - corner.y) / chord : 0.0;
  const double target = std::clamp(share, 0.0, 1.0) * along.back();
  std::size_t j = 1;
  while (j + 1 < along.size() && along[j] <= target) ++j;
  const double piece = along[j] - along[j - 1];
  const double t = piece > 0.0 ? std::clamp((target - along[j - 1]) / piece, 0.0, 1.0) : 1.0;
  const Point2 p = rounded[a + j - 1], q = rounded[a + j];
  std::vector<Point2> out = {{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)}};
  out.insert(out.end(), rounded.begin() + static_cast<std::ptrdiff_t>(a + j), rounded.end());
  return out;
}

// Phase I's input: the rounded path with its lateral jogs bridged (lane_jogs.hpp).
std::vector<Point2> phase_one_polyline(const LaneSequence& lanes, const LaneLookup& lookup) {
  return bridge_jogs(rounded_path(lanes, lookup), [&](double s) { return lanes.speed_limit_at(s); }).points;
}

// The lanes' curvature spans (path arc length) in the line's arc length (span ends
// projected onto the line).
std::vector<CurvatureSpan> lane_curvature_on_line(const LaneSequence& lanes, const GuideLine& line,
                                                  const std::vector<CurvatureSpan>& spans) {
  std::vector<CurvatureSpan> out;
  out.reserve(spans.size());
  // Spans tile the path: each boundary is projected once, hinted by the last one (guide
  // and path arc lengths drift apart along a curvy road).
  double offset_m = 0.0;  // line s - path s at the last boundary
  double last_path_s = -1.0, last_line_s = 0.0;
  const double path_length = lanes.path.length();
  const auto to_line = [&](double path_s) {
    // Off the path (the first lane's part behind its start, or past its end) arc lengths
    // go on one to one; projecting the clamped end point would only find the line's end,
    // and a wrong offset there would misplace every span after it.
    if (path_s <= 0.0) return path_s;
    if (path_s >= path_length) return line.length() + (path_s - path_length);
    if (path_s == last_path_s) return last_line_s;
    const Point2 p = lanes.path.point_at(path_s);
    last_line_s = line.project(p.x, p.y, std::max(0.0, path_s + offset_m)).s;
    last_path_s = path_s;
    offset_m = last_line_s - path_s;
    return last_line_s;
  };
  for (const CurvatureSpan& span : spans) {
    const double begin = to_line(span.s_begin_m);
    out.push_back({begin, std::max(begin, to_line(span.s_end_m)), span.kappa});
  }
  return out;
}

}  // namespace

GuideLineTracker::GuideLineTracker(const GuideLineTrackerOptions& options, GuideLineBuilder builder,
                                   LaneLookup lanes)
    : options_(options), builder_(std::move(builder)), lookup_(std::move(lanes)) {}

GuideLineTracker::Due GuideLineTracker::rebuild_due(const EgoState& ego, const LaneChain& chain) const {
  if (line_.empty()) return Due::Lanes;
  const std::string& lane = chain.lane_ids.front();
  const int index = lanes_.index_of(lane, ego_lane_index_);
  if (index < 0) return Due::Lanes;  // lane change, reroute, or we drove off the line's lanes
  // The lanes ahead must still be the line's lanes (overlap compared).
  for (size_t k = 0; k < chain.lane_ids.size() && index + k < lanes_.lanes.size(); ++k)
    if (chain.lane_ids[k] != lanes_.lanes[index + k].lane_id) return Due::Lanes;
  const auto path_s = lanes_.s_at(lane, ego.lane_pos_m, index);
  const double remaining = lanes_.length() - path_s.value_or(0.0);
  if (remaining >= options_.lookahead_m) return Due::No;
  // Short of road ahead: worth rebuilding only if the lanes go on beyond the line.
  double chain_length = 0.0;
  for (const auto& id : chain.lane_ids) chain_length += lookup_(id).length_m;
  return chain_length - ego.lane_pos_m > remaining + 1.0 ? Due::Road : Due::No;
}

GuideLineTracker::Build GuideLineTracker::build(const EgoState& ego, const LaneChain& chain) const {
  if (fault::enabled() && fault::active(fault::Kind::GuideFail)) {  // test-only (INLANE_FAULT)
    fault::note(fault::Kind::GuideFail);
    throw std::runtime_error("injected fault: guide-line build failed");
  }
  const LineStart from = line_start(ego, chain);
  const double start_pos = from.lane_pos_m;
  const double wanted = from.to_ego_m + options_.lookahead_m + options_.extension_m;
  LaneSequence lanes = make_lane_sequence(from.lane_ids, lookup_, start_pos, wanted);
  lanes.complete = chain.complete;
  if (lanes.path.empty()) throw std::runtime_error("lane '" + from.lane_ids.front() + "' has no usable shape");
  // Where the lanes end (the route's end, where the ego leaves the network) the road is
  // continued straight: a horizon reaching past the end must not read it as a wall.
  // (Members change only once the build has succeeded: a failed build keeps the old line whole.)
  const bool road_ends = lanes.length() + 1.0 < wanted;
  if (road_ends) {
    std::vector<Point2> points = lanes.path.points();
    const double heading = lanes.path.heading_at(lanes.path.length());
    const Point2 end = points.back();
    const double extra = wanted - lanes.length();
    const int n = std::max(1, static_cast<int>(std::ceil(extra / options_.extension_step_m)));
    for (int i = 1; i <= n; ++i) {
      const double d = extra * i / n;
      points.push_back({end.x + d * std::cos(heading), end.y + d * std::sin(heading)});
    }
    lanes.path = Polyline(std::move(points));
  }
  // Continuing on the same lanes: start the new line where and as the old one is there,
  // so that curvature does not jump under the car (not after a lane change).
  // The old line's arc length near the new start: where the start lies on the old lanes
  // (after a jump along the road it can be far from the ego's last s), else behind the ego.
  const int old_index = line_.empty() ? -1 : lanes_.index_of(from.lane_ids.front(), from.old_index);
  const auto old_path_s = old_index < 0 ? std::nullopt : lanes_.s_at(from.lane_ids.front(), start_pos, old_index);
  const double hint_s = old_path_s ? line_s_of_path_s(*old_path_s) : std::max(0.0, ego_s_ - options_.behind_m);
  const std::vector<Point2> polyline = phase_one_polyline(lanes, lookup_);
  std::optional<SmootherStartPose> start_pose;
  if (old_index >= 0) {
    const Point2 p0 = polyline.front();  // bridging keeps the first point
    const FrenetPoint f = line_.project(p0.x, p0.y, hint_s);
    const GuidePoint g = line_.evaluate(f.s);
    // The point itself must be near the old line: past the projection's search window
    // (or the line's end) the foot point is the window's edge, which can be far away
    // along a straight although the offset d along its normal is small.
    if (std::hypot(g.x - p0.x, g.y - p0.y) < kContinuationTolerance_m && f.s > 0.0 && f.s < line_.length())
      start_pose = SmootherStartPose{g.x, g.y, g.theta, g.kappa, g.dkappa};
  }
  Build next;
  {
    const fault::SolverFaultsSuspended phase_one;  // injected solver faults are Phase II's
    next.line = builder_(polyline, start_pose);
  }
  if (!line_.empty() && !stub_) {
    // The new line starts on the old one (or near it): continue its route distance.
    const GuidePoint p = next.line.evaluate(0.0);
    next.route_step_m = line_.project(p.x, p.y, hint_s).s;
  }
  next.lanes = std::move(lanes);
  next.road_ends = road_ends;
  next.lane_curvature = lane_curvature_of(next.lanes, lookup_, road_ends);
  next.planning = std::make_shared<const CurvatureEnvelope>(
      curvature_of(next.line), next.line.length(),
      lane_curvature_on_line(next.lanes, next.line, next.lane_curvature), options_.lane_envelope);
  return next;
}

void GuideLineTracker::adopt(Build&& next) {
  if (!line_.empty() && !stub_) route_offset_m_ += next.route_step_m;
  lanes_ = std::move(next.lanes);
  line_ = std::move(next.line);
  stub_ = false;
  road_ends_ = next.road_ends;
  lane_curvature_ = std::move(next.lane_curvature);
  sample_lane_offsets();
  planning_curvature_ = std::move(next.planning);
  pending_.reset();
  ego_lane_index_ = 0;
  ++builds_;
}

GuideLineTracker::LineStart GuideLineTracker::line_start(const EgoState& ego, const LaneChain& chain) const {
  const auto chunk_floor = [&](double pos) {
    return std::floor(std::max(0.0, pos) / options_.start_chunk_m) * options_.start_chunk_m;
  };
  LineStart start;
  start.lane_ids = chain.lane_ids;
  const double back = ego.lane_pos_m - options_.behind_m;
  const int index = line_.empty() || stub_ ? -1 : lanes_.index_of(chain.lane_ids.front(), ego_lane_index_);
  const auto ego_path_s = index < 0 ? std::nullopt : lanes_.s_at(chain.lane_ids.front(), ego.lane_pos_m, index);
  if (back >= 0.0 || index <= 0 || !ego_path_s) {
    start.lane_pos_m = chunk_floor(back);
    start.to_ego_m = ego.lane_pos_m - start.lane_pos_m;
    start.old_index = std::max(index, 0);
    return start;
  }
  // The ego is less than behind_m into its lane and came along the old line's lanes:
  // start on those, behind_m back (on the lane that holds that point).
  const double back_s = *ego_path_s - options_.behind_m;
  int k = index - 1;
  while (k > 0 && lanes_.lanes[k].start_s > back_s) --k;
  const LaneSpan& lane = lanes_.lanes[k];
  const double offset = k == 0 ? lanes_.first_lane_pos_m : 0.0;  // lane position at start_s
  const double pos = offset + std::max(0.0, back_s - lane.start_s) / lane.path_m_per_lane_m;
  start.lane_pos_m = std::max(offset, chunk_floor(pos));
  start.to_ego_m = *ego_path_s - (lane.start_s + (start.lane_pos_m - offset) * lane.path_m_per_lane_m);
  std::vector<std::string> behind;
  for (int i = k; i < index; ++i) behind.push_back(lanes_.lanes[i].lane_id);
  start.lane_ids.insert(start.lane_ids.begin(), behind.begin(), behind.end());
  start.old_index = k;
  return start;
}

bool GuideLineTracker::update(const EgoState& ego) {
  const double reach = ego.lane_pos_m + options_.lookahead_m + options_.extension_m + lookup_(ego.lane_id).length_m;
  LaneChain chain = chain_lanes(ego.lane_id, ego.continuation_lanes, lookup_, ego.route_edges_ahead, reach);
  // A lane that does not lead on along the route (the ego must change lanes): follow the
  // lane it must change to instead, from the same lane position.
  if (!chain.complete && !ego.best_lane_id.empty() && ego.best_lane_id != ego.lane_id &&
      lookup_(ego.best_lane_id).edge_id == lookup_(ego.lane_id).edge_id) {
    LaneChain best =
        chain_lanes(ego.best_lane_id, ego.best_continuation_lanes, lookup_, ego.route_edges_ahead, reach);
    if (best.complete || best.lane_ids.size() > chain.lane_ids.size()) chain = std::move(best);
  }
  bool rebuilt = false;
  curvature_changed_ = false;
  // The fault asks for a build at its start time, as a reroute would (test-only).
  if (fault::enabled() && fault::active(fault::Kind::GuideFail) && fault::take_event(fault::Kind::GuideFail))
    build_wanted_ = true;
  const Due due = build_wanted_ || stub_ ? Due::Lanes : rebuild_due(ego, chain);
  if (due != Due::Road) pending_.reset();  // other lanes (or none due): a waiting line is moot
  if (due == Due::Road && options_.defer_limits) {
    rebuilt = continue_line(ego, chain);
  } else if (due != Due::No) {
    try {
      const auto start = std::chrono::steady_clock::now();
      rebuild(ego, chain);
      note_build_time(start);
      rebuilt = true;
      build_wanted_ = false;
    } catch (const std::exception& e) {
      build_failed(ego, e.what());
    }
  }
  if (stub_) {
    const FrenetPoint f = line_.project(ego.x, ego.y, kStubBehind_m);
    ego_s_ = f.s;
    ego_d_ = f.d;
    ego_path_s_ = f.s;
    covers_ego_ = false;
    return false;
  }
  const std::string& lane = chain.lane_ids.front();
  const int index = lanes_.index_of(lane, ego_lane_index_);
  if (index >= 0) ego_lane_index_ = index;
  // The lane position gives a hint that keeps the projection on the right leg of a
  // U-turn; the projection itself is on the smoothed line.
  const auto path_s = lanes_.s_at(lane, ego.lane_pos_m, ego_lane_index_);
  const double hint = rebuilt || !path_s ? path_s.value_or(0.0) : *path_s;
  const FrenetPoint f = line_.project(ego.x, ego.y, hint);
  ego_s_ = f.s;
  ego_d_ = f.d;
  ego_path_s_ = path_s.value_or(f.s);
  // A fresh line covers the ego by construction; a kept one while the ego is on its lanes.
  covers_ego_ = !build_wanted_ || (index >= 0 && f.s < line_.length() && std::abs(f.d) < kCoverLateral_m);
  return rebuilt;
}

bool GuideLineTracker::continue_line(const EgoState& ego, const LaneChain& chain) {
  const bool fresh = !pending_;
  if (fresh) {
    try {
      const auto start = std::chrono::steady_clock::now();
      pending_ = build(ego, chain);
      note_build_time(start);
    } catch (const std::exception& e) {
      build_failed(ego, e.what());  // the next step retries at once, as any failed build
      return false;
    }
  }
  const auto path_s = lanes_.s_at(chain.lane_ids.front(), ego.lane_pos_m, ego_lane_index_);
  const double remaining = lanes_.length() - path_s.value_or(0.0);
  if (remaining < options_.lookahead_m - options_.max_defer_m || pending_drivable(ego)) {
    if (!fresh) ++deferred_adoptions_;
    adopt(std::move(*pending_));
    build_wanted_ = false;
    return true;
  }
  if (fresh) plan_for_pending(ego);
  return false;
}

bool GuideLineTracker::pending_drivable(const EgoState& ego) const {
  const SpeedLimits& limits = *options_.defer_limits;
  const FrenetPoint f = pending_->line.project(ego.x, ego.y, std::max(0.0, ego_s_ - pending_->route_step_m));
  const MotionState state{f.s, std::max(0.0, ego.speed_mps),
                          std::clamp(ego.accel_mps2, limits.a_min_mps2, limits.a_max_mps2)};
  return lateral_excess_when_braking(state, limits, curvature_function(pending_->planning), options_.defer_horizon_s,
                                     options_.defer_dt_s) <= 0.0;
}

void GuideLineTracker::plan_for_pending(const EgoState& ego) {
  // The new line's bends from where the ego can still brake for them on: nearer, what
  // the new line reads otherwise than the old one is passed on the old line (and the
  // new one taken after it), and a bound there would be one the ego cannot keep.
  const double v = std::max(0.0, ego.speed_mps);
  const double from = std::max(0.0, ego_s_ - pending_->route_step_m) + v * v / (2.0 * kDeferBrake_mps2) +
                      v * kDeferReaction_s + kDeferMargin_m;
  std::vector<CurvatureSpan> spans = lane_curvature_on_line(lanes_, line_, lane_curvature_);
  const CurvatureFunction next = curvature_function(pending_->planning);
  const double length = pending_->line.length();
  for (double s = from; s < length; s += kDeferSample_m) {
    const double e = std::min(length, s + kDeferSample_m);
    const double kappa =
        std::max({std::abs(next(s).kappa), std::abs(next(0.5 * (s + e)).kappa), std::abs(next(e).kappa)});
    spans.push_back({s + pending_->route_step_m, e + pending_->route_step_m, kappa});
  }
  planning_curvature_ =
      std::make_shared<const CurvatureEnvelope>(curvature_of(line_), line_.length(), spans, options_.lane_envelope);
  curvature_changed_ = true;
}

void GuideLineTracker::note_build_time(std::chrono::steady_clock::time_point start) {
  last_build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  max_build_ms_ = std::max(max_build_ms_, last_build_ms_);
}

void GuideLineTracker::build_failed(const EgoState& ego, const std::string& error) {
  ++failed_builds_;
  last_build_error_ = error;
  build_wanted_ = true;
  if (!line_.empty()) return;  // keep the last line (update() judges whether it still covers the ego)
  const double c = std::cos(ego.heading_rad), s = std::sin(ego.heading_rad);
  const double x0 = ego.x - kStubBehind_m * c, y0 = ego.y - kStubBehind_m * s;
  line_ = GuideLine({{x0, y0, ego.heading_rad, 0.0, 0.0},
                     {x0 + kStubLength_m * c, y0 + kStubLength_m * s, ego.heading_rad, 0.0, 0.0}},
                    {kStubLength_m});
  stub_ = true;
  planning_curvature_.reset();
  lane_curvature_.clear();
  lane_offsets_.clear();
}

void GuideLineTracker::sample_lane_offsets() {
  lane_offsets_.clear();
  const double length = lanes_.path.length();
  if (length <= 0.0) return;
  // A metre apart, as the path-time graph samples the line: a lane joint's kink shows.
  constexpr double kStep_m = 1.0;
  const LineProjector projector(line_);
  int hint = -1;
  lane_offsets_.reserve(static_cast<std::size_t>(length / kStep_m) + 2);
  for (double path_s = 0.0;; path_s = std::min(path_s + kStep_m, length)) {
    const Point2 p = lanes_.path.point_at(path_s);
    const LineFoot foot = projector.project(p.x, p.y, hint);
    if (foot.s >= 0.0 && foot.s <= line_.length() &&
        (lane_offsets_.empty() || foot.s >= lane_offsets_.back().s))
      lane_offsets_.push_back({foot.s, std::abs(foot.d)});
    if (path_s >= length) break;
  }
}

double GuideLineTracker::lane_offset_max_m(double s_from, double s_to) const {
  const auto first = std::lower_bound(lane_offsets_.begin(), lane_offsets_.end(), s_from,
                                      [](const LaneOffset& o, double s) { return o.s < s; });
  double out = 0.0;
  for (auto it = first; it != lane_offsets_.end() && it->s <= s_to; ++it) out = std::max(out, it->abs_d);
  return out;
}

double GuideLineTracker::line_s_of_path_s(double path_s) const {
  const Point2 p = lanes_.path.point_at(path_s);
  return line_.project(p.x, p.y, path_s).s;
}

CurvatureFunction GuideLineTracker::planning_curvature() const {
  if (!planning_curvature_) return curvature_of(line_);
  return curvature_function(planning_curvature_);
}

std::optional<double> GuideLineTracker::s_of(const std::string& lane_id, double lane_pos_m) const {
  const auto path_s = lanes_.s_at(lane_id, lane_pos_m, ego_lane_index_);
  if (!path_s) return std::nullopt;
  return line_s_of_path_s(*path_s);
}

std::vector<SpeedLimitZone> GuideLineTracker::speed_limit_zones() const {
  std::vector<SpeedLimitZone> zones;
  for (const auto& lane : lanes_.lanes) {
    if (lane.shape_length_m <= 0.0) continue;
    const double begin = lane.start_s;
    const double end = lane.start_s + lane.shape_length_m;
    // Merge neighbours with the same limit (internal lanes usually share it).
    if (!zones.empty() && zones.back().v_max_mps == lane.speed_limit_mps) {
      zones.back().s_end_m = end;
      continue;
    }
    zones.push_back({begin, end, lane.speed_limit_mps});
  }
  // Polyline arc length ~ guide-line arc length; map the joints by projection.
  for (auto& zone : zones) {
    zone.s_begin_m = line_s_of_path_s(zone.s_begin_m);
    zone.s_end_m = line_s_of_path_s(zone.s_end_m);
  }
  if (!zones.empty()) {
    zones.front().s_begin_m = 0.0;
    zones.back().s_end_m = std::max(zones.back().s_end_m, line_.length());
  }
  return zones;
}

// Polyline and guide-line arc lengths agree to within the smoothing; a lane's limit
// changes at its joints, where that difference does not matter.
double GuideLineTracker::speed_limit_at(double s) const { return lanes_.speed_limit_at(s); }

}  // namespace inlane::sim
