#include "sim/control/shared_plans.hpp"

#include <algorithm>
#include <cmath>

namespace inlane::sim {
namespace {

PredictedPose pose_on_line(const GuideLine& line, double s) {
  const double clamped = std::clamp(s, 0.0, line.length());
  const GuidePoint p = line.evaluate(clamped);
  const double beyond = s - clamped;  // < 0 before the start, > 0 past the end
  return {0.0, p.x + beyond * std::cos(p.theta), p.y + beyond * std::sin(p.theta), p.theta};
}

double wrap_angle(double a) { return std::remainder(a, 2.0 * M_PI); }

// Pose and speed at SUMO time t, linear between poses (t within the plan).
std::pair<PredictedPose, double> interpolate(const SharedPlan& plan, double t) {
  const auto& poses = plan.poses;
  size_t i = 1;
  while (i + 1 < poses.size() && poses[i].t_s < t) ++i;
  const PredictedPose& p = poses[i - 1];
  const PredictedPose& q = poses[i];
  const double u = std::clamp((t - p.t_s) / std::max(q.t_s - p.t_s, 1e-9), 0.0, 1.0);
  PredictedPose out{t, p.x + u * (q.x - p.x), p.y + u * (q.y - p.y), p.heading + u * wrap_angle(q.heading - p.heading)};
  return {out, plan.speeds_mps[i - 1] + u * (plan.speeds_mps[i] - plan.speeds_mps[i - 1])};
}

}  // namespace

SharedPlan share_plan(const GuideLine& line, const std::vector<TrajectoryPoint>& trajectory, double t_s,
                      double length_m, double width_m) {
  SharedPlan plan;
  plan.t_s = t_s;
  plan.length_m = length_m;
  plan.width_m = width_m;
  if (line.empty()) return plan;
  for (const TrajectoryPoint& point : trajectory) {
    PredictedPose pose = pose_on_line(line, point.s - 0.5 * length_m);
    pose.t_s = t_s + point.t;
    if (!plan.poses.empty() && pose.t_s <= plan.poses.back().t_s) continue;
    plan.poses.push_back(pose);
    plan.speeds_mps.push_back(point.v);
  }
  return plan;
}

std::optional<std::vector<PredictedPose>> predict_from_shared_plan(const SharedPlan& plan, const VehicleState& measured,
                                                                   double now_s, double horizon_s, double dt_s,
                                                                   const SharedPlanUse& use) {
  if (plan.poses.size() < 2 || now_s < plan.poses.front().t_s - 1e-9 || now_s > plan.poses.back().t_s) return std::nullopt;
  if (!(dt_s > 0.0) || !(horizon_s >= 0.0)) return std::nullopt;
  // SUMO reports the front bumper; the plan's poses are of the centre.
  const double cx = measured.x - 0.5 * measured.length_m * std::cos(measured.heading_rad);
  const double cy = measured.y - 0.5 * measured.length_m * std::sin(measured.heading_rad);
  const auto [now_pose, now_speed] = interpolate(plan, now_s);
  if (std::hypot(now_pose.x - cx, now_pose.y - cy) > use.max_position_error_m) return std::nullopt;
  if (std::abs(now_speed - measured.speed_mps) > use.max_speed_error_mps) return std::nullopt;

  const PredictedPose& last = plan.poses.back();
  const double last_speed = std::max(0.0, plan.speeds_mps.back());
  const int steps = static_cast<int>(std::floor(horizon_s / dt_s + 1e-9));
  std::vector<PredictedPose> out;
  out.reserve(steps + 1);
  for (int k = 0; k <= steps; ++k) {
    const double t = now_s + k * dt_s;
    PredictedPose pose;
    if (t <= last.t_s) {
      pose = interpolate(plan, t).first;
    } else {
      const double d = last_speed * (t - last.t_s);
      pose = {t, last.x + d * std::cos(last.heading), last.y + d * std::sin(last.heading), last.heading};
    }
    pose.t_s = k * dt_s;
    out.push_back(pose);
  }
  return out;
}

}  // namespace inlane::sim
