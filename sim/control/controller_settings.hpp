#pragma once
// The public options (sim/inlane/controller.hpp) as the internal settings they stand for:
// the summary's labels, each controlled vehicle's loop options and its driver.
#include <memory>
#include <string>

#include "sim/control/controlled_vehicle.hpp"
#include "sim/control/planner_controller.hpp"
#include "sim/inlane/controller.hpp"

namespace inlane::sim {

struct ControllerSettings {
  RunSummary labels;                 // controller, preset, config, command, horizon, limits
  ControlledVehicleOptions vehicle;  // id and out_dir set per vehicle
  PlannerControllerOptions planner;
  bool plan = true;                  // Driver::Planner (else SUMO's driver)
};

// Expects options that validate() accepts.
ControllerSettings controller_settings(const inlane::ControllerOptions& options);
// A vehicle's own driver (each has its own planner state).
std::unique_ptr<Controller> make_driver(const ControllerSettings& settings);

const char* to_string(inlane::Driver driver);
const char* to_string(inlane::Preset preset);

}  // namespace inlane::sim
