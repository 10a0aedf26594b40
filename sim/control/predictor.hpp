#pragma once
// Predicts a neighbour over the horizon along its own lanes ahead (lane_sequence.hpp):
// constant speed, or constant acceleration (braking ends at standstill). Pure: no SUMO.
#include <string>

#include "planner/obstacles/prediction.hpp"
#include "sim/sumo/lane_sequence.hpp"
#include "sim/sumo/world_snapshot.hpp"

namespace inlane::sim {

enum class PredictionModel { ConstantSpeed, ConstantAcceleration };
const char* to_string(PredictionModel model);
// Parses "constant-speed" or "constant-acceleration"; throws std::invalid_argument.
PredictionModel parse_prediction_model(const std::string& text);

struct PredictorOptions {
  PredictionModel model = PredictionModel::ConstantSpeed;
  double horizon_s = 8.0;
  double dt_s = 0.1;
  double max_speed_mps = 50.0;  // an accelerating neighbour never exceeds this
};

// What happens where its known lanes end: it leaves the scene (route or network end)
// or it waits there (we do not know where it goes next).
enum class PathEnd { Leaves, Holds };

// Distance a neighbour covers within the horizon (for how far its lanes must reach).
double predicted_travel_m(const VehicleState& vehicle, const PredictorOptions& options);

// `path` starts at the vehicle's front bumper (s = 0). Poses are of the vehicle's centre
// (half a length behind the front along the path) at t = 0, dt, ..., horizon; they stop
// when the front passes a path that ends with PathEnd::Leaves. With hold_at_m >= 0 the
// front never passes that distance (a red light ahead of it: it waits there).
PredictedVehicle predict_along_path(const VehicleState& vehicle, const Polyline& path, PathEnd end,
                                    const PredictorOptions& options, double hold_at_m = -1.0);

}  // namespace inlane::sim
