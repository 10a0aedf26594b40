// inlane::Controller (sim/inlane/controller.hpp): the controlled vehicles of a SUMO run
// that the caller steps, each a ControlledVehicle with its own driver.
#include <libsumo/libsumo.h>

#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>

#include "sim/control/controller_settings.hpp"
#include "sim/control/parallel_for.hpp"
#include "sim/control/vehicle_selection.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/io/fleet_outputs.hpp"
#include "sim/io/steps_csv.hpp"
#include "sim/io/summary_json.hpp"
#include "sim/sumo/traffic_observer.hpp"

namespace inlane {
namespace {

using Clock = std::chrono::steady_clock;

VehicleStep public_step(const sim::StepRow& row, const std::optional<double>& command) {
  VehicleStep out;
  out.t = row.t;
  out.s = row.s;
  out.x = row.x;
  out.y = row.y;
  out.v = row.v;
  out.a = row.a;
  out.jerk = row.jerk;
  out.kappa = row.kappa;
  out.ac = row.ac;
  out.ac_lane = row.ac_lane;
  out.speed_limit = row.speed_limit;
  out.v_envelope = row.v_envelope;
  out.gap = row.gap;
  out.ttc = row.ttc;
  out.rung = row.rung;
  out.solve_ms = row.solve_ms;
  out.command_mps = command;
  return out;
}

VehicleSummary public_summary(const sim::RunSummary& s) {
  VehicleSummary out;
  out.id = s.ego_id;
  out.complete = s.complete;
  out.reason = s.reason;
  out.steps = s.metrics.steps;
  out.travel_time_s = s.metrics.travel_time_s;
  out.distance_m = s.metrics.distance_m;
  out.max_abs_ac = s.metrics.max_abs_ac;
  out.seconds_over_ac = s.metrics.seconds_over_ac;
  out.max_abs_ac_lane = s.metrics.max_abs_ac_lane;
  out.seconds_over_ac_lane = s.metrics.seconds_over_ac_lane;
  out.rms_jerk = s.metrics.rms_jerk;
  out.max_abs_jerk = s.metrics.max_abs_jerk;
  out.min_gap_m = s.metrics.min_gap_m;
  out.min_ttc_s = s.metrics.min_ttc_s;
  out.collisions = s.collisions;
  out.stalled_s = s.stalled_s;
  out.solve_ms_p50 = s.metrics.solve_ms_p50;
  out.solve_ms_p99 = s.metrics.solve_ms_p99;
  out.solver_ms_p99 = s.metrics.solver_ms_p99;
  out.rung_counts = s.metrics.rung_counts;
  out.json = sim::to_json(s).dump(2);
  return out;
}

}  // namespace

class Controller::Impl {
 public:
  explicit Impl(const ControllerOptions& options) {
    if (const std::string error = validate(options); !error.empty()) throw std::invalid_argument(error);
    if (!libsumo::Simulation::isLoaded())
      throw std::logic_error("inlane::Controller: no SUMO simulation is running (start it first)");
    settings_ = sim::controller_settings(options);
    selection_ = options.vehicles;
    out_dir_ = options.out_dir;
    threads_ = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    // Planning threads never call libsumo: every lane is read before the first step.
    lanes_.preload();
    start_time_s_ = last_time_s_ = libsumo::Simulation::getTime();
    step_s_ = libsumo::Simulation::getDeltaT();
    for (const std::string& id : options.vehicles.ids) add_vehicle(id);
    if (options.observe_traffic && selection_.fleet() && !out_dir_.empty())
      traffic_ = std::make_unique<sim::TrafficObserver>(settings_.labels.ac_limit_mps2, step_s_);
  }

  void step() {
    if (finished_) return;
    try {
      last_time_s_ = libsumo::Simulation::getTime();
      if (picks_up()) pick_up_departures();
    } catch (const std::exception& e) {  // SUMO is gone: nothing can be controlled any more
      const std::string reason = "SUMO ended or failed after t = " + sim::csv_number(last_time_s_) + " s: " + e.what();
      for (auto& vehicle : vehicles_) vehicle->end(false, reason);
      return;
    }
    try {
      lanes_.refresh_signals();
    } catch (const std::exception& e) {
      for (auto& vehicle : vehicles_) vehicle->end(false, std::string("SUMO: ") + e.what());
      return;
    }
    std::vector<sim::ControlledVehicle*> driving;
    for (auto& vehicle : vehicles_)
      if (vehicle->sense(last_time_s_)) driving.push_back(vehicle.get());
    plan_all(driving);
    for (sim::ControlledVehicle* vehicle : driving) vehicle->act(last_time_s_);
    publish_plans();
    for (auto& vehicle : vehicles_) vehicle->release();  // those done by now
    for (size_t i = 0; i < vehicles_.size(); ++i)
      if (fleet_[i].vtype.empty() && vehicles_[i]->departed()) note_departure(i);
    if (traffic_) traffic_->step(last_time_s_, controlled_);
  }

  // Listed ids: when each is done; vTypes or a share: when SUMO has no vehicle left to
  // depart and every controlled one is done (else the end time ends the run).
  bool finished() const {
    for (const auto& vehicle : vehicles_)
      if (!vehicle->done()) return false;
    if (!picks_up() && !(traffic_ && vehicles_.empty())) return true;
    try {
      return libsumo::Simulation::getMinExpectedNumber() == 0;
    } catch (const std::exception&) {
      return true;
    }
  }

  std::vector<VehicleResult> results() const {
    std::vector<VehicleResult> out;
    for (const auto& vehicle : vehicles_) out.push_back(result(*vehicle));
    return out;
  }

  std::optional<VehicleResult> result(const std::string& id) const {
    for (const auto& vehicle : vehicles_)
      if (vehicle->id() == id) return result(*vehicle);
    return std::nullopt;
  }

  RunSummary summary() const {
    if (finished_) return final_;
    std::vector<sim::RunSummary> parts;
    for (const auto& vehicle : vehicles_) parts.push_back(vehicle->summary(clock()));
    return combine(parts);
  }

  // complete_driving: a vehicle still driving ends complete (the end time), else
  // incomplete with `reason`.
  RunSummary end(bool complete_driving, const std::string& reason) {
    if (finished_) return final_;
    for (auto& vehicle : vehicles_) {
      if (!vehicle->departed())
        vehicle->end(false, complete_driving ? "the ego '" + vehicle->id() + "' did not depart before the end time" : reason);
      vehicle->end(complete_driving, reason);
    }
    std::vector<sim::RunSummary> parts;
    const sim::RunClock run_clock = clock();
    for (auto& vehicle : vehicles_) parts.push_back(vehicle->write_outputs(run_clock));
    if (selection_.fleet() && !out_dir_.empty()) write_fleet_outputs(parts, run_clock);
    if (traffic_) traffic_->write(out_dir_, complete_driving, reason);
    final_ = combine(parts);
    finished_ = true;
    return final_;
  }

 private:
  // Every plan of the step reads the plans of the step before (shared_plans_), so the
  // order and the threads do not matter; ControlledVehicle::plan never throws.
  void plan_all(const std::vector<sim::ControlledVehicle*>& driving) {
    const sim::SharedPlans* plans = settings_.planner.share_plans ? &shared_plans_ : nullptr;
    sim::parallel_for(static_cast<int>(driving.size()), threads_, [&](int i) { driving[i]->plan(plans); });
  }

  void publish_plans() {
    if (!settings_.planner.share_plans) return;
    for (const auto& vehicle : vehicles_) {
      if (vehicle->shared_plan())
        shared_plans_[vehicle->id()] = *vehicle->shared_plan();
      else
        shared_plans_.erase(vehicle->id());  // SUMO drives it, or it is done
    }
  }

  bool picks_up() const { return !selection_.vtypes.empty() || selection_.penetration > 0.0; }

  void add_vehicle(const std::string& id) {
    sim::ControlledVehicleOptions vehicle = settings_.vehicle;
    vehicle.id = id;
    // A fleet: each vehicle's files in a folder of its own.
    if (selection_.fleet() && !out_dir_.empty()) vehicle.out_dir = out_dir_ + "/vehicles/" + id;
    sim::RunSummary labels = settings_.labels;
    labels.ego_id = id;
    vehicles_.push_back(std::make_unique<sim::ControlledVehicle>(vehicle, sim::make_driver(settings_), lanes_, labels,
                                                                 last_time_s_, step_s_));
    fleet_.push_back({});
    controlled_.insert(id);
  }

  // Vehicles SUMO inserted in its last step that the selection takes (listed ids are
  // already there; in SUMO's order of insertion, so runs are reproducible).
  void pick_up_departures() {
    for (const std::string& id : libsumo::Simulation::getDepartedIDList()) {
      if (controlled_.count(id) > 0) continue;
      if (sim::is_selected(selection_, id, libsumo::Vehicle::getTypeID(id))) add_vehicle(id);
    }
  }

  void note_departure(size_t i) {
    try {
      fleet_[i].vtype = libsumo::Vehicle::getTypeID(vehicles_[i]->id());
    } catch (const std::exception&) {
      fleet_[i].vtype = "?";  // already gone again
    }
    fleet_[i].depart_s = last_time_s_;
  }

  void write_fleet_outputs(const std::vector<sim::RunSummary>& parts, const sim::RunClock& run_clock) {
    std::vector<sim::FleetVehicle> rows;
    for (size_t i = 0; i < parts.size(); ++i) rows.push_back({fleet_[i].vtype, fleet_[i].depart_s, parts[i]});
    sim::write_file_atomically(out_dir_ + "/vehicles.csv", sim::vehicles_csv(rows));
    sim::write_file_atomically(out_dir_ + "/summary.json",
                               sim::fleet_summary_json(rows, settings_.labels, run_clock.sim_time_s, run_clock.wall_s));
  }
  static VehicleResult result(const sim::ControlledVehicle& vehicle) {
    VehicleResult out;
    out.id = vehicle.id();
    out.status = vehicle.done() ? VehicleStatus::Done : vehicle.departed() ? VehicleStatus::Driving : VehicleStatus::Waiting;
    out.steps = vehicle.steps();
    if (vehicle.last_row()) {
      out.last = public_step(*vehicle.last_row(), vehicle.last_command());
      out.last->planned_path = vehicle.planned_path();
    }
    out.complete = vehicle.complete();
    out.reason = vehicle.reason();
    return out;
  }

  sim::RunClock clock() const {
    return {last_time_s_ - start_time_s_, std::chrono::duration<double>(Clock::now() - wall_start_).count()};
  }

  RunSummary combine(const std::vector<sim::RunSummary>& parts) const {
    RunSummary out;
    out.complete = !parts.empty();
    for (const sim::RunSummary& part : parts) {
      out.vehicles.push_back(public_summary(part));
      if (out.complete) out.reason = part.reason;
      out.complete = out.complete && part.complete;
    }
    const sim::RunClock run_clock = clock();
    out.sim_time_s = run_clock.sim_time_s;
    out.wall_s = run_clock.wall_s;
    out.realtime_factor = out.wall_s > 0.0 ? out.sim_time_s / out.wall_s : 0.0;
    return out;
  }

  const Clock::time_point wall_start_ = Clock::now();
  sim::ControllerSettings settings_;
  sim::LaneCache lanes_;  // static lane data, shared by the vehicles
  sim::SharedPlans shared_plans_;  // each controlled vehicle's plan of the last step
  int threads_ = 1;
  std::vector<std::unique_ptr<sim::ControlledVehicle>> vehicles_;
  struct FleetInfo {
    std::string vtype;  // empty until it departed
    double depart_s = 0.0;
  };
  std::vector<FleetInfo> fleet_;     // one per vehicles_
  std::set<std::string> controlled_;  // ids in vehicles_
  std::unique_ptr<sim::TrafficObserver> traffic_;  // every vehicle's metrics (observe_traffic)
  inlane::VehicleSelection selection_;
  std::string out_dir_;
  double step_s_ = 0.1;
  double start_time_s_ = 0.0;
  double last_time_s_ = 0.0;
  bool finished_ = false;
  RunSummary final_;
};

Controller::Controller(const ControllerOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Controller::~Controller() = default;
Controller::Controller(Controller&&) noexcept = default;
Controller& Controller::operator=(Controller&&) noexcept = default;

void Controller::step() { impl_->step(); }
bool Controller::finished() const { return impl_->finished(); }
std::vector<VehicleResult> Controller::vehicles() const { return impl_->results(); }
std::optional<VehicleResult> Controller::vehicle(const std::string& id) const { return impl_->result(id); }
RunSummary Controller::summary() const { return impl_->summary(); }
RunSummary Controller::finish(const std::string& reason) { return impl_->end(true, reason); }
RunSummary Controller::abort(const std::string& reason) { return impl_->end(false, reason); }

}  // namespace inlane
