#pragma once
// What `inlane sim --gui` shows in sumo-gui after each step (libtraci): each controlled
// vehicle coloured by the rung that planned it, its planned path (the guide line from its
// front to where the plan ends) as a polygon updated every replan, and parameters
// inlane.ac, inlane.ac_lane, inlane.rung, inlane.command in its parameter dialog; a
// screenshot of the view at a chosen time.
#include <set>
#include <string>

#include "sim/inlane/controller.hpp"

namespace inlane::sim {

struct GuiViewOptions {
  std::string view_id = "View #0";
  bool track = true;                // the view follows the (first) controlled vehicle
  double view_width_m = 120.0;      // while it does, about this much of the road in view
  std::string screenshot_path;      // empty: none
  double screenshot_at_s = 10.0;    // SUMO time of the screenshot
};

class GuiView {
 public:
  explicit GuiView(GuiViewOptions options) : options_(std::move(options)) {}
  // After the controller's step at SUMO time t_s.
  void show(const inlane::Controller& controller, double t_s);
  bool screenshot_requested() const { return screenshot_requested_; }

 private:
  void show_vehicle(const inlane::VehicleResult& vehicle);
  GuiViewOptions options_;
  std::set<std::string> polygons_;  // plan polygons drawn, by vehicle id
  bool tracking_ = false;
  bool screenshot_requested_ = false;
};

}  // namespace inlane::sim
