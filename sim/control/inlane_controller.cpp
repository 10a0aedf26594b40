// inlane::Controller (sim/inlane/controller.hpp): the controlled vehicles of a SUMO run
// that the caller steps, each a ControlledVehicle with its own driver.
#include <libsumo/libsumo.h>

#include <chrono>
#include <stdexcept>

#include "sim/control/controller_settings.hpp"
#include "sim/io/summary_json.hpp"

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
    start_time_s_ = last_time_s_ = libsumo::Simulation::getTime();
    const double step_s = libsumo::Simulation::getDeltaT();
    for (const std::string& id : options.vehicles.ids) {
      sim::ControlledVehicleOptions vehicle = settings_.vehicle;
      vehicle.id = id;
      vehicles_.push_back(std::make_unique<sim::ControlledVehicle>(vehicle, sim::make_driver(settings_), lanes_,
                                                                   settings_.labels, start_time_s_, step_s));
    }
  }

  void step() {
    if (finished_) return;
    try {
      last_time_s_ = libsumo::Simulation::getTime();
    } catch (const std::exception& e) {  // SUMO is gone: nothing can be controlled any more
      for (auto& vehicle : vehicles_) vehicle->end(false, std::string("SUMO: ") + e.what());
      return;
    }
    for (auto& vehicle : vehicles_) vehicle->step(last_time_s_);
  }

  bool finished() const {
    for (const auto& vehicle : vehicles_)
      if (!vehicle->done()) return false;
    return true;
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
    final_ = combine(parts);
    finished_ = true;
    return final_;
  }

 private:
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
  std::vector<std::unique_ptr<sim::ControlledVehicle>> vehicles_;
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
