#include "sim/control/controller_settings.hpp"

#include <cmath>
#include <sstream>

#include "sim/sumo/sumo_session.hpp"

namespace inlane {
namespace {

bool finite_positive(double value) { return std::isfinite(value) && value > 0.0; }

constexpr double kMaxHorizon_s = 60.0;
constexpr double kMaxPlanSteps = 20000.0;  // Phase II's own limit on the grid
constexpr double kMinKnotSpacing_m = 0.5;  // finer knots only slow Phase I down

SpeedLimits speed_limits(const Limits& l) {
  return SpeedLimits{l.v_max_mps, l.a_min_mps2, l.a_max_mps2, l.jerk_min_mps3, l.jerk_max_mps3, l.ac_max_mps2};
}

// observe_traffic: no vehicle selected is a run of the traffic alone (P = 0, the baseline).
std::string validate_vehicles(const VehicleSelection& vehicles, bool observe_traffic) {
  for (const std::string& id : vehicles.ids)
    if (id.empty()) return "vehicles.ids: expected vehicle ids, got an empty one";
  for (const std::string& type : vehicles.vtypes)
    if (type.empty()) return "vehicles.vtypes: expected vType ids, got an empty one";
  if (!(vehicles.penetration >= 0.0 && vehicles.penetration <= 1.0))
    return "vehicles.penetration: expected a share in [0, 1], got " + std::to_string(vehicles.penetration);
  if (vehicles.ids.empty() && vehicles.vtypes.empty() && vehicles.penetration == 0.0 && !observe_traffic)
    return "vehicles.ids: expected at least one id (or vtypes, or a penetration > 0), got none";
  return {};
}

std::string validate_planning(const PlanningOptions& p, double horizon_s) {
  std::ostringstream out;
  if (!finite_positive(p.dt_s) || p.dt_s > horizon_s / 2.0 || horizon_s / p.dt_s > kMaxPlanSteps)
    out << "planning.dt_s: expected seconds > 0, at most half the horizon and at least 1/" << kMaxPlanSteps
        << " of it, got " << p.dt_s;
  else if (p.replan_iterations < 0)
    out << "planning.replan_iterations: expected a count >= 0 (0: no limit), got " << p.replan_iterations;
  else if (!(std::isfinite(p.replan_budget_ms) && p.replan_budget_ms >= 0.0))
    out << "planning.replan_budget_ms: expected milliseconds >= 0 (0: no budget), got " << p.replan_budget_ms;
  else if (!finite_positive(p.neighbour_radius_m))
    out << "planning.neighbour_radius_m: expected metres > 0, got " << p.neighbour_radius_m;
  return out.str();
}

}  // namespace

std::string validate(const ControllerOptions& options) {
  if (std::string error = validate_vehicles(options.vehicles, options.observe_traffic); !error.empty()) return error;
  std::ostringstream out;
  if (!finite_positive(options.horizon_s) || options.horizon_s > kMaxHorizon_s)
    out << "horizon_s: expected seconds in (0, " << kMaxHorizon_s << "], got " << options.horizon_s;
  else if (options.threads < 0 || options.threads > 256)
    out << "threads: expected a count in [0, 256] (0: one per core), got " << options.threads;
  else if (!finite_positive(options.depart_timeout_s))
    out << "depart_timeout_s: expected seconds > 0, got " << options.depart_timeout_s;
  else if (!std::isfinite(options.guide_line.knot_spacing_m) || options.guide_line.knot_spacing_m < kMinKnotSpacing_m)
    out << "guide_line.knot_spacing_m: expected metres >= " << kMinKnotSpacing_m << ", got "
        << options.guide_line.knot_spacing_m;
  else if (!finite_positive(options.guide_line.max_deviation_m))
    out << "guide_line.max_deviation_m: expected metres > 0, got " << options.guide_line.max_deviation_m;
  if (!out.str().empty()) return out.str();
  if (std::string error = validate_limits(speed_limits(options.limits)); !error.empty()) return error;
  return validate_planning(options.planning, options.horizon_s);
}

std::vector<std::string> sumo_command_line(const std::string& config_path, const std::vector<std::string>& sumo_args) {
  sim::SumoSessionOptions options;
  options.config_path = config_path;
  options.sumo_args = sumo_args;
  return sim::sumo_command_line(options);
}

}  // namespace inlane

namespace inlane::sim {

const char* to_string(inlane::Driver driver) { return driver == inlane::Driver::Planner ? "planner" : "sumo"; }
const char* to_string(inlane::Preset preset) { return preset == inlane::Preset::Comfort ? "comfort" : "sport"; }

ControllerSettings controller_settings(const inlane::ControllerOptions& options) {
  ControllerSettings out;
  const SpeedLimits limits = speed_limits(options.limits);
  RunSummary& labels = out.labels;
  labels.controller = to_string(options.driver);
  labels.preset = to_string(options.preset);
  labels.config = options.config_path;
  labels.command = options.command_line;
  labels.ego_id = options.vehicles.ids.empty() ? std::string() : options.vehicles.ids.front();
  labels.horizon_s = options.horizon_s;
  labels.ac_limit_mps2 = limits.ac_max_mps2;
  labels.limits = limits;

  PlannerControllerOptions& planner = out.planner;
  planner.preset = options.preset == inlane::Preset::Comfort ? SpeedPreset::Comfort : SpeedPreset::Sport;
  planner.horizon_s = options.horizon_s;
  planner.dt_s = options.planning.dt_s;
  planner.limits = limits;
  planner.predictor.model = options.planning.prediction == inlane::Prediction::ConstantSpeed
                                ? PredictionModel::ConstantSpeed
                                : PredictionModel::ConstantAcceleration;
  planner.predictor.horizon_s = options.horizon_s;
  planner.replan_budget_ms = options.planning.replan_budget_ms;
  planner.replan_budget_iterations = options.planning.replan_iterations;
  planner.use_stagewise = options.solver == inlane::Solver::Stagewise ||
                          (options.solver == inlane::Solver::Auto && options.vehicles.fleet());
  planner.respect_right_of_way = options.planning.right_of_way;
  planner.use_lane_relations = options.planning.lane_relations;
  planner.use_shared_plans = options.planning.shared_plans;
  planner.share_plans = options.vehicles.fleet() && options.planning.shared_plans;
  out.plan = options.driver == inlane::Driver::Planner;

  ControlledVehicleOptions& vehicle = out.vehicle;
  vehicle.id = labels.ego_id;
  vehicle.out_dir = options.out_dir;
  vehicle.reader.neighbour_radius_m = options.planning.neighbour_radius_m;
  vehicle.phase_one.knot_spacing_m = options.guide_line.knot_spacing_m;
  vehicle.phase_one.max_deviation_m = options.guide_line.max_deviation_m;
  vehicle.limits = limits;
  vehicle.depart_timeout_s = options.depart_timeout_s;
  // The line reaches a horizon at top speed plus a stop from there (envelope decel), so
  // a bend first seen at a rebuild is at least a braking distance away.
  const double v_top = limits.v_max_mps;
  vehicle.guide.lookahead_m =
      v_top * options.horizon_s + v_top * v_top / (2.0 * vehicle.envelope_decel_mps2) + 20.0;
  // A rebuild that continues the line waits until the ego can keep a_c,max on it.
  vehicle.guide.defer_limits = limits;
  vehicle.guide.defer_horizon_s = options.horizon_s;
  vehicle.guide.defer_dt_s = options.planning.dt_s;
  vehicle.lane_change.limits = limits;
  vehicle.lane_change.horizon_s = options.horizon_s;
  vehicle.lane_change.dt_s = options.planning.dt_s;
  vehicle.relations.predictor = planner.predictor;
  vehicle.relations.ego_max_speed_mps = limits.v_max_mps;
  vehicle.relations.horizon_s = options.horizon_s;
  return out;
}

std::unique_ptr<Controller> make_driver(const ControllerSettings& settings) {
  if (settings.plan) return std::make_unique<PlannerController>(settings.planner);
  return std::make_unique<SumoController>();
}

}  // namespace inlane::sim
