#include "sim/control/keep_clear.hpp"

#include <algorithm>
#include <cmath>

namespace inlane::sim {

bool near_intersection(const std::optional<JunctionSpan>& span, const LaneInfo* ego_lane, double s0_m,
                       double reach_m) {
  if (ego_lane != nullptr && ego_lane->internal() && !ego_lane->internal_foes.empty()) return true;
  return span && span->has_foes && span->entry_s - s0_m <= reach_m;
}

bool stands_inside(const std::vector<TrajectoryPoint>& plan, const JunctionSpan& span, double ego_length_m,
                   double standing_speed_mps) {
  return std::any_of(plan.begin(), plan.end(), [&](const TrajectoryPoint& p) {
    return p.v < standing_speed_mps && p.s > span.entry_s && p.s - ego_length_m < span.exit_s;
  });
}

bool blocked_inside(const std::vector<double>& s_max, const std::vector<int>& s_max_obstacle,
                    const std::vector<bool>& standing, const JunctionSpan& span, double ego_length_m) {
  for (size_t i = 0; i < s_max.size() && i < s_max_obstacle.size(); ++i) {
    const int j = s_max_obstacle[i];
    if (j < 0 || static_cast<size_t>(j) >= standing.size() || !standing[j]) continue;
    if (s_max[i] > span.entry_s && s_max[i] - ego_length_m < span.exit_s) return true;
  }
  return false;
}

bool ends_held_inside(const std::vector<TrajectoryPoint>& plan, const std::vector<double>& s_max,
                      const std::vector<int>& s_max_obstacle, const JunctionSpan& span, double ego_length_m,
                      double dt_s, double still_s, double still_m) {
  const size_t n = std::min(s_max.size(), s_max_obstacle.size());
  if (plan.empty() || n == 0 || plan.back().s <= span.entry_s) return false;
  const double end = s_max[n - 1];
  if (s_max_obstacle[n - 1] < 0 || end <= span.entry_s || end - ego_length_m >= span.exit_s) return false;
  const auto still_points = static_cast<size_t>(std::ceil(still_s / std::max(dt_s, 1e-3) - 1e-9));
  if (still_points >= n) return false;  // a horizon too short to tell
  for (size_t i = n - 1 - still_points; i < n; ++i)
    if (s_max_obstacle[i] < 0 || std::abs(s_max[i] - end) > still_m) return false;
  return true;
}

bool can_wait_before(const JunctionSpan& span, double s0_m, double v0_mps, const KeepClearOptions& options) {
  const double room = span.entry_s - options.stop_margin_m - s0_m;
  return room >= 0.0 && v0_mps * v0_mps <= 2.0 * options.wait_decel_mps2 * room;
}

void hold_before_junction(SpeedPlannerInput& input, const JunctionSpan& span, const KeepClearOptions& options) {
  const double line = std::max(span.entry_s - options.stop_margin_m, input.start.s);
  const int n = input.num_points();
  if (input.s_max.empty()) input.s_max.assign(n, kNlpInfinity);
  if (input.s_min.empty()) input.s_min.assign(n, -kNlpInfinity);
  for (int i = 0; i < n; ++i) {
    input.s_max[i] = std::min(input.s_max[i], line);
    input.s_min[i] = std::min(input.s_min[i], input.s_max[i]);
  }
}

void rest_at_waiting_line(SpeedPlannerInput& input, const JunctionSpan& span, const KeepClearOptions& options,
                          double min_horizon_s) {
  const double line = std::max(span.entry_s - options.stop_margin_m, input.start.s);
  const double distance = line - input.start.s;
  if (distance > 0.5 * input.start.v * input.horizon_s + 15.0) return;
  input.task = SpeedTask::Stop;
  input.stop_s = line;
  const double time_to_stop = 2.0 * distance / std::max(input.start.v, 0.5);
  input.horizon_s = std::clamp(time_to_stop + 1.0, std::min(min_horizon_s, input.horizon_s), input.horizon_s);
  const auto n = static_cast<std::size_t>(input.num_points());
  if (input.s_max.size() > n) input.s_max.resize(n);
  if (input.s_min.size() > n) input.s_min.resize(n);
}

}  // namespace inlane::sim
