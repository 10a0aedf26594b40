#include "sim/control/controlled_vehicle.hpp"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "planner/solvers/thread_cpu_time.hpp"
#include "sim/control/insertion_check.hpp"
#include "sim/io/summary_json.hpp"

namespace inlane::sim {
namespace {

using Clock = std::chrono::steady_clock;

// Braking may exceed a_c,max by this much and the car counts as settled (the planner's
// own margin is 0.1 m/s^2).
constexpr double kSettledTolerance_mps2 = 0.05;

// A command and the speed SUMO then drove differ by more than this: SUMO clipped it.
constexpr double kClipTolerance_mps = 0.05;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The guide line from the ego's front to end_s, about 1 m apart (empty for end_s < 0).
std::vector<double> path_ahead(const GuideLineTracker& guide, double end_s) {
  std::vector<double> xy;
  if (end_s < 0.0 || !guide.ready()) return xy;
  const double from = guide.ego_s();
  const int pieces = std::clamp(static_cast<int>(std::ceil(end_s - from)), 1, 200);
  xy.reserve(2 * (pieces + 1));
  for (int i = 0; i <= pieces; ++i) {
    const GuidePoint p = guide.line().evaluate(from + (end_s - from) * i / pieces);
    xy.push_back(p.x);
    xy.push_back(p.y);
  }
  return xy;
}

}  // namespace

ControlledVehicle::ControlledVehicle(ControlledVehicleOptions options, std::unique_ptr<Controller> driver,
                                     LaneCache& lanes, RunSummary labels, double start_time_s, double step_s)
    : options_(std::move(options)),
      driver_(std::move(driver)),
      lanes_(lanes),
      summary_(std::move(labels)),
      start_time_s_(start_time_s),
      reader_(options_.id, options_.reader, lanes),
      guide_(options_.guide, phase_one_builder(options_.phase_one), lanes.lookup()),
      assessor_(options_.relations, lanes.link_priority_function()),
      metrics_(options_.limits.ac_max_mps2, step_s),
      lane_change_guard_(options_.lane_change, lanes.lookup()) {
  summary_.ego_id = options_.id;
  summary_.step_s = step_s;
  if (!options_.out_dir.empty()) {
    std::filesystem::create_directories(options_.out_dir);
    steps_csv_.emplace(options_.out_dir + "/steps.csv");
    artifacts_.emplace(options_.out_dir);
    write_summary_marker();
  }
}

// Until the run ends, summary.json says it did not finish, so that a killed run never
// leaves an older complete summary behind.
void ControlledVehicle::write_summary_marker() {
  RunSummary marker = summary_;
  marker.reason = "the run did not finish (killed or crashed before writing its summary)";
  write_summary_json(options_.out_dir + "/summary.json", marker);
}

void ControlledVehicle::end(bool complete, const std::string& reason) {
  if (done_) return;
  done_ = true;
  summary_.complete = complete;
  summary_.reason = reason;
}

void ControlledVehicle::release() {
  if (!done_ || !driver_) return;
  driver_.reset();
  steps_csv_.reset();
  artifacts_.reset();
  pending_.reset();
  shared_plan_.reset();
  plan_end_s_ = -1.0;  // planned_path(): none
  guide_ = GuideLineTracker(options_.guide, phase_one_builder(options_.phase_one), lanes_.lookup());
  assessor_ = NeighbourRelationAssessor(options_.relations, lanes_.link_priority_function());
  envelope_ = SpeedEnvelope();
  lane_change_guard_ = LaneChangeGuard(options_.lane_change, lanes_.lookup());
  metrics_.freeze();
}

void ControlledVehicle::step(double t_s, const SharedPlans* plans) {
  if (!sense(t_s)) return;
  plan(plans);
  act(t_s);
}

bool ControlledVehicle::sense(double t_s) {
  pending_.reset();
  shared_plan_.reset();
  if (done_) return false;
  try {
    if (!present(t_s)) return false;
    pending_.emplace();
    pending_->world = reader_.read();
    return true;
  } catch (const std::exception& e) {
    pending_.reset();
    end(false, e.what());
    return false;
  }
}

void ControlledVehicle::plan(const SharedPlans* plans) {
  if (!pending_) return;
  PendingStep& step = *pending_;
  try {
    step.rebuilt = update_guide_line(step.world.ego);
    const auto relations_start = Clock::now();
    const double relations_cpu_start_s = thread_cpu_s();
    step.relations = assessor_.assess(step.world, guide_, step.rebuilt, lanes_.lookup());
    const double relations_ms = ms_since(relations_start);
    const double relations_cpu_ms = 1000.0 * (thread_cpu_s() - relations_cpu_start_s);
    RunArtifacts* artifacts = artifacts_ ? &*artifacts_ : nullptr;
    ControlInput input{step.world, guide_, envelope_, step.rebuilt, summary_.step_s, artifacts, lanes_.lookup(),
                       &step.relations, plans, guide_.curvature_changed()};
    step.command = driver_->control(input);
    // The relations are the first part of a planning step (the baseline does not plan).
    if (step.command.speed_mps) {
      step.command.solve_ms += relations_ms;
      step.command.solve_cpu_ms += relations_cpu_ms;
    }
  } catch (const std::exception& e) {
    step.error = e.what();
  }
}

void ControlledVehicle::act(double t) {
  if (!pending_ || done_) return;
  PendingStep step = std::move(*pending_);
  pending_.reset();
  try {
    if (!step.error.empty()) throw std::runtime_error(step.error);
    const WorldSnapshot& world = step.world;
    const std::optional<double> previous_command = last_command_;
    if (last_command_ && std::abs(world.ego.speed_mps - *last_command_) > kClipTolerance_mps)
      ++summary_.sumo_clipped_steps;
    neighbours_total_ += static_cast<double>(world.neighbours.size());
    dropped_total_ += step.relations.dropped;
    const ControlOutput& command = step.command;
    summary_.predictions += command.predicted_neighbours;
    summary_.shared_plan_predictions += command.shared_plans_used;
    if (command.speed_mps) libsumo::Vehicle::setSpeed(options_.id, *command.speed_mps);
    guard_lane_changes(world.ego, command.speed_mps);
    last_command_ = command.speed_mps;
    plan_end_s_ = command.plan_end_s;
    if (command.speed_mps && !command.trajectory.empty() && guide_.ready())
      shared_plan_ = share_plan(guide_.line(), command.trajectory, t, world.ego.length_m, world.ego.width_m);
    record(t, world, step.relations, command, previous_command);
  } catch (const std::exception& e) {
    end(false, e.what());
  }
}

void ControlledVehicle::guard_lane_changes(const EgoState& ego, const std::optional<double>& command) {
  bool hold = false;
  if (command) {
    // SUMO changes lanes after moving, at about the commanded speed.
    EgoState next = ego;
    next.speed_mps = std::max(ego.speed_mps, *command);
    hold = lane_change_guard_.assess(next).any();
  }
  if (hold) summary_.lane_changes_held_s += summary_.step_s;
  if (hold == lane_changes_held_) return;
  if (!lane_change_mode_) lane_change_mode_ = libsumo::Vehicle::getLaneChangeMode(options_.id);
  libsumo::Vehicle::setLaneChangeMode(options_.id,
                                      hold ? LaneChangeGuard::held_mode(*lane_change_mode_) : *lane_change_mode_);
  lane_changes_held_ = hold;
}

bool ControlledVehicle::present(double t) {
  const std::string& id = options_.id;
  summary_.collisions += departed_ ? reader_.ego_collisions_last_step() : 0;
  const EgoPresence presence = reader_.update_presence();
  if (presence == EgoPresence::NotYetDeparted) {
    if (t - start_time_s_ > options_.depart_timeout_s)
      end(false, "the ego '" + id + "' did not depart within " +
                     std::to_string(static_cast<int>(options_.depart_timeout_s)) + " s of simulation time");
    else if (libsumo::Simulation::getMinExpectedNumber() == 0)
      end(false, "the simulation has no vehicles left and the ego '" + id + "' never departed");
    return false;
  }
  if (presence == EgoPresence::Arrived) {
    const bool at_end = reader_.arrival_at_route_end(summary_.step_s);
    end(at_end, at_end ? "ego arrived at the end of its route" : "ego left the simulation before the end of its route");
    return false;
  }
  if (presence == EgoPresence::Teleported || presence == EgoPresence::Vanished) {
    end(false, std::string("ego ") + to_string(presence) + " (SUMO removed it from the road) at t = " +
                   csv_number(t) + " s");
    return false;
  }
  if (!departed_) {
    departed_ = true;
    driver_->on_departure(id);
    last_odometer_ = libsumo::Vehicle::getDistance(id);
  }
  return true;
}

bool ControlledVehicle::update_guide_line(const EgoState& ego) {
  const bool rebuilt = guide_.update(ego);
  // A failed build keeps the last line or brakes (guide_line_tracker.hpp): the summary says so.
  summary_.guide_line_failures = guide_.failed_builds();
  summary_.guide_line_error = guide_.last_build_error();
  if (!rebuilt && !guide_.curvature_changed()) return false;
  SpeedEnvelopeOptions envelope_options;
  envelope_options.decel_mps2 = options_.envelope_decel_mps2;
  envelope_ = SpeedEnvelope(guide_.planning_curvature(), guide_.line().length(), options_.limits,
                            guide_.speed_limit_zones(), envelope_options);
  summary_.guide_line_ms_max = guide_.max_build_ms();
  if (!rebuilt) return false;  // the same line, planned for a waiting rebuild's bends too
  if (artifacts_) artifacts_->write_guide_line(guide_.line(), guide_.route_offset_m(), guide_.lanes().path.points());
  summary_.guide_line_builds = guide_.builds();
  summary_.guide_line_deferred = guide_.deferred_adoptions();
  return true;
}

std::vector<double> ControlledVehicle::planned_path() const { return path_ahead(guide_, plan_end_s_); }

void ControlledVehicle::record(double t, const WorldSnapshot& world, const NeighbourRelations& relations,
                               const ControlOutput& command, const std::optional<double>& previous_command) {
  StepRow row;
  row.t = t;
  row.s = guide_.route_offset_m() + guide_.ego_s();
  row.x = world.ego.x;
  row.y = world.ego.y;
  row.v = world.ego.speed_mps;
  row.a = world.ego.accel_mps2;
  row.kappa = guide_.line().kappa(guide_.ego_s());
  row.kappa_lane = guide_.ego_lane_kappa();
  row.speed_limit = guide_.speed_limit_at(guide_.ego_s());
  row.v_envelope = envelope_.empty() ? kNoValue : envelope_.speed(guide_.ego_s());
  if (world.leader_gap_m >= 0.0) {
    row.gap = world.leader_gap_m;
    row.ttc = time_to_collision(world.leader_gap_m, world.ego.speed_mps, world.leader_speed_mps);
  }
  row.rung = command.rung;
  row.solve_ms = command.solve_ms;
  row.solve_cpu_ms = command.solve_cpu_ms;
  last_row_ = metrics_.add(row);
  note_settling(*last_row_, MotionState{guide_.ego_s(), world.ego.speed_mps, world.ego.accel_mps2});
  if (command.speed_mps) {
    metrics_.add_solver_ms(command.solver_ms);
    metrics_.add_status(command.status);
    if (command.past_budget) metrics_.add_budget_overrun();
  }
  if (steps_csv_) steps_csv_->write(*last_row_);
  const double odometer = libsumo::Vehicle::getDistance(options_.id);
  metrics_.add_distance(std::max(0.0, odometer - last_odometer_));
  last_odometer_ = odometer;
  const bool sumo_held = previous_command && *previous_command > world.ego.speed_mps + 0.01;
  const bool stalled =
      world.ego.speed_mps < kStallSpeedMps && stand_reason(world, relations, guide_.ego_s(), sumo_held).empty();
  stall_log_.add(stalled, t, summary_.step_s, row.s, row.x, row.y, command.held_by, command.bound_ahead_m);
}

void ControlledVehicle::note_settling(const StepRow& row, const MotionState& state) {
  // Settled once even braking hard keeps the limit ahead and the car is within it now
  // (a car SUMO inserted within reach of the limit is settled from its first step).
  if (!settled_) {
    const double limit = options_.limits.ac_max_mps2;
    const bool within = std::abs(row.ac) <= limit && std::abs(row.ac_lane) <= limit;
    const double horizon_s = summary_.horizon_s > 0.0 ? summary_.horizon_s : 8.0;
    settled_ = within && guide_.ready() &&
               lateral_excess_when_braking(state, options_.limits, guide_.planning_curvature(), horizon_s,
                                           summary_.step_s) <= kSettledTolerance_mps2;
    if (!settled_) {
      summary_.inserted_over_limit_s += summary_.step_s;
      return;
    }
  }
  summary_.max_abs_ac_settled = std::max(summary_.max_abs_ac_settled, std::abs(row.ac));
  summary_.max_abs_ac_lane_settled = std::max(summary_.max_abs_ac_lane_settled, std::abs(row.ac_lane));
}

RunSummary ControlledVehicle::summary(const RunClock& clock) const {
  RunSummary out = summary_;
  out.metrics = metrics_.summary();
  StallLog stalls = stall_log_;
  stalls.finish();  // a stall still going on counts so far
  out.stalled_s = stalls.stalled_s();
  out.stalls = static_cast<int>(stalls.stalls().size());
  if (out.metrics.steps > 0) {
    out.neighbours_per_step = neighbours_total_ / out.metrics.steps;
    out.neighbours_dropped_per_step = dropped_total_ / out.metrics.steps;
  }
  out.wall_s = clock.wall_s;
  out.sim_time_s = clock.sim_time_s;
  out.realtime_factor = clock.wall_s > 0.0 ? clock.sim_time_s / clock.wall_s : 0.0;
  return out;
}

RunSummary ControlledVehicle::write_outputs(const RunClock& clock) {
  stall_log_.finish();
  RunSummary out = summary(clock);
  if (options_.out_dir.empty()) return out;
  try {
    stall_log_.write_csv(options_.out_dir + "/stalls.csv");
  } catch (const std::exception& e) {
    if (out.reason.empty() || out.complete) out.reason = e.what();
    out.complete = false;
  }
  write_summary_json(options_.out_dir + "/summary.json", out);
  return out;
}

}  // namespace inlane::sim
