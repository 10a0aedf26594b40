#pragma once
// A fleet run's own files beside each vehicle's folder (out_dir/vehicles/ID/):
// vehicles.csv, one row per controlled vehicle, and summary.json over all of them.
#include <string>
#include <vector>

#include "sim/io/run_summary.hpp"

namespace inlane::sim {

struct FleetVehicle {
  std::string vtype;
  double depart_s = 0.0;  // SUMO time of the step it was picked up
  RunSummary summary;     // its own summary.json
};

// Header and one row per vehicle (empty cells where a vehicle has no value, e.g. no leader).
std::string vehicles_csv(const std::vector<FleetVehicle>& vehicles);

// The fleet's summary.json: the run's labels, counts, and per-metric worst and mean over
// the vehicles; complete when every vehicle is.
std::string fleet_summary_json(const std::vector<FleetVehicle>& vehicles, const RunSummary& labels, double sim_time_s,
                               double wall_s);

}  // namespace inlane::sim
