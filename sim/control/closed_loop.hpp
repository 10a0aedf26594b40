#pragma once
// The closed loop: step SUMO, read the world, keep the guide line, let the controller
// command the ego's speed, log one row per step, summarise the run.
#include <csignal>
#include <memory>
#include <string>

#include "planner/geometry/knots.hpp"
#include "planner/smoothing/guide_line_smoother.hpp"
#include "planner/speed/speed_limits.hpp"
#include "sim/control/controller.hpp"
#include "sim/control/guide_line_tracker.hpp"
#include "sim/control/predictor.hpp"
#include "sim/io/run_summary.hpp"
#include "sim/sumo/sumo_session.hpp"
#include "sim/sumo/sumo_world_reader.hpp"

namespace inlane::sim {

struct PhaseOneOptions {
  double knot_spacing_m = 8.0;    // knots along the lanes (corners stay knots)
  double max_deviation_m = 0.1;   // each knot moves at most this far
  // Denser knots where the lanes turn fast (planner/geometry/knots.hpp): at most this heading
  // change per knot interval, knots no closer than knot_min_spacing_m; coarse arcs refined.
  double knot_max_turn_rad = 0.15;
  double knot_min_spacing_m = 1.0;
};

struct ClosedLoopOptions {
  SumoSessionOptions sumo;
  std::string ego_id = "ego";
  std::string controller_name = "planner";  // for the summary
  std::string preset_name = "comfort";
  std::string command_line;  // how the run was started, for the summary
  double horizon_s = 8.0;
  double end_s = -1.0;               // stop at this SUMO time; negative: the config's end
  double depart_timeout_s = 300.0;    // SUMO seconds to wait for the ego to appear
  std::string out_dir;
  WorldReaderOptions reader;
  PredictorOptions predictor;        // how far neighbours' lanes are followed (relations)
  GuideLineTrackerOptions guide;
  // guide.lookahead_m from the horizon at top speed plus a stop from it (envelope decel).
  bool auto_lookahead = true;
  PhaseOneOptions phase_one;
  SpeedLimits limits;                // envelope and metrics (a_c,max) for both controllers
  double envelope_decel_mps2 = 2.0;
  bool progress = false;             // a progress line on stderr
  // Set (e.g. by a SIGINT handler) to end the run after the current step, incomplete.
  const volatile std::sig_atomic_t* stop_requested = nullptr;
};

// The guide-line builder both controllers share (Phase I on the lanes ahead), and the
// knot and smoother settings it runs with (phase_one_bench reports on the same).
GuideLineBuilder phase_one_builder(const PhaseOneOptions& options = {});
KnotSettings phase_one_knot_settings(const PhaseOneOptions& options = {});
SmootherSettings phase_one_smoother_settings(const PhaseOneOptions& options = {});

// Runs to the end and writes DIR/steps.csv (as it goes), DIR/summary.json and the
// report files (run_artifacts.hpp). summary.json is first written as complete=false
// ("did not finish"), so a killed run never leaves an older complete summary behind. Never throws for SUMO or planner trouble: the
// summary says what happened (complete=false with the reason).
RunSummary run_closed_loop(const ClosedLoopOptions& options, Controller& controller);

}  // namespace inlane::sim
