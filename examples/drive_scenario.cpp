// Your own libsumo loop, with inlane driving the scenario's ego:
//   drive_scenario routes/uturn.sumocfg 20 runs/example
// runs the first 20 s of SUMO time and writes steps.csv, summary.json, ... into runs/example.
#include <libsumo/libsumo.h>

#include <inlane/controller.hpp>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: drive_scenario SCENARIO.sumocfg END_S OUT_DIR\n";
    return 2;
  }
  const double end_s = std::stod(argv[2]);
  libsumo::Simulation::start(inlane::sumo_command_line(argv[1], {"--seed", "42", "--no-warnings", "true"}));

  inlane::ControllerOptions options;
  options.vehicles.ids = {"ego"};
  options.preset = inlane::Preset::Comfort;
  options.out_dir = argv[3];
  inlane::Controller controller(options);
  while (libsumo::Simulation::getTime() < end_s && !controller.finished()) {
    libsumo::Simulation::step();
    controller.step();  // reads the world, plans, commands the ego's speed
  }
  const inlane::RunSummary summary = controller.finish();
  libsumo::Simulation::close();

  for (const inlane::VehicleSummary& ego : summary.vehicles)
    std::cout << ego.id << ": " << ego.distance_m << " m in " << ego.travel_time_s << " s, max |a_c| "
              << ego.max_abs_ac << " m/s^2 (limit " << options.limits.ac_max_mps2 << "), " << ego.reason << '\n';
  return summary.complete ? 0 : 1;
}
