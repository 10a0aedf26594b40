#pragma once
// One vehicle the loop controls, with everything that is its own: the world read around
// it, its guide line, its neighbours' relations to its path, its speed controller (the
// planner's state: warm start, budget), its metrics, stall log and output files.
// inlane::Controller (sim/inlane/controller.hpp) steps each after SUMO's step.
#include <memory>
#include <optional>
#include <string>

#include "planner/speed/braking_profile.hpp"
#include "planner/speed/speed_envelope.hpp"
#include "sim/control/controller.hpp"
#include "sim/control/guide_line_tracker.hpp"
#include "sim/control/lane_change_guard.hpp"
#include "sim/control/phase_one_builder.hpp"
#include "sim/control/shared_plans.hpp"
#include "sim/io/metrics.hpp"
#include "sim/io/run_artifacts.hpp"
#include "sim/io/run_summary.hpp"
#include "sim/io/stall_log.hpp"
#include "sim/io/steps_csv.hpp"
#include "sim/sumo/lane_cache.hpp"
#include "sim/sumo/neighbour_relations.hpp"
#include "sim/sumo/sumo_world_reader.hpp"

namespace inlane::sim {

struct ControlledVehicleOptions {
  std::string id = "ego";
  WorldReaderOptions reader;
  GuideLineTrackerOptions guide;  // lookahead_m as it is used (already resolved)
  PhaseOneOptions phase_one;
  NeighbourRelationOptions relations;
  SpeedLimits limits;  // the envelope's, and a_c,max of the metrics
  LaneChangeGuardOptions lane_change;  // holds SUMO's non-strategic changes into too tight a lane
  double envelope_decel_mps2 = 2.0;
  double depart_timeout_s = 300.0;  // SUMO seconds after start_time_s
  std::string out_dir;              // empty: no files
};

// SUMO time covered and wall time, for the summary (the run's, not the vehicle's).
struct RunClock {
  double sim_time_s = 0.0;
  double wall_s = 0.0;
};

class ControlledVehicle {
 public:
  // labels: the run's summary fields that do not change (controller, preset, config,
  // command, horizon, limits). start_time_s: SUMO time when the run started. Opens the
  // output files and marks summary.json "did not finish"; throws when it cannot.
  ControlledVehicle(ControlledVehicleOptions options, std::unique_ptr<Controller> driver, LaneCache& lanes,
                    RunSummary labels, double start_time_s, double step_s);

  // After a SUMO step that ended at t_s: presence, world, guide line, relations, the
  // driver's command to SUMO, the step's row. Never throws: trouble ends the vehicle.
  // The same as sense(), plan() and act() in turn.
  void step(double t_s, const SharedPlans* plans = nullptr);
  // The three parts of a step, for planning several vehicles in parallel threads:
  // sense() and act() call libsumo (the main thread only); plan() does not (any thread,
  // one per vehicle; `plans` and the lane cache are only read then).
  // sense: presence and the world read; true when the vehicle is driving (then plan()
  // and act() follow).
  bool sense(double t_s);
  // Guide line, relations and the driver's command (its trouble is kept for act()).
  void plan(const SharedPlans* plans);
  // The command to SUMO and the step's row.
  void act(double t_s);
  // The plan of the last act(), along the guide line (none: SUMO drives or no plan).
  const std::optional<SharedPlan>& shared_plan() const { return shared_plan_; }
  // Ends it (no-op when already done).
  void end(bool complete, const std::string& reason);
  // Once done: frees what only a driving vehicle needs (the driver and its solver, the
  // guide line, the relations' lanes, the open output files, the per-step planning
  // times) and keeps what its summary and outputs still need (summary, metrics, stall
  // log), so that a fleet's memory follows the vehicles in the net, not all that ever
  // drove. No-op before done; main thread only, outside sense/plan/act.
  void release();

  const std::string& id() const { return options_.id; }
  bool departed() const { return departed_; }
  bool done() const { return done_; }
  bool complete() const { return summary_.complete; }  // once done
  const std::string& reason() const { return summary_.reason; }
  int steps() const { return metrics_.steps(); }
  const std::optional<StepRow>& last_row() const { return last_row_; }
  const std::optional<double>& last_command() const { return last_command_; }
  // The guide line from the front to where the last plan ends, x0, y0, x1, y1, ...
  // (Sampled when asked, not every step: only the GUI draws it.)
  std::vector<double> planned_path() const;

  RunSummary summary(const RunClock& clock) const;  // so far
  // The final summary, written to summary.json with stalls.csv (a failure to write
  // stalls.csv makes the run incomplete).
  RunSummary write_outputs(const RunClock& clock);

 private:
  // Presence after the step: false when it is not driving (waiting, or it ended now).
  bool present(double t_s);
  bool update_guide_line(const EgoState& ego);  // true when rebuilt (envelope too)
  void record(double t_s, const WorldSnapshot& world, const NeighbourRelations& relations,
              const ControlOutput& command, const std::optional<double>& previous_command);
  void write_summary_marker();
  // While the planner drives: SUMO's non-strategic lane changes off while a neighbour
  // lane's bend ahead is beyond the car's braking (lane_change_guard.hpp), on otherwise.
  void guard_lane_changes(const EgoState& ego, const std::optional<double>& command);
  // The settled maxima and time inserted over the limit (RunSummary).
  void note_settling(const StepRow& row, const MotionState& state);
  // What plan() hands to act().
  struct PendingStep {
    WorldSnapshot world;
    NeighbourRelations relations;
    ControlOutput command;
    bool rebuilt = false;
    std::string error;  // plan() failed: act() ends the vehicle with it
  };

  ControlledVehicleOptions options_;
  std::unique_ptr<Controller> driver_;
  LaneCache& lanes_;
  RunSummary summary_;  // labels, then counters as the run goes
  double start_time_s_;
  std::optional<StepsCsvWriter> steps_csv_;
  std::optional<RunArtifacts> artifacts_;
  SumoWorldReader reader_;
  GuideLineTracker guide_;
  NeighbourRelationAssessor assessor_;
  SpeedEnvelope envelope_;
  MetricsAccumulator metrics_;
  LaneChangeGuard lane_change_guard_;
  std::optional<int> lane_change_mode_;  // the vehicle's own laneChangeMode (read once)
  bool lane_changes_held_ = false;
  StallLog stall_log_;
  double neighbours_total_ = 0.0;
  double dropped_total_ = 0.0;
  bool departed_ = false;
  bool done_ = false;
  double plan_end_s_ = -1.0;  // guide-line s where the last plan ends (< 0: none)
  std::optional<PendingStep> pending_;
  std::optional<SharedPlan> shared_plan_;
  std::optional<double> last_command_;
  std::optional<StepRow> last_row_;
  double last_odometer_ = 0.0;
  bool settled_ = false;  // the lateral limit can be kept (RunSummary::inserted_over_limit_s)
};

}  // namespace inlane::sim
