#include "sim/control/predictor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace inlane::sim {
namespace {

// Front-bumper travel after t seconds.
double travel(const VehicleState& v, double t, const PredictorOptions& options) {
  const double v0 = std::max(v.speed_mps, 0.0);
  if (options.model == PredictionModel::ConstantSpeed) return v0 * t;
  const double a = v.accel_mps2;
  if (a < 0.0) {
    const double t_stop = v0 / -a;
    const double tt = std::min(t, t_stop);
    return v0 * tt + 0.5 * a * tt * tt;
  }
  const double v_cap = std::max(options.max_speed_mps, v0);
  if (a <= 0.0) return v0 * t;
  const double t_cap = (v_cap - v0) / a;
  if (t <= t_cap) return v0 * t + 0.5 * a * t * t;
  return v0 * t_cap + 0.5 * a * t_cap * t_cap + v_cap * (t - t_cap);
}

// SUMO's body of a vehicle is the box on the chord from its back position to its front
// (its angle is that chord's direction, and its junction collision check uses that box).
// On a U-turn or a tight corner the path's tangent at the centre is far from the chord:
// a U-turner waiting at its internal wait point (front 2.24 m into a 2.34 m turn) was
// placed straight behind its front along the lane it turns into, clear of the ego's
// corridor, while SUMO's box lay across the ego's path (junction collisions, a10kw
// 21432419, osm-town 1560223636). The back follows the path once the front is a length
// along it; before, it moves straight from where it is now to the path's start.
PredictedPose body_pose(double t, const Polyline& path, double s_front, const Point2& back_now, double length) {
  const Point2 front = path.point_at(s_front);
  const double s_back = s_front - length;
  Point2 back = path.point_at(s_back);
  if (s_back < 0.0) {
    const Point2 start = path.point_at(0.0);
    const double u = length > 0.0 ? s_front / length : 1.0;  // 0: as now, 1: at the path's start
    back = {back_now.x + u * (start.x - back_now.x), back_now.y + u * (start.y - back_now.y)};
  }
  const double dx = front.x - back.x;
  const double dy = front.y - back.y;
  // A chord shorter than a centimetre has no direction: the path's own heading.
  const double heading = dx * dx + dy * dy > 1e-4 ? std::atan2(dy, dx) : path.heading_at(s_front);
  const double half = 0.5 * length;
  return {t, front.x - half * std::cos(heading), front.y - half * std::sin(heading), heading};
}

}  // namespace

const char* to_string(PredictionModel model) {
  return model == PredictionModel::ConstantSpeed ? "constant-speed" : "constant-acceleration";
}

PredictionModel parse_prediction_model(const std::string& text) {
  if (text == "constant-speed") return PredictionModel::ConstantSpeed;
  if (text == "constant-acceleration") return PredictionModel::ConstantAcceleration;
  throw std::invalid_argument("--prediction: expected constant-speed or constant-acceleration, got '" + text + "'");
}

double predicted_travel_m(const VehicleState& vehicle, const PredictorOptions& options) {
  return travel(vehicle, options.horizon_s, options);
}

PredictedVehicle predict_along_path(const VehicleState& vehicle, const Polyline& path, PathEnd end,
                                    const PredictorOptions& options, double hold_at_m) {
  PredictedVehicle out;
  out.id = vehicle.id;
  out.length = vehicle.length_m;
  out.width = vehicle.width_m;
  const int steps = std::max(0, static_cast<int>(std::lround(options.horizon_s / options.dt_s)));
  out.poses.reserve(steps + 1);
  const double half = 0.5 * vehicle.length_m;
  // Its back now, by SUMO's angle (the direction from its back to its front).
  const Point2 back_now{vehicle.x - vehicle.length_m * std::cos(vehicle.heading_rad),
                        vehicle.y - vehicle.length_m * std::sin(vehicle.heading_rad)};
  for (int i = 0; i <= steps; ++i) {
    const double t = i * options.dt_s;
    double front_s = travel(vehicle, t, options);
    if (hold_at_m >= 0.0) front_s = std::min(front_s, hold_at_m);
    if (path.empty()) {
      // No lanes known: keep it where it is, facing where it faces.
      out.poses.push_back({t, vehicle.x - half * std::cos(vehicle.heading_rad),
                           vehicle.y - half * std::sin(vehicle.heading_rad), vehicle.heading_rad});
      continue;
    }
    if (front_s > path.length() && end == PathEnd::Leaves && i > 0) break;
    const double s_front = std::min(front_s, path.length());
    out.poses.push_back(body_pose(t, path, s_front, back_now, vehicle.length_m));
  }
  return out;
}

}  // namespace inlane::sim
