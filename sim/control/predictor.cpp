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
    const double s_centre = s_front - half;
    PredictedPose pose;
    pose.t_s = t;
    if (s_centre >= 0.0) {
      const Point2 p = path.point_at(s_centre);
      pose.x = p.x;
      pose.y = p.y;
      pose.heading = path.heading_at(s_centre);
    } else {
      // The centre is still behind the path's start: extend backwards along the heading.
      const double heading = path.heading_at(0.0);
      const Point2 p0 = path.point_at(0.0);
      pose.x = p0.x + s_centre * std::cos(heading);
      pose.y = p0.y + s_centre * std::sin(heading);
      pose.heading = heading;
    }
    out.poses.push_back(pose);
  }
  return out;
}

}  // namespace inlane::sim
