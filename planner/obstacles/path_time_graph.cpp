#include "planner/obstacles/path_time_graph.hpp"

#include "planner/geometry/point2.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <stdexcept>

namespace inlane {
namespace {

constexpr double kMaxTimeS = 1e9;
constexpr double kMaxVehicleSizeM = 1000.0;

// |relative heading| <= 45 deg: moving along the line; >= 135 deg: against it; else crossing.
const double kCos45 = std::sqrt(0.5);

// What the decisions need beyond a BlockedRegion, stored alongside graph.blocked (only
// blocked samples are kept: a dense obstacles x times array costs page faults per call).
struct BlockedExtra {
  double buffer_m = 0.0;
  double cos_relative_heading = 1.0;
  bool lower_applies = false;  // a PassAhead decision bounds s from below here
  // Wholly behind the ego's front now: no plan stays behind it (the ego cannot drive
  // backwards), so it gives no upper bound and says nothing about yielding. (One that
  // reaches past the front still does: a car merging in beside the ego clears ahead.)
  bool behind_front = false;
};

// graph.blocked[begin, end) are one obstacle's regions, in time order.
struct BlockedRange {
  std::size_t begin = 0;
  std::size_t end = 0;
};

bool is_crossing(double cos_relative_heading) { return std::abs(cos_relative_heading) < kCos45; }

// Front-bumper positions at the grid times for a start at (s0, v0, a = 0), the
// acceleration ramping to target_accel at the jerk limit, speed kept in [0, v_max].
std::vector<double> ramp_profile(double s0, double v0, double target_accel, double jerk, double v_max,
                                 const TimeGrid& grid) {
  std::vector<double> out(grid.num_points);
  // At most 1000 substeps: a grid step of 1e308 s would overflow the count (UB) and never end.
  const int substeps = static_cast<int>(std::clamp(std::ceil(grid.dt_s / 0.01), 1.0, 1000.0));
  const double h = grid.dt_s / substeps;
  double s = s0;
  double v = std::clamp(v0, 0.0, std::max(v0, v_max));
  double a = 0.0;
  out[0] = s;
  for (int i = 1; i < grid.num_points; ++i) {
    for (int k = 0; k < substeps; ++k) {
      a += std::clamp(target_accel - a, -jerk * h, jerk * h);
      double v_next = v + a * h;
      if (v_next > v_max && a > 0.0) v_next = std::max(v, v_max);
      if (v_next < 0.0) v_next = 0.0;
      s += 0.5 * (v + v_next) * h;
      v = v_next;
    }
    out[i] = s;
  }
  return out;
}

// Upper bound on the ego's front from one blocked region: the buffer behind it, or the
// yield line (where the rules make the car wait) when that lies before the region.
double upper_bound_from(double s_lo, double buffer_m, double yield_line_s) {
  return yield_line_s <= s_lo ? yield_line_s : s_lo - buffer_m;
}

std::string name_of(const std::vector<PredictedVehicle>& predictions, std::size_t j) {
  return "predictions[" + std::to_string(j) + "] ('" + predictions[j].id + "')";
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }
bool finite_non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

const char* to_string(ObstacleDecision decision) {
  switch (decision) {
    case ObstacleDecision::Ignore: return "ignore";
    case ObstacleDecision::Follow: return "follow";
    case ObstacleDecision::Yield: return "yield";
    case ObstacleDecision::PassAhead: return "pass_ahead";
  }
  return "unknown";
}

const char* to_string(DecisionReason reason) {
  switch (reason) {
    case DecisionReason::NeverInCorridor: return "never_in_corridor";
    case DecisionReason::BehindEgo: return "behind_ego";
    case DecisionReason::AheadInLane: return "ahead_in_lane";
    case DecisionReason::EntersAhead: return "enters_ahead";
    case DecisionReason::CanPassAhead: return "can_pass_ahead";
    case DecisionReason::CannotPassAhead: return "cannot_pass_ahead";
    case DecisionReason::CannotStopBehind: return "cannot_stop_behind";
    case DecisionReason::Unavoidable: return "unavoidable";
    case DecisionReason::Contradictory: return "contradictory";
    case DecisionReason::HasRightOfWay: return "has_right_of_way";
    case DecisionReason::GivesWay: return "gives_way";
    case DecisionReason::OverEgo: return "over_ego";
  }
  return "unknown";
}

std::string validate_input(const EgoGeometry& ego, double ego_s_front0, double ego_v0,
                           const std::vector<PredictedVehicle>& predictions, const TimeGrid& grid,
                           const PathTimeOptions& options) {
  if (!finite_positive(ego.length_m)) return "ego.length_m: expected a finite value > 0";
  if (!finite_positive(ego.width_m)) return "ego.width_m: expected a finite value > 0";
  if (!std::isfinite(ego_s_front0)) return "ego_s_front0: expected a finite arc length";
  if (!finite_non_negative(ego_v0)) return "ego_v0: expected a finite speed >= 0";
  if (!std::isfinite(grid.t0_s)) return "grid.t0_s: expected a finite time";
  if (!finite_positive(grid.dt_s)) return "grid.dt_s: expected a finite value > 0";
  if (grid.num_points < 1) return "grid.num_points: expected >= 1";
  if (!finite_non_negative(options.standstill_buffer_m)) return "options.standstill_buffer_m: expected a finite value >= 0";
  if (!finite_non_negative(options.time_gap_s)) return "options.time_gap_s: expected a finite value >= 0";
  if (!finite_non_negative(options.right_of_way_stop_tolerance_m))
    return "options.right_of_way_stop_tolerance_m: expected a finite value >= 0";
  if (!finite_non_negative(options.lateral_margin_m)) return "options.lateral_margin_m: expected a finite value >= 0";
  if (!finite_positive(options.max_lateral_m) || options.max_lateral_m <= 0.5 * ego.width_m + options.lateral_margin_m)
    return "options.max_lateral_m: expected a finite value > ego.width_m / 2 + options.lateral_margin_m";
  if (!finite_positive(options.ego_max_speed_mps)) return "options.ego_max_speed_mps: expected a finite value > 0";
  if (!finite_positive(options.ego_max_accel_mps2)) return "options.ego_max_accel_mps2: expected a finite value > 0";
  if (!finite_positive(options.ego_max_decel_mps2)) return "options.ego_max_decel_mps2: expected a finite value > 0";
  if (!finite_positive(options.ego_max_jerk_mps3)) return "options.ego_max_jerk_mps3: expected a finite value > 0";
  if (!finite_non_negative(options.pass_ahead_accel_mps2)) return "options.pass_ahead_accel_mps2: expected a finite value >= 0";
  for (std::size_t j = 0; j < predictions.size(); ++j) {
    const PredictedVehicle& v = predictions[j];
    if (!finite_positive(v.length) || v.length > kMaxVehicleSizeM)
      return name_of(predictions, j) + ".length: expected a finite value in (0, 1000] m";
    if (!finite_positive(v.width) || v.width > kMaxVehicleSizeM)
      return name_of(predictions, j) + ".width: expected a finite value in (0, 1000] m";
    if (v.poses.empty()) return name_of(predictions, j) + ".poses: expected at least one pose";
    if (std::isnan(v.block_from_s) || std::isnan(v.block_to_s) || v.block_from_s > v.block_to_s)
      return name_of(predictions, j) + ".block_from_s, block_to_s: expected block_from_s <= block_to_s";
    if (!(v.lateral_margin_m >= 0.0) ||
        !(0.5 * ego.width_m + options.lateral_margin_m + v.lateral_margin_m < options.max_lateral_m))
      return name_of(predictions, j) + ".lateral_margin_m: expected >= 0 and a corridor narrower than options.max_lateral_m";
    for (std::size_t k = 0; k < v.poses.size(); ++k) {
      const PredictedPose& p = v.poses[k];
      // Messages are built only on failure: this loop runs over every pose of every call.
      auto where = [&] { return name_of(predictions, j) + ".poses[" + std::to_string(k) + "]"; };
      if (!std::isfinite(p.t_s) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.heading))
        return where() + ": expected finite t_s, x, y, heading";
      // Beyond these, corners and projections overflow to inf and NaN.
      if (std::abs(p.x) > kMaxCoordinateM || std::abs(p.y) > kMaxCoordinateM || std::abs(p.t_s) > kMaxTimeS)
        return where() + ": expected |x|, |y| <= " + std::to_string(kMaxCoordinateM) + " m and |t_s| <= " +
               std::to_string(kMaxTimeS) + " s";
      if (k > 0 && !(p.t_s > v.poses[k - 1].t_s)) return where() + ".t_s: expected times in strictly increasing order";
    }
  }
  return {};
}

PathTimeGraph build_path_time_graph(const GuideLine& line, const EgoGeometry& ego, double ego_s_front0,
                                    double ego_v0, const std::vector<PredictedVehicle>& predictions,
                                    const TimeGrid& grid, const PathTimeOptions& options) {
  if (line.empty()) throw std::invalid_argument("guide line: expected a non-empty line");
  const std::string error = validate_input(ego, ego_s_front0, ego_v0, predictions, grid, options);
  if (!error.empty()) throw std::invalid_argument(error);
  return build_path_time_graph(LineProjector(line), ego, ego_s_front0, ego_v0, predictions, grid, options);
}

PathTimeGraph build_path_time_graph(const LineProjector& projector, const EgoGeometry& ego,
                                    double ego_s_front0, double ego_v0,
                                    const std::vector<PredictedVehicle>& predictions,
                                    const TimeGrid& grid, const PathTimeOptions& options) {
  const std::string error = validate_input(ego, ego_s_front0, ego_v0, predictions, grid, options);
  if (!error.empty()) throw std::invalid_argument(error);

  const int n = grid.num_points;
  const std::size_t m = predictions.size();
  PathTimeGraph graph;
  graph.grid = grid;
  graph.s_min.assign(n, -kNlpInfinity);
  graph.s_max.assign(n, kNlpInfinity);
  graph.s_min_obstacle.assign(n, -1);
  graph.s_max_obstacle.assign(n, -1);
  graph.decisions.resize(m);
  // Room for half the (obstacle, time) pairs: growing it mid-build doubled the heap's
  // peak, and glibc then trimmed and regrew the heap on every call (a third of the time
  // went to page faults in the benchmark).
  graph.blocked.reserve(m * static_cast<std::size_t>(n) / 2);

  // 1. Footprints onto the line at every grid time.
  std::vector<BlockedExtra> extra;
  extra.reserve(graph.blocked.capacity());
  std::vector<BlockedRange> ranges(m);
  FootprintProjectionOptions footprint_options;
  footprint_options.max_lateral_m = options.max_lateral_m;
  for (std::size_t j = 0; j < m; ++j) {
    const PredictedVehicle& vehicle = predictions[j];
    footprint_options.corridor_half_width_m = 0.5 * ego.width_m + options.lateral_margin_m + vehicle.lateral_margin_m;
    ObstacleDecisionRecord& record = graph.decisions[j];
    record.id = vehicle.id;
    ranges[j].begin = graph.blocked.size();
    std::size_t cursor = 0;
    int hint = -1;
    // Lateral clearance from the corridor for any heading, at the last projection, and
    // the distance moved since: the centre's offset d changes no faster than the centre
    // moves, so while moved < clearance the vehicle cannot reach the corridor and its
    // projection is skipped (most traffic in other lanes).
    const double half_diagonal = 0.5 * std::hypot(vehicle.length, vehicle.width);
    const double kappa = projector.max_abs_kappa();
    const bool can_skip = kappa * half_diagonal < 0.5;
    const double bend = 0.75 * kappa * half_diagonal * half_diagonal + 0.05;
    double clearance = -1.0;
    double moved = 0.0;
    double last_x = 0.0;
    double last_y = 0.0;
    for (int i = 0; i < n; ++i) {
      const auto snapshot = snapshot_at(vehicle, grid.time(i), cursor);
      if (!snapshot) continue;
      if (clearance > 0.0) {
        const double dx = snapshot->box.cx - last_x;
        const double dy = snapshot->box.cy - last_y;
        moved += std::sqrt(dx * dx + dy * dy);
        last_x = snapshot->box.cx;
        last_y = snapshot->box.cy;
        if (moved < clearance) continue;
      }
      BoxFoot foot;
      const auto interval = project_footprint(projector, snapshot->box, footprint_options, hint, &foot);
      clearance = -1.0;
      if (!interval) {
        // Far from the line where it was tracked: start the next projection globally,
        // in case another part of the line (a hairpin's other leg) is nearer.
        const bool far = std::abs(foot.centre.d) > options.max_lateral_m;
        if (far) hint = -1;
        if (can_skip) {
          clearance = std::abs(foot.centre.d) - half_diagonal - bend - footprint_options.corridor_half_width_m -
                      (far ? 0.5 * LineProjector::kCoarseSearchStrideM : 0.0);
          moved = 0.0;
          last_x = snapshot->box.cx;
          last_y = snapshot->box.cy;
        }
        continue;
      }
      if (interval->s_hi < vehicle.block_from_s || interval->s_lo > vehicle.block_to_s) continue;
      const double v_along = snapshot->vx * foot.centre.cos_theta + snapshot->vy * foot.centre.sin_theta;
      graph.blocked.push_back({static_cast<int>(j), i, grid.time(i), interval->s_lo, interval->s_hi});
      extra.push_back({options.standstill_buffer_m + options.time_gap_s * std::max(0.0, v_along),
                       foot.cos_relative_heading, false, interval->s_hi <= ego_s_front0});
      if (record.first_blocked_index < 0) record.first_blocked_index = i;
      record.last_blocked_index = i;
    }
    ranges[j].end = graph.blocked.size();
  }
  const auto& blocked = graph.blocked;

  // 2. Where the ego can be: constant speed (its "position" for ahead/behind), a gentle
  // and a full acceleration (passing ahead), and full braking (stopping behind).
  const double jerk = options.ego_max_jerk_mps3;
  const double v_max = options.ego_max_speed_mps;
  std::vector<double> nominal(n);
  for (int i = 0; i < n; ++i) nominal[i] = ego_s_front0 + ego_v0 * (grid.time(i) - grid.t0_s);
  const auto gentle = ramp_profile(ego_s_front0, ego_v0, options.pass_ahead_accel_mps2, jerk, v_max, grid);
  const auto full = ramp_profile(ego_s_front0, ego_v0, options.ego_max_accel_mps2, jerk, v_max, grid);
  const auto braking = ramp_profile(ego_s_front0, ego_v0, -options.ego_max_decel_mps2, jerk, v_max, grid);
  // Full braking at once (no jerk ramp): the test a junction's right of way is enforced
  // by (SUMO makes a car give way whenever its deceleration limit stops it in time).
  const auto hard_stop = ramp_profile(ego_s_front0, ego_v0, -options.ego_max_decel_mps2,
                                      std::numeric_limits<double>::infinity(), v_max, grid);
  const double ego_length = ego.length_m;
  // Where a right-of-way yield waits, per obstacle (its yield line, if any).
  std::vector<double> yield_cap(m, kNlpInfinity);

  // 3. One decision per obstacle, taken on its first blocked run (consecutive blocked
  // times) that is not behind the ego: a vehicle behind that leaves the corridor,
  // overtakes and cuts in ahead is decided on its cut-in. The decision's run and all
  // later blocked times bound s (ranges[j].begin is moved to that run). A PassAhead
  // obstacle bounds s from below at the run's first time and while it is crossing.
  for (std::size_t j = 0; j < m; ++j) {
    ObstacleDecisionRecord& record = graph.decisions[j];
    BlockedRange& r = ranges[j];
    if (r.begin == r.end) continue;  // Ignore, NeverInCorridor
    // Never ahead of the ego's front within the horizon: nothing to yield to or follow.
    bool ever_ahead = false;
    for (std::size_t b = r.begin; b < r.end && !ever_ahead; ++b) ever_ahead = !extra[b].behind_front;
    if (!ever_ahead) {
      record.decision = ObstacleDecision::Ignore;
      record.reason = DecisionReason::BehindEgo;
      record.decision_index = blocked[r.begin].time_index;
      continue;
    }
    auto run_end = [&](std::size_t b) {
      ++b;
      while (b < r.end && blocked[b].time_index == blocked[b - 1].time_index + 1) ++b;
      return b;
    };
    std::size_t start = r.begin;
    bool decided = false;
    while (!decided) {
      const BlockedRegion& first = blocked[start];
      const BlockedExtra& first_extra = extra[start];
      const int k = first.time_index;
      if (is_crossing(first_extra.cos_relative_heading)) break;
      const bool oncoming = first_extra.cos_relative_heading < 0.0;
      if (first.s_hi <= nominal[k] - ego_length) {
        const std::size_t next = run_end(start);
        if (next < r.end) {
          start = next;
          continue;
        }
        record.decision = ObstacleDecision::Ignore;
        record.reason = DecisionReason::BehindEgo;
        decided = true;
      } else if (first.s_lo >= nominal[k]) {
        record.decision = oncoming ? ObstacleDecision::Yield : ObstacleDecision::Follow;
        record.reason = (k == 0) ? DecisionReason::AheadInLane : DecisionReason::EntersAhead;
        decided = true;
      } else {
        break;  // alongside the ego: resolved below like a crossing
      }
    }
    r.begin = start;
    record.decision_index = blocked[start].time_index;
    if (decided) continue;
    extra[start].lower_applies = true;
    for (std::size_t b = start + 1; b < run_end(start); ++b) extra[b].lower_applies = is_crossing(extra[b].cos_relative_heading);

    // Crossing, or running along the lane but overlapping the ego's position: which side
    // can the ego take within its limits?
    auto clears = [&](const std::vector<double>& front) {
      for (std::size_t b = r.begin; b < r.end; ++b)
        if (extra[b].lower_applies && front[blocked[b].time_index] - ego_length < blocked[b].s_hi + extra[b].buffer_m)
          return false;
      return true;
    };
    auto stays_behind = [&](const std::vector<double>& front) {
      for (std::size_t b = r.begin; b < r.end; ++b)
        if (!extra[b].behind_front && front[blocked[b].time_index] > blocked[b].s_lo - extra[b].buffer_m) return false;
      return true;
    };
    const RightOfWay right_of_way = predictions[j].right_of_way;
    const auto& yield_line = predictions[j].yield_line_s;
    const double wait_cap = yield_line && *yield_line >= ego_s_front0 ? *yield_line : kNlpInfinity;
    auto waits_at_line = [&](const std::vector<double>& front) {
      for (std::size_t b = r.begin; b < r.end; ++b)
        if (!extra[b].behind_front && front[blocked[b].time_index] > upper_bound_from(blocked[b].s_lo, extra[b].buffer_m,
                                                                                      wait_cap) +
                                                                         options.right_of_way_stop_tolerance_m)
          return false;
      return true;
    };
    // Only a crossing car gives way (one alongside is resolved by the dynamics), and only
    // one not yet across the ego's lane.
    const bool gives_way = right_of_way == RightOfWay::Ego &&
                           (blocked[r.begin].time_index > 0 || predictions[j].waits_at_link) &&
                           is_crossing(extra[r.begin].cos_relative_heading);
    // Its footprint will cross the ego's body as it is now: no stop avoids it, only
    // clearing it does. (A car the ego merely cannot stop for in time is another case:
    // CannotStopBehind / Unavoidable below, where braking lowers the impact speed.)
    bool over_ego = false;
    for (std::size_t b = r.begin; b < r.end && !over_ego; ++b)
      over_ego = is_crossing(extra[b].cos_relative_heading) && blocked[b].s_lo < ego_s_front0 &&
                 blocked[b].s_hi > ego_s_front0 - ego_length;
    if (gives_way) {
      record.decision = ObstacleDecision::Ignore;
      record.reason = DecisionReason::GivesWay;
    } else if (over_ego) {
      record.decision = ObstacleDecision::PassAhead;
      record.reason = DecisionReason::OverEgo;
      record.must_clear = true;
    } else if (right_of_way == RightOfWay::Obstacle && waits_at_line(hard_stop)) {
      record.decision = ObstacleDecision::Yield;
      record.reason = DecisionReason::HasRightOfWay;
      yield_cap[j] = wait_cap;
    } else if (clears(gentle)) {
      record.decision = ObstacleDecision::PassAhead;
      record.reason = DecisionReason::CanPassAhead;
    } else if (stays_behind(braking)) {
      record.decision = ObstacleDecision::Yield;
      record.reason = DecisionReason::CannotPassAhead;
    } else if (clears(full)) {
      record.decision = ObstacleDecision::PassAhead;
      record.reason = DecisionReason::CannotStopBehind;
    } else {
      record.decision = ObstacleDecision::Yield;
      record.reason = DecisionReason::Unavoidable;
    }
  }

  // 4. Upper bounds; a lower bound above one of them gives way (safety first), which may
  // add upper bounds, so repeat until no PassAhead conflicts.
  auto is_upper = [](ObstacleDecision d) { return d == ObstacleDecision::Follow || d == ObstacleDecision::Yield; };
  for (;;) {
    std::fill(graph.s_max.begin(), graph.s_max.end(), kNlpInfinity);
    std::fill(graph.s_max_obstacle.begin(), graph.s_max_obstacle.end(), -1);
    for (std::size_t j = 0; j < m; ++j) {
      if (!is_upper(graph.decisions[j].decision)) continue;
      for (std::size_t b = ranges[j].begin; b < ranges[j].end; ++b) {
        if (extra[b].behind_front) continue;
        // Never below the NLP's -infinity (a 1e308 m buffer or yield line gave -1e308 < s_min).
        const double bound = std::max(-kNlpInfinity, upper_bound_from(blocked[b].s_lo, extra[b].buffer_m, yield_cap[j]));
        const int i = blocked[b].time_index;
        if (bound < graph.s_max[i]) {
          graph.s_max[i] = bound;
          graph.s_max_obstacle[i] = static_cast<int>(j);
        }
      }
    }
    bool flipped = false;
    for (std::size_t j = 0; j < m; ++j) {
      ObstacleDecisionRecord& record = graph.decisions[j];
      if (record.decision != ObstacleDecision::PassAhead || record.must_clear) continue;
      for (std::size_t b = ranges[j].begin; b < ranges[j].end; ++b) {
        if (extra[b].lower_applies && blocked[b].s_hi + extra[b].buffer_m + ego_length > graph.s_max[blocked[b].time_index]) {
          record.decision = ObstacleDecision::Yield;
          record.reason = DecisionReason::Contradictory;
          ++graph.contradictions_resolved;
          flipped = true;
          break;
        }
      }
    }
    if (!flipped) break;
  }
  for (std::size_t j = 0; j < m; ++j) {
    if (graph.decisions[j].decision != ObstacleDecision::PassAhead) continue;
    for (std::size_t b = ranges[j].begin; b < ranges[j].end; ++b) {
      if (!extra[b].lower_applies) continue;
      const int i = blocked[b].time_index;
      // A must-clear bound asks only that the ego be out of the way (its rear past the
      // footprint): with the buffer too it was often out of reach at junction speeds. It
      // gives way to upper bounds (s_min <= s_max always).
      const bool must_clear = graph.decisions[j].must_clear;
      const double clearance = must_clear ? 0.0 : extra[b].buffer_m;
      const double bound = std::min(blocked[b].s_hi + clearance + ego_length, graph.s_max[i]);
      if (bound > graph.s_min[i]) {
        graph.s_min[i] = bound;
        graph.s_min_obstacle[i] = static_cast<int>(j);
      }
    }
  }
  return graph;
}

}  // namespace inlane
