#pragma once
// Which departing vehicles a fleet run controls (inlane::VehicleSelection): the draw
// behind --penetration is a hash of the seed and the vehicle id, uniform in [0, 1), so a
// vehicle's draw does not depend on the run's order of departures, its other vehicles or
// the machine, and P = 0.25 controls a subset of what P = 0.5 controls.
#include <string>

#include "sim/inlane/controller.hpp"

namespace inlane::sim {

double penetration_draw(const std::string& vehicle_id, unsigned seed);

// Whether a vehicle of type vtype is controlled.
bool is_selected(const inlane::VehicleSelection& selection, const std::string& vehicle_id, const std::string& vtype);

}  // namespace inlane::sim
