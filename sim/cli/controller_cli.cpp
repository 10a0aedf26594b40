#include "sim/cli/controller_cli.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "sim/control/predictor.hpp"
#include "sim/io/number_text.hpp"

namespace inlane::cli {
namespace po = boost::program_options;

namespace {

constexpr double kMaxPlanSteps = 20000.0;  // Phase II's own limit on the grid
constexpr double kMinKnotSpacing_m = 0.5;
constexpr double kMinDeviation_m = 1e-3;
constexpr double kMaxDeviation_m = 1e3;

bool finite_positive(double value) { return std::isfinite(value) && value > 0.0; }

std::vector<std::string> comma_list(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream list(text);
  while (std::getline(list, item, ',')) out.push_back(item);
  if (!text.empty() && text.back() == ',') out.push_back("");
  return out;
}

std::string check_vehicles(const ControllerCli& cli) {
  for (const std::string& id : comma_list(cli.ego))
    if (id.empty()) return "--ego: expected vehicle ids separated by commas, got '" + cli.ego + "'";
  for (const std::string& type : comma_list(cli.control_vtype))
    if (type.empty()) return "--control-vtype: expected vType ids separated by commas, got '" + cli.control_vtype + "'";
  const bool share_given = !std::isnan(cli.penetration);
  if (share_given && !(cli.penetration >= 0.0 && cli.penetration <= 1.0))
    return "--penetration: expected a share in [0, 1], got " + sim::number_text(cli.penetration);
  // --ego '' --penetration 0 (given): nobody controlled, the traffic alone (a study's baseline).
  const bool traffic_alone = share_given && cli.run.observe_traffic;
  if (comma_list(cli.ego).empty() && cli.control_vtype.empty() && !(cli.penetration > 0.0) && !traffic_alone)
    return "--ego: expected a vehicle id (or --control-vtype, or --penetration > 0 for a fleet)";
  return {};
}

std::string check_choices(const ControllerCli& cli) {
  if (cli.controller != "planner" && cli.controller != "sumo")
    return "--controller: expected planner or sumo, got '" + cli.controller + "'";
  if (cli.preset != "comfort" && cli.preset != "sport")
    return "--preset: expected comfort or sport, got '" + cli.preset + "'";
  if (cli.solver != "auto" && cli.solver != "ipopt" && cli.solver != "stagewise")
    return "--solver: expected auto, ipopt or stagewise, got '" + cli.solver + "'";
  return {};
}

std::string check_numbers(const inlane::ControllerOptions& run) {
  if (!finite_positive(run.horizon_s) || run.horizon_s > 60.0)
    return "--horizon: expected seconds in (0, 60], got " + sim::number_text(run.horizon_s);
  if (!finite_positive(run.planning.neighbour_radius_m)) return "--neighbour-radius: expected metres > 0";
  if (!finite_positive(run.depart_timeout_s)) return "--depart-timeout: expected seconds > 0";
  const double dt = run.planning.dt_s;
  if (!finite_positive(dt) || dt > run.horizon_s / 2.0 || run.horizon_s / dt > kMaxPlanSteps)
    return "--plan-dt: expected seconds > 0, at most half the horizon and at least 1/" +
           std::to_string(static_cast<int>(kMaxPlanSteps)) + " of it";
  // Finer knots only slow Phase I down (0.01 m: 90 000 knots on uturn, no end in sight).
  if (!std::isfinite(run.guide_line.knot_spacing_m) || run.guide_line.knot_spacing_m < kMinKnotSpacing_m)
    return "--knot-spacing: expected metres >= 0.5";
  if (run.threads < 0 || run.threads > 256)
    return "--threads: expected a count in [0, 256] (0: one per core), got " + std::to_string(run.threads);
  if (run.planning.replan_iterations < 0)
    return "--replan-iterations: expected a count >= 0 (0: no limit), got " +
           std::to_string(run.planning.replan_iterations);
  if (!(std::isfinite(run.planning.replan_budget_ms) && run.planning.replan_budget_ms >= 0.0))
    return "--replan-budget: expected milliseconds >= 0 (0: no budget), got " +
           sim::number_text(run.planning.replan_budget_ms);
  // Phase I's discs: below a millimetre the smoother fails on every rung (1e-300: the run
  // ended in "kkt ordering: half-bandwidth 136 exceeds 64"), above a kilometre they mean nothing.
  const double deviation = run.guide_line.max_deviation_m;
  if (!(deviation >= kMinDeviation_m && deviation <= kMaxDeviation_m))
    return "--max-deviation: expected metres in [" + sim::number_text(kMinDeviation_m) + ", " +
           sim::number_text(kMaxDeviation_m) + "], got " + sim::number_text(deviation);
  return {};
}

}  // namespace

void add_controller_options(po::options_description& desc, ControllerCli& cli) {
  inlane::ControllerOptions& run = cli.run;
  desc.add_options()
      ("ego", po::value<std::string>(&cli.ego)->default_value("ego"),
       "id of the vehicle to drive, or several, comma-separated (a fleet)")
      ("control-vtype", po::value<std::string>(&cli.control_vtype),
       "also drive every vehicle of these vTypes (comma-separated) from the step it departs (a fleet)")
      ("penetration", po::value<double>(&cli.penetration)->default_value(ControllerCli::kPenetrationNotGiven, "0"),
       "also drive this share (0-1) of the departing vehicles, drawn from --seed and each id (a fleet); "
       "--ego '' --penetration 0: none, the traffic alone (with --traffic)")
      ("traffic", po::value<bool>(&run.observe_traffic)->default_value(true),
       "fleets: every vehicle's comfort metrics (DIR/traffic.csv), SUMO's tripinfo.xml with "
       "emissions, and the traffic level in DIR/summary.json (false: the controlled vehicles only)")
      ("seed", po::value<unsigned>(&cli.seed)->default_value(42),
       "seed of the --penetration draw; inlane sim also gives it to SUMO unless SUMO's "
       "arguments after -- set --seed")
      ("controller", po::value<std::string>(&cli.controller)->default_value("planner"),
       "planner (the two-phase planner commands the speed) or sumo (SUMO's own model)")
      ("preset", po::value<std::string>(&cli.preset)->default_value("comfort"), "planner weights: comfort or sport")
      ("solver", po::value<std::string>(&cli.solver)->default_value("auto"),
       "Phase II first rung: ipopt, or stagewise (the banded interior-point solver, Ipopt behind it); "
       "auto: ipopt for one vehicle, stagewise for a fleet (thread-safe)")
      ("threads", po::value<int>(&run.threads)->default_value(0),
       "a fleet's plans of a step in this many threads (0: one per core); the results are the same for any")
      ("shared-plans", po::value<bool>(&run.planning.shared_plans)->default_value(true),
       "a fleet: predict a controlled neighbour by its own last plan (false: at constant speed like any other)")
      ("horizon", po::value<double>(&run.horizon_s)->default_value(8.0, "8"), "planning horizon, s")
      ("out", po::value<std::string>(&run.out_dir), "output folder (required; created)")
      ("prediction", po::value<std::string>(&cli.prediction)->default_value("constant-speed"),
       "neighbour prediction: constant-speed or constant-acceleration (to standstill)")
      ("neighbour-radius", po::value<double>(&run.planning.neighbour_radius_m)->default_value(150.0, "150"),
       "radius of the SUMO context subscription for neighbours, m")
      ("depart-timeout", po::value<double>(&run.depart_timeout_s)->default_value(300.0, "300"),
       "SUMO seconds to wait for the ego to depart")
      ("plan-dt", po::value<double>(&run.planning.dt_s)->default_value(0.1, "0.1"), "Phase II time grid step, s")
      ("replan-iterations", po::value<int>(&run.planning.replan_iterations)->default_value(15),
       "Ipopt iterations a step's replan may take (0: no limit); then the plan is Ipopt's "
       "current iterate if it keeps every limit, else the previous plan replayed, else "
       "(softened) the least-violating of those and braking, else Ipopt solves on; "
       "the stagewise solver gets 4 of its iterations per Ipopt iteration, SLSQP one "
       "evaluation (reproducible, unlike --replan-budget)")
      ("replan-budget", po::value<double>(&run.planning.replan_budget_ms)->default_value(0.0, "0"),
       "wall-clock budget of a step's planning, ms (0: none), with the same fallbacks")
      ("knot-spacing", po::value<double>(&run.guide_line.knot_spacing_m)->default_value(8.0, "8"),
       "Phase I knot spacing along the lanes, m")
      ("max-deviation", po::value<double>(&run.guide_line.max_deviation_m)->default_value(0.1, "0.1"),
       "Phase I: how far a knot may move, m")
      ("right-of-way", po::value<bool>(&run.planning.right_of_way)->default_value(true),
       "give way by SUMO's link priorities at the next junction (false: the path-time "
       "graph's dynamics alone decide crossings)")
      ("lane-relations", po::value<bool>(&run.planning.lane_relations)->default_value(true),
       "predict only neighbours whose lanes meet the ego's (follow, merge, crossing, cut-in; "
       "false: every neighbour in the radius, its footprint alone decides)");
}

std::string check_controller_options(ControllerCli& cli, const std::string& command_line) {
  inlane::ControllerOptions& run = cli.run;
  if (std::string error = check_choices(cli); !error.empty()) return error;
  if (std::string error = check_numbers(run); !error.empty()) return error;
  try {
    run.planning.prediction = sim::parse_prediction_model(cli.prediction) == sim::PredictionModel::ConstantSpeed
                                  ? inlane::Prediction::ConstantSpeed
                                  : inlane::Prediction::ConstantAcceleration;
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  if (std::string error = check_vehicles(cli); !error.empty()) return error;
  // --ego '' lists none (a fleet of vTypes or a share alone).
  run.vehicles.ids = comma_list(cli.ego);
  run.vehicles.vtypes = comma_list(cli.control_vtype);
  run.vehicles.penetration = std::isnan(cli.penetration) ? 0.0 : cli.penetration;
  run.vehicles.seed = cli.seed;
  run.driver = cli.controller == "planner" ? inlane::Driver::Planner : inlane::Driver::Sumo;
  run.preset = cli.preset == "comfort" ? inlane::Preset::Comfort : inlane::Preset::Sport;
  run.solver = cli.solver == "stagewise" ? inlane::Solver::Stagewise
               : cli.solver == "ipopt"   ? inlane::Solver::Ipopt
                                         : inlane::Solver::Auto;
  run.command_line = command_line;
  // Whatever the checks above let through, the API checks too (one line naming the field).
  if (std::string error = inlane::validate(run); !error.empty()) return error;
  return {};
}

std::string check_out_folder(const std::string& dir) {
  if (dir.empty()) return "--out: an output folder is required";
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (!error && !std::filesystem::is_directory(dir, error)) error = std::make_error_code(std::errc::not_a_directory);
  if (!error && access(dir.c_str(), W_OK) != 0) error = std::error_code(errno, std::generic_category());
  if (error) return "--out: cannot create or write the folder '" + dir + "': " + error.message();
  return {};
}

}  // namespace inlane::cli
