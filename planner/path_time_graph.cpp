#include "planner/path_time_graph.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace inlane {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kAlongMaxRad = 0.25 * kPi;     // |relative heading| below: moving along
constexpr double kOncomingMinRad = 0.75 * kPi;  // above: moving against the line

// One obstacle at one grid time, in the ego's frame of the line.
struct ObstacleSample {
  bool blocked = false;
  double s_lo = 0.0;
  double s_hi = 0.0;
  double buffer_m = 0.0;
  double relative_heading = 0.0;
};

bool is_crossing(double relative_heading) {
  const double r = std::abs(relative_heading);
  return r > kAlongMaxRad && r < kOncomingMinRad;
}

// Front-bumper positions at the grid times for a start at (s0, v0, a = 0), the
// acceleration ramping to target_accel at the jerk limit, speed kept in [0, v_max].
std::vector<double> ramp_profile(double s0, double v0, double target_accel, double jerk, double v_max,
                                 const TimeGrid& grid) {
  std::vector<double> out(grid.num_points);
  const int substeps = std::max(1, static_cast<int>(std::ceil(grid.dt_s / 0.01)));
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

struct Decision {
  ObstacleDecision decision = ObstacleDecision::Ignore;
  DecisionReason reason = DecisionReason::NeverInCorridor;
};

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
  }
  return "unknown";
}

std::string validate_input(const EgoGeometry& ego, double ego_s_front0, double ego_v0,
                           const std::vector<PredictedVehicle>& predictions, const TimeGrid& grid,
                           const PathTimeOptions& options) {
  std::ostringstream m;
  if (!finite_positive(ego.length_m)) return "ego.length_m: expected a finite value > 0";
  if (!finite_positive(ego.width_m)) return "ego.width_m: expected a finite value > 0";
  if (!std::isfinite(ego_s_front0)) return "ego_s_front0: expected a finite arc length";
  if (!finite_non_negative(ego_v0)) return "ego_v0: expected a finite speed >= 0";
  if (!std::isfinite(grid.t0_s)) return "grid.t0_s: expected a finite time";
  if (!finite_positive(grid.dt_s)) return "grid.dt_s: expected a finite value > 0";
  if (grid.num_points < 1) return "grid.num_points: expected >= 1";
  if (!finite_non_negative(options.standstill_buffer_m)) return "options.standstill_buffer_m: expected a finite value >= 0";
  if (!finite_non_negative(options.time_gap_s)) return "options.time_gap_s: expected a finite value >= 0";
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
    if (!finite_positive(v.length)) return name_of(predictions, j) + ".length: expected a finite value > 0";
    if (!finite_positive(v.width)) return name_of(predictions, j) + ".width: expected a finite value > 0";
    if (v.poses.empty()) return name_of(predictions, j) + ".poses: expected at least one pose";
    for (std::size_t k = 0; k < v.poses.size(); ++k) {
      const PredictedPose& p = v.poses[k];
      const std::string where = name_of(predictions, j) + ".poses[" + std::to_string(k) + "]";
      if (!std::isfinite(p.t_s) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.heading))
        return where + ": expected finite t_s, x, y, heading";
      if (k > 0 && !(p.t_s > v.poses[k - 1].t_s)) return where + ".t_s: expected times in strictly increasing order";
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

  // 1. Footprints onto the line at every grid time.
  std::vector<ObstacleSample> samples(m * static_cast<std::size_t>(n));
  auto at = [&](std::size_t j, int i) -> ObstacleSample& { return samples[j * n + i]; };
  FootprintProjectionOptions footprint_options;
  footprint_options.corridor_half_width_m = 0.5 * ego.width_m + options.lateral_margin_m;
  footprint_options.max_lateral_m = options.max_lateral_m;
  for (std::size_t j = 0; j < m; ++j) {
    const PredictedVehicle& vehicle = predictions[j];
    ObstacleDecisionRecord& record = graph.decisions[j];
    record.id = vehicle.id;
    std::size_t cursor = 0;
    int hint = -1;
    for (int i = 0; i < n; ++i) {
      const auto snapshot = snapshot_at(vehicle, grid.time(i), cursor);
      if (!snapshot) continue;
      BoxFoot foot;
      const auto interval = project_footprint(projector, snapshot->box, footprint_options, hint, &foot);
      if (!interval) continue;
      ObstacleSample& sample = at(j, i);
      sample.blocked = true;
      sample.s_lo = interval->s_lo;
      sample.s_hi = interval->s_hi;
      sample.relative_heading = foot.relative_heading;
      const double v_along = snapshot->vx * std::cos(foot.centre.theta) + snapshot->vy * std::sin(foot.centre.theta);
      sample.buffer_m = options.standstill_buffer_m + options.time_gap_s * std::max(0.0, v_along);
      graph.blocked.push_back({static_cast<int>(j), i, grid.time(i), interval->s_lo, interval->s_hi});
      if (record.first_blocked_index < 0) record.first_blocked_index = i;
      record.last_blocked_index = i;
    }
  }

  // 2. Where the ego can be: constant speed (its "position" for ahead/behind), a gentle
  // and a full acceleration (passing ahead), and full braking (stopping behind).
  const double jerk = options.ego_max_jerk_mps3;
  const double v_max = options.ego_max_speed_mps;
  std::vector<double> nominal(n);
  for (int i = 0; i < n; ++i) nominal[i] = ego_s_front0 + ego_v0 * (grid.time(i) - grid.t0_s);
  const auto gentle = ramp_profile(ego_s_front0, ego_v0, options.pass_ahead_accel_mps2, jerk, v_max, grid);
  const auto full = ramp_profile(ego_s_front0, ego_v0, options.ego_max_accel_mps2, jerk, v_max, grid);
  const auto braking = ramp_profile(ego_s_front0, ego_v0, -options.ego_max_decel_mps2, jerk, v_max, grid);
  const double ego_length = ego.length_m;

  // Grid times at which a PassAhead obstacle bounds s from below: its first blocked time
  // and the rest of that first blocked run while it is crossing.
  std::vector<char> lower_applies(m * static_cast<std::size_t>(n), 0);
  auto lower_at = [&](std::size_t j, int i) -> char& { return lower_applies[j * n + i]; };

  // 3. One decision per obstacle.
  for (std::size_t j = 0; j < m; ++j) {
    ObstacleDecisionRecord& record = graph.decisions[j];
    const int k = record.first_blocked_index;
    if (k < 0) continue;  // Ignore, NeverInCorridor
    const ObstacleSample& first = at(j, k);
    lower_at(j, k) = 1;
    for (int i = k + 1; i < n && at(j, i).blocked; ++i)
      if (is_crossing(at(j, i).relative_heading)) lower_at(j, i) = 1;

    if (!is_crossing(first.relative_heading)) {
      const bool oncoming = std::abs(first.relative_heading) >= kOncomingMinRad;
      if (first.s_hi <= nominal[k] - ego_length) {
        record.decision = ObstacleDecision::Ignore;
        record.reason = DecisionReason::BehindEgo;
        continue;
      }
      if (first.s_lo >= nominal[k]) {
        record.decision = oncoming ? ObstacleDecision::Yield : ObstacleDecision::Follow;
        record.reason = (k == 0) ? DecisionReason::AheadInLane : DecisionReason::EntersAhead;
        continue;
      }
    }
    // Crossing, or running along the lane but overlapping the ego's position: which side
    // can the ego take within its limits?
    auto clears = [&](const std::vector<double>& front) {
      for (int i = k; i < n; ++i)
        if (lower_at(j, i) && front[i] - ego_length < at(j, i).s_hi + at(j, i).buffer_m) return false;
      return true;
    };
    auto stays_behind = [&](const std::vector<double>& front) {
      for (int i = k; i < n; ++i)
        if (at(j, i).blocked && front[i] > at(j, i).s_lo - at(j, i).buffer_m) return false;
      return true;
    };
    if (clears(gentle)) {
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
      for (int i = std::max(0, graph.decisions[j].first_blocked_index); i < n; ++i) {
        const ObstacleSample& sample = at(j, i);
        if (!sample.blocked) continue;
        const double bound = sample.s_lo - sample.buffer_m;
        if (bound < graph.s_max[i]) {
          graph.s_max[i] = bound;
          graph.s_max_obstacle[i] = static_cast<int>(j);
        }
      }
    }
    bool flipped = false;
    for (std::size_t j = 0; j < m; ++j) {
      ObstacleDecisionRecord& record = graph.decisions[j];
      if (record.decision != ObstacleDecision::PassAhead) continue;
      for (int i = record.first_blocked_index; i < n; ++i) {
        if (lower_at(j, i) && at(j, i).s_hi + at(j, i).buffer_m + ego_length > graph.s_max[i]) {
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
    for (int i = graph.decisions[j].first_blocked_index; i < n; ++i) {
      if (!lower_at(j, i)) continue;
      const double bound = at(j, i).s_hi + at(j, i).buffer_m + ego_length;
      if (bound > graph.s_min[i]) {
        graph.s_min[i] = bound;
        graph.s_min_obstacle[i] = static_cast<int>(j);
      }
    }
  }
  return graph;
}

}  // namespace inlane
