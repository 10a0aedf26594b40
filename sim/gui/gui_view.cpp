#include "sim/gui/gui_view.hpp"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <cstdio>

namespace inlane::sim {
namespace {

// Green: the first rung's optimum; orange: a later solver or a budget's stand-in; red: braking.
libsumo::TraCIColor rung_color(const std::string& rung) {
  if (rung == "stagewise" || rung == "ipopt") return {40, 200, 60};
  if (rung == "braking") return {230, 40, 40};
  return {255, 120, 0};  // orange: SUMO draws its own cars yellow
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

std::string polygon_id(const std::string& vehicle_id) { return "inlane.plan." + vehicle_id; }

}  // namespace

void GuiView::show(const inlane::Controller& controller, double t_s) {
  for (const inlane::VehicleResult& vehicle : controller.vehicles()) show_vehicle(vehicle);
  if (!screenshot_requested_ && !options_.screenshot_path.empty() && t_s + 1e-9 >= options_.screenshot_at_s) {
    // sumo-gui writes it when it next draws the view (after the next step).
    libsumo::GUI::screenshot(options_.view_id, options_.screenshot_path);
    screenshot_requested_ = true;
  }
}

void GuiView::show_vehicle(const inlane::VehicleResult& vehicle) {
  const std::string polygon = polygon_id(vehicle.id);
  if (vehicle.status != inlane::VehicleStatus::Driving || !vehicle.last) {
    if (polygons_.erase(vehicle.id) > 0) libsumo::Polygon::remove(polygon);
    return;
  }
  const inlane::VehicleStep& step = *vehicle.last;
  if (!tracking_ && options_.track) {
    libsumo::GUI::trackVehicle(options_.view_id, vehicle.id);
    // sumo-gui's zoom is in % of the view that shows the whole net.
    const libsumo::TraCIPositionVector box = libsumo::Simulation::getNetBoundary();
    if (box.value.size() == 2) {
      const double extent = std::max(box.value[1].x - box.value[0].x, box.value[1].y - box.value[0].y);
      libsumo::GUI::setZoom(options_.view_id, 100.0 * std::max(extent / options_.view_width_m, 1.0));
    }
    tracking_ = true;
  }
  libsumo::Vehicle::setColor(vehicle.id, rung_color(step.rung));
  libsumo::Vehicle::setParameter(vehicle.id, "inlane.ac", number(step.ac));
  libsumo::Vehicle::setParameter(vehicle.id, "inlane.ac_lane", number(step.ac_lane));
  libsumo::Vehicle::setParameter(vehicle.id, "inlane.rung", step.rung);
  libsumo::Vehicle::setParameter(vehicle.id, "inlane.command", step.command_mps ? number(*step.command_mps) : "");
  libsumo::TraCIPositionVector shape;
  for (size_t i = 0; i + 1 < step.planned_path.size(); i += 2) {
    libsumo::TraCIPosition p;
    p.x = step.planned_path[i];
    p.y = step.planned_path[i + 1];
    shape.value.push_back(p);
  }
  if (shape.value.size() < 2) return;
  if (polygons_.insert(vehicle.id).second)
    libsumo::Polygon::add(polygon, shape, {0, 160, 255, 200}, false, "inlane.plan", 10, 0.6);
  else
    libsumo::Polygon::setShape(polygon, shape);
}

}  // namespace inlane::sim
