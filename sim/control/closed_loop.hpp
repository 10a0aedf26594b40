#pragma once
// The loop `inlane sim` owns: start SUMO from a scenario, step it, and after each step
// let inlane::Controller (sim/inlane/controller.hpp, the public API a user's own loop
// calls the same way) read the world, plan and command; end at the end time.
#include <csignal>
#include <functional>
#include <string>

#include "sim/control/phase_one_builder.hpp"
#include "sim/inlane/controller.hpp"
#include "sim/sumo/sumo_session.hpp"

namespace inlane::sim {

struct ClosedLoopOptions {
  SumoSessionOptions sumo;
  inlane::ControllerOptions controller;  // its out_dir receives the run's files
  double end_s = -1.0;                   // stop at this SUMO time; negative: the config's end
  bool progress = false;                 // a progress line on stderr (when it is a terminal)
  // Set (e.g. by a SIGINT handler) to end the run after the current step, incomplete.
  const volatile std::sig_atomic_t* stop_requested = nullptr;
  // Called after each step's controller.step() (inlane sim --gui draws the plans).
  std::function<void(const inlane::Controller&, double t_s)> after_step;
};

// Runs to the end and writes DIR/steps.csv (as it goes), DIR/summary.json and the
// report files (run_artifacts.hpp). summary.json is first written as complete=false
// ("did not finish"), before SUMO starts, so a killed run never leaves an older complete
// summary behind. Never throws for SUMO or planner trouble: the summary says what
// happened (complete=false with the reason).
inlane::RunSummary run_closed_loop(const ClosedLoopOptions& options);

// summary.json of a run no controller writes (before SUMO starts, or when it did not):
// the run's labels, complete=false with `reason`. Returns that summary.
inlane::RunSummary write_unstarted_summary(const inlane::ControllerOptions& options, const std::string& reason);
// The same for a run that failed; when summary.json cannot be written either, the
// summary alone (never throws).
inlane::RunSummary failed_run_summary(const inlane::ControllerOptions& options, const std::string& reason);

}  // namespace inlane::sim
