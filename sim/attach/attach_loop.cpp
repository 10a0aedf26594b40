#include "sim/attach/attach_loop.hpp"

#include <libsumo/libsumo.h>

#include <filesystem>

#include "sim/control/closed_loop.hpp"
#include "sim/io/steps_csv.hpp"

namespace inlane::sim {
namespace {

std::string address(const AttachOptions& options) { return options.host + ":" + std::to_string(options.port); }

// Steps with the other clients until our vehicles are done, the end time, or SUMO stops
// serving us.
inlane::RunSummary drive(inlane::Controller& controller, const AttachOptions& options) {
  try {
    const double step_s = libsumo::Simulation::getDeltaT();
    // SUMO time is in whole milliseconds; compare with half a step of slack (as inlane sim).
    while (options.end_s < 0.0 || libsumo::Simulation::getTime() + 0.5 * step_s < options.end_s) {
      if (options.stop_requested && *options.stop_requested)
        return controller.abort("interrupted by a signal at t = " + csv_number(libsumo::Simulation::getTime()) + " s");
      libsumo::Simulation::step();  // returns once every client has asked for this step
      controller.step();
      if (controller.finished()) break;
    }
  } catch (const std::exception& e) {
    return controller.finish(std::string("SUMO ended the simulation (") + e.what() + ")");
  }
  return controller.finish();
}

void leave() {
  try {
    libsumo::Simulation::close("inlane attach is done");
  } catch (const std::exception&) {
    // SUMO already closed the connection.
  }
}

}  // namespace

inlane::RunSummary run_attached(const AttachOptions& options) {
  if (const std::string error = inlane::validate(options.controller); !error.empty()) {
    inlane::RunSummary out;
    out.reason = error;
    return out;
  }
  const std::string& out_dir = options.controller.out_dir;
  try {
    if (!out_dir.empty()) std::filesystem::create_directories(out_dir);
    write_unstarted_summary(options.controller, "the run did not finish (killed or crashed before writing its summary)");
    try {
      libsumo::Simulation::init(options.port, options.connect_retries, options.host);
      libsumo::Simulation::setOrder(options.client_order);
    } catch (const std::exception& e) {
      return write_unstarted_summary(options.controller,
                                     "cannot attach to SUMO at " + address(options) + ": " + e.what());
    }
    inlane::RunSummary summary;
    {
      inlane::Controller controller(options.controller);
      summary = drive(controller, options);
    }
    leave();
    return summary;
  } catch (const std::exception& e) {
    leave();
    return failed_run_summary(options.controller, e.what());
  }
}

}  // namespace inlane::sim
