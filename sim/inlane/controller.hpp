#pragma once
// inlane's public C++ API: curvature-aware speed planning for vehicles of a SUMO
// simulation that YOUR program runs. Start SUMO (libsumo), construct an
// inlane::Controller, and call step() after every simulation step:
//
//   libsumo::Simulation::start(inlane::sumo_command_line("scenario.sumocfg", {"--seed", "42"}));
//   inlane::Controller controller(options);          // options.vehicles.ids = {"ego"}, ...
//   while (libsumo::Simulation::getTime() < 60.0 && !controller.finished()) {
//     libsumo::Simulation::step();
//     controller.step();                              // reads the world, plans, commands
//   }
//   inlane::RunSummary summary = controller.finish();
//
// step() reads the controlled vehicles and their neighbours from SUMO, plans (Phase I
// guide line, Phase II speed profile) and commands each vehicle's speed for the next
// step (Vehicle::setSpeed); with Driver::Sumo it only measures SUMO's own driver.
// `inlane sim` is this same loop. Only standard-library types cross this header.
// From a libtraci loop (SUMO in its own process, or one that another client steps) link
// inlane::inlane_traci and SUMO::libtracicpp instead of inlane::inlane and
// SUMO::libsumocpp: the same class on the libtraci build (`inlane attach` runs on it).
//
// The planner assumes SUMO's ballistic update (--step-method.ballistic true: a commanded
// speed is the speed at the end of the step); sumo_command_line() adds it, with
// --step-length 0.1, when the config and your arguments leave them unset.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace inlane {

// Who drives the controlled vehicles: the planner, or SUMO's own car-following model
// (the baseline: nothing is commanded, the same metrics are measured).
enum class Driver { Planner, Sumo };
// Phase II's objective weights (the paper's Fig. 4 styles).
enum class Preset { Comfort, Sport };
// Phase II's first solver: Ipopt (the reference) or the banded interior point
// (thread-safe, no global state); the other rungs (SLSQP, braking) stay behind either.
// Phase II's first rung. Auto: Ipopt (the reference) for a single vehicle, the stagewise
// interior point for a fleet (thread-safe: its vehicles plan in parallel; Ipopt's MUMPS
// is not, and stays behind it as the next rung).
enum class Solver { Auto, Ipopt, Stagewise };
// How neighbours are predicted over the horizon, along their own lanes.
enum class Prediction { ConstantSpeed, ConstantAcceleration };

// Phase II's dynamic limits; ac_max_mps2 bounds |v^2 kappa| (and is what the metrics'
// seconds-over-limit count against).
struct Limits {
  double v_max_mps = 30.0;
  double a_min_mps2 = -4.0;
  double a_max_mps2 = 2.0;
  double jerk_min_mps3 = -4.0;
  double jerk_max_mps3 = 4.0;
  double ac_max_mps2 = 2.0;
};

// Which vehicles the controller drives: the listed ids, every vehicle of the listed
// vTypes, and a share `penetration` of all departing vehicles, drawn from `seed` and the
// vehicle's id alone (so that the vehicles of P = 0.25 are among those of P = 0.5). Each
// gets its own planner state (guide line, warm start, budget) and is picked up the step it
// departs; it is released when it arrives or SUMO removes it. One listed id and nothing
// else is a single-ego run (its files in out_dir itself); anything more is a fleet (each
// vehicle's files in out_dir/vehicles/ID/, with out_dir/vehicles.csv and summary.json).
struct VehicleSelection {
  std::vector<std::string> ids = {"ego"};
  std::vector<std::string> vtypes;
  double penetration = 0.0;  // [0, 1]
  unsigned seed = 42;
  bool fleet() const { return ids.size() != 1 || !vtypes.empty() || penetration > 0.0; }
};

struct PlanningOptions {
  double dt_s = 0.1;                  // Phase II time grid
  int replan_iterations = 15;         // solver iterations a replan may take (0: no limit; reproducible)
  double replan_budget_ms = 0.0;      // wall-clock budget of a planning step (0: none; machine-dependent)
  bool right_of_way = true;           // give way by SUMO's link priorities at the next junction
  bool lane_relations = true;         // predict only neighbours whose lanes meet the ego's
  Prediction prediction = Prediction::ConstantSpeed;
  double neighbour_radius_m = 150.0;  // SUMO context subscription around each vehicle
  // A fleet: a controlled neighbour is predicted by the plan it made the step before
  // (where SUMO drove it as planned); false: like any other vehicle (prediction above).
  bool shared_plans = true;
};

// Phase I: the lanes ahead resampled to knots and smoothed into a C2 guide line.
struct GuideLineOptions {
  double knot_spacing_m = 8.0;   // at least 0.5 m
  double max_deviation_m = 0.1;  // each knot moves at most this far
};

struct ControllerOptions {
  VehicleSelection vehicles;
  Driver driver = Driver::Planner;
  Preset preset = Preset::Comfort;
  Solver solver = Solver::Auto;
  double horizon_s = 8.0;  // (0, 60]
  Limits limits;
  PlanningOptions planning;
  GuideLineOptions guide_line;
  double depart_timeout_s = 300.0;  // SUMO seconds a vehicle may take to depart
  // The plans of a step are computed in this many threads (0: one per core; at most
  // 256). libsumo is called from the caller's thread alone, and the results are the same
  // for any number. Ipopt (MUMPS) is not thread-safe: its solves take turns (Solver).
  int threads = 0;
  // Output folder (created): steps.csv (as it grows), summary.json, stalls.csv,
  // guide_line.csv, knots.csv, plans.csv, path_time.csv, as `inlane sim` writes them.
  // Empty: no files, results only in memory.
  std::string out_dir;
  // A fleet with an out_dir: every vehicle's comfort metrics, controlled or not, in
  // out_dir/traffic.csv (sim/sumo/traffic_observer.hpp); no vehicle selected is then
  // allowed (the traffic alone, P = 0), and a run with none lasts until SUMO has no
  // vehicle left or the end time.
  bool observe_traffic = false;
  // Recorded in summary.json only: the scenario and how the run was started.
  std::string config_path;
  std::string command_line;
};

// A vehicle at the end of the last step: one row of steps.csv (README, "What a run
// writes"). inf where there is no value (no leader, no envelope).
struct VehicleStep {
  double t = 0.0;           // SUMO time, s
  double s = 0.0;           // distance along the route's guide lines, m
  double x = 0.0;           // front bumper, m
  double y = 0.0;
  double v = 0.0;           // m/s
  double a = 0.0;           // m/s^2
  double jerk = 0.0;        // m/s^3
  double kappa = 0.0;       // 1/m, guide line
  double ac = 0.0;          // m/s^2, v^2 kappa on the guide line
  double ac_lane = 0.0;     // m/s^2, v^2 kappa on the lane shape
  double speed_limit = 0.0; // m/s
  double v_envelope = 0.0;  // m/s
  double gap = 0.0;         // m, bumper to bumper to the leader
  double ttc = 0.0;         // s
  std::string rung;         // ipopt, stagewise, slsqp, braking, ..., or sumo
  double solve_ms = 0.0;    // the whole planning step
  std::optional<double> command_mps;  // the speed commanded for the next step (none: SUMO drives)
  // Where the current plan takes the front: the guide line from the front to the plan's
  // end, as x0, y0, x1, y1, ... (m, about 1 m apart; empty when SUMO drives).
  std::vector<double> planned_path;
};

enum class VehicleStatus {
  Waiting,  // not yet departed
  Driving,  // controlled this step
  Done      // arrived, left, removed, never departed, failed or the run ended (reason says)
};

struct VehicleResult {
  std::string id;
  VehicleStatus status = VehicleStatus::Waiting;
  bool complete = false;  // Done: it drove to its route's end or to the end of the run
  std::string reason;     // Done: why
  int steps = 0;          // steps driven
  std::optional<VehicleStep> last;  // the last step driven
};

// A vehicle's run so far (summary.json has every field; `json` is that document).
struct VehicleSummary {
  std::string id;
  bool complete = false;
  std::string reason;
  int steps = 0;
  double travel_time_s = 0.0;
  double distance_m = 0.0;
  double max_abs_ac = 0.0;       // on the guide line
  double seconds_over_ac = 0.0;
  double max_abs_ac_lane = 0.0;  // on the lane shapes
  double seconds_over_ac_lane = 0.0;
  double rms_jerk = 0.0;
  double max_abs_jerk = 0.0;
  std::optional<double> min_gap_m;  // none: never had a leader
  std::optional<double> min_ttc_s;
  int collisions = 0;
  double stalled_s = 0.0;
  double solve_ms_p50 = 0.0;
  double solve_ms_p99 = 0.0;
  double solver_ms_p99 = 0.0;  // Phase II's solver calls alone
  std::map<std::string, int> rung_counts;
  std::string json;  // summary.json's content for this vehicle
};

struct RunSummary {
  bool complete = false;  // every vehicle complete
  std::string reason;     // the first incomplete vehicle's reason, or the last one's
  std::vector<VehicleSummary> vehicles;
  double sim_time_s = 0.0;       // SUMO time covered since the controller was constructed
  double wall_s = 0.0;           // wall time since then
  double realtime_factor = 0.0;  // sim_time_s / wall_s
};

// SUMO's command line for a scenario with inlane's defaults for what the config and
// sumo_args leave unset (--step-length 0.1, --step-method.ballistic true, --seed 42,
// --no-step-log), then sumo_args. Throws std::invalid_argument naming the file when the
// config cannot be read.
std::vector<std::string> sumo_command_line(const std::string& config_path,
                                           const std::vector<std::string>& sumo_args = {});

// One line naming the field when options are unusable ("horizon_s: ..."), else empty.
std::string validate(const ControllerOptions& options);

class Controller {
 public:
  // Call once SUMO runs (libsumo::Simulation::start). Throws std::invalid_argument for
  // bad options (validate()) or an output folder it cannot write.
  explicit Controller(const ControllerOptions& options);
  // Destroyed without finish() or abort(), it leaves summary.json saying the run did not finish.
  ~Controller();
  Controller(Controller&&) noexcept;
  Controller& operator=(Controller&&) noexcept;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  // After each libsumo::Simulation::step(). Never throws for SUMO or planner trouble: a
  // vehicle that fails is Done with the reason.
  void step();
  // Every vehicle is done: nothing is left to control.
  bool finished() const;

  std::vector<VehicleResult> vehicles() const;
  std::optional<VehicleResult> vehicle(const std::string& id) const;
  RunSummary summary() const;  // so far

  // Ends the run where your loop ends it (the end time, or SUMO's end): vehicles still
  // driving are complete with `reason`, those still waiting are not. Writes summary.json
  // and stalls.csv. Later calls return the same summary.
  RunSummary finish(const std::string& reason = "end time reached");
  // Ends the run as failed (interrupted, SUMO failed in your loop): every vehicle not yet
  // done is incomplete with `reason`. Writes the files like finish().
  RunSummary abort(const std::string& reason);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inlane
