#include "sim/control/closed_loop.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "sim/control/controller_settings.hpp"
#include "sim/control/sim_faults.hpp"
#include "planner/solvers/fault_injection.hpp"
#include "sim/io/steps_csv.hpp"
#include "sim/io/summary_json.hpp"
#include "sim/io/traffic_level.hpp"

namespace inlane::sim {
namespace {

using Clock = std::chrono::steady_clock;

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO) == 1) {}
  bool enabled() const { return enabled_; }
  void update(const inlane::VehicleStep& step) {
    if (!enabled_ || std::chrono::duration<double>(Clock::now() - last_).count() < 0.25) return;
    last_ = Clock::now();
    std::fprintf(stderr, "\rinlane sim: t %7.1f s  s %8.1f m  v %5.1f m/s  %-8s", step.t, step.s, step.v,
                 step.rung.c_str());
    std::fflush(stderr);
    shown_ = true;
  }
  void finish() {
    if (shown_) std::fprintf(stderr, "\n");
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
  Clock::time_point last_ = Clock::now() - std::chrono::seconds(1);
};

// Steps SUMO and the controller until the end time, a stop request or the end of
// everything the controller drives.
inlane::RunSummary drive(const ClosedLoopOptions& options, SumoSession& session, inlane::Controller& controller) {
  // The progress line follows the first listed vehicle (none: no progress line).
  const std::vector<std::string>& ids = options.controller.vehicles.ids;
  const std::string ego = ids.empty() ? std::string() : ids.front();
  ProgressLine progress(options.progress);
  try {
    const double step_s = session.step_length_s();
    const double end_s = options.end_s >= 0.0 ? options.end_s : session.end_time_s();
    while (true) {
      // SUMO time is in whole milliseconds; compare with half a step of slack.
      if (end_s >= 0.0 && session.time_s() + 0.5 * step_s >= end_s) break;
      if (options.stop_requested && *options.stop_requested) {
        progress.finish();
        return controller.abort("interrupted by a signal at t = " + csv_number(session.time_s()) + " s");
      }
      session.step();
      apply_sim_faults(session.time_s(), ego);  // test-only (INLANE_FAULT); nothing otherwise
      controller.step();
      if (options.after_step) options.after_step(controller, session.time_s());
      if (controller.finished()) break;
      if (progress.enabled())
        if (const auto result = controller.vehicle(ego); result && result->last) progress.update(*result->last);
    }
  } catch (const std::exception& e) {  // SUMO failed
    progress.finish();
    return controller.abort(e.what());
  }
  progress.finish();
  return controller.finish();
}

}  // namespace

inlane::RunSummary failed_run_summary(const inlane::ControllerOptions& options, const std::string& reason) {
  try {
    return write_unstarted_summary(options, reason);
  } catch (const std::exception&) {  // not even summary.json could be written
    inlane::RunSummary out;
    out.reason = reason;
    return out;
  }
}

inlane::RunSummary write_unstarted_summary(const inlane::ControllerOptions& options, const std::string& reason) {
  RunSummary summary = controller_settings(options).labels;
  summary.reason = reason;
  if (!options.out_dir.empty()) write_summary_json(options.out_dir + "/summary.json", summary);
  inlane::RunSummary out;
  out.reason = reason;
  return out;
}

inlane::RunSummary run_closed_loop(const ClosedLoopOptions& options) {
  std::string error = inlane::validate(options.controller);
  if (error.empty()) error = fault::spec_error();  // test-only INLANE_FAULT, malformed
  if (!error.empty()) {
    inlane::RunSummary out;  // bad options: nothing is written
    out.reason = error;
    return out;
  }
  try {
    if (!options.controller.out_dir.empty()) std::filesystem::create_directories(options.controller.out_dir);
    write_unstarted_summary(options.controller, "the run did not finish (killed or crashed before writing its summary)");
    SumoSessionOptions sumo_options = options.sumo;
    // SUMO must not stop before our end time; the user's own --end (later) still wins.
    if (options.end_s >= 0.0)
      sumo_options.sumo_args.insert(sumo_options.sumo_args.begin(), {"--end", csv_number(options.end_s + 1.0)});
    const bool traffic = options.controller.observe_traffic && options.controller.vehicles.fleet() &&
                         !options.controller.out_dir.empty();
    if (traffic) sumo_options.traffic_outputs_dir = options.controller.out_dir;
    SumoSession session(sumo_options);
    inlane::Controller controller(options.controller);
    inlane::RunSummary summary = drive(options, session, controller);
    if (!traffic) return summary;
    session.close();  // SUMO writes tripinfo.xml when it closes
    const TrafficRunStatus status = add_trip_outputs(options.controller.out_dir);  // summary.json says it all now
    summary.complete = status.complete;
    summary.reason = status.reason;
    return summary;
  } catch (const std::exception& e) {  // SUMO did not start, or the output folder is unusable
    return failed_run_summary(options.controller, e.what());
  }
}

}  // namespace inlane::sim
