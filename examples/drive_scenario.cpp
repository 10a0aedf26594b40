// Your own SUMO loop, with inlane driving the scenario's ego:
//   drive_scenario routes/uturn.sumocfg 20 runs/example
// runs the first 20 s of SUMO time and writes steps.csv, summary.json, ... into runs/example.
// drive_scenario_traci is the same loop over libtraci (SUMO in a process of its own).
#ifdef INLANE_EXAMPLE_TRACI
#include <libsumo/libtraci.h>
namespace sumo = libtraci;
#else
#include <libsumo/libsumo.h>
namespace sumo = libsumo;
#endif

#include <inlane/controller.hpp>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: drive_scenario SCENARIO.sumocfg END_S OUT_DIR\n";
    return 2;
  }
  const double end_s = std::stod(argv[2]);
  sumo::Simulation::start(inlane::sumo_command_line(argv[1], {"--seed", "42", "--no-warnings", "true"}));

  inlane::ControllerOptions options;
  options.vehicles.ids = {"ego"};
  options.preset = inlane::Preset::Comfort;
  options.out_dir = argv[3];
  inlane::Controller controller(options);
  while (sumo::Simulation::getTime() < end_s && !controller.finished()) {
    sumo::Simulation::step();
    controller.step();  // reads the world, plans, commands the ego's speed
  }
  const inlane::RunSummary summary = controller.finish();
  sumo::Simulation::close();

  for (const inlane::VehicleSummary& ego : summary.vehicles)
    std::cout << ego.id << ": " << ego.distance_m << " m in " << ego.travel_time_s << " s, max |a_c| "
              << ego.max_abs_ac << " m/s^2 (limit " << options.limits.ac_max_mps2 << "), " << ego.reason << '\n';
  return summary.complete ? 0 : 1;
}
