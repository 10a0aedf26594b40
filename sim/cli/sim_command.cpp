// `inlane sim`: one closed-loop SUMO run of a scenario's ego, with the planner or with
// SUMO's own driver, writing DIR/steps.csv and DIR/summary.json (sim/control/closed_loop.hpp,
// on the public API sim/inlane/controller.hpp).
#include <boost/program_options.hpp>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "sim/cli/commands.hpp"
#include "sim/control/closed_loop.hpp"
#include "sim/control/predictor.hpp"

namespace inlane::cli {
namespace po = boost::program_options;

namespace {

constexpr int kExitIncomplete = 1;
constexpr int kExitUsage = 2;
constexpr double kMaxPlanSteps = 20000.0;    // Phase II's own limit on the grid
constexpr double kMinKnotSpacing_m = 0.5;

const char* kUsage =
    "usage: inlane sim --config SCENARIO.sumocfg [--ego ego] [--controller planner|sumo]\n"
    "                  [--preset comfort|sport] [--solver ipopt|stagewise] [--horizon 8]\n"
    "                  [--end SECONDS] --out DIR\n"
    "                  [-- SUMO_ARGS...]\n\n"
    "Drives the ego of a SUMO scenario with the two-phase planner (or leaves it to SUMO's\n"
    "own car-following model) and writes DIR/steps.csv, DIR/summary.json, and\n"
    "DIR/guide_line.csv, knots.csv, plans.csv, path_time.csv for the report. Everything\n"
    "after -- goes to SUMO unchanged (e.g. --fcd-output f.xml --collision-output c.xml).\n"
    "Exit 0 when the run completed; 1 when it did not (the ego never departed or left\n"
    "early, SUMO refused an argument or failed, Ctrl-C: summary.json says why, steps.csv\n"
    "keeps the rows so far); 2 on bad options or input (nothing is written).\n\noptions";

bool finite_positive(double value) { return std::isfinite(value) && value > 0.0; }

// Ctrl-C (or a kill) ends the run after the current step with its summary written.
volatile std::sig_atomic_t g_stop_requested = 0;
extern "C" void request_stop(int) { g_stop_requested = 1; }

}  // namespace

int sim_command(int argc, char** argv) {
  // Everything after the first `--` belongs to SUMO.
  std::vector<std::string> own_args;
  sim::ClosedLoopOptions options;
  bool after_separator = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (!after_separator && arg == "--") {
      after_separator = true;
      continue;
    }
    (after_separator ? options.sumo.sumo_args : own_args).push_back(arg);
  }

  inlane::ControllerOptions& run = options.controller;
  std::string ego = "ego";
  std::string controller = "planner";
  std::string preset = "comfort";
  std::string solver = "ipopt";
  std::string prediction = "constant-speed";
  double end_s = -1.0;
  po::options_description desc(kUsage);
  desc.add_options()
      ("help", "this text")
      ("config", po::value<std::string>(&options.sumo.config_path), "the scenario's .sumocfg (required)")
      ("ego", po::value<std::string>(&ego)->default_value("ego"), "id of the vehicle to drive")
      ("controller", po::value<std::string>(&controller)->default_value("planner"),
       "planner (the two-phase planner commands the speed) or sumo (SUMO's own model)")
      ("preset", po::value<std::string>(&preset)->default_value("comfort"), "planner weights: comfort or sport")
      ("solver", po::value<std::string>(&solver)->default_value("ipopt"),
       "Phase II first rung: ipopt, or stagewise (the banded interior-point solver, Ipopt behind it)")
      ("horizon", po::value<double>(&run.horizon_s)->default_value(8.0, "8"), "planning horizon, s")
      ("end", po::value<double>(&end_s), "stop at this SUMO time, s (default: the config's end)")
      ("out", po::value<std::string>(&run.out_dir), "output folder (required; created)")
      ("prediction", po::value<std::string>(&prediction)->default_value("constant-speed"),
       "neighbour prediction: constant-speed or constant-acceleration (to standstill)")
      ("neighbour-radius", po::value<double>(&run.planning.neighbour_radius_m)->default_value(150.0, "150"),
       "radius of the SUMO context subscription for neighbours, m")
      ("depart-timeout", po::value<double>(&run.depart_timeout_s)->default_value(300.0, "300"),
       "SUMO seconds to wait for the ego to depart")
      ("plan-dt", po::value<double>(&run.planning.dt_s)->default_value(0.1, "0.1"), "Phase II time grid step, s")
      ("replan-iterations", po::value<int>(&run.planning.replan_iterations)->default_value(15),
       "Ipopt iterations a step's replan may take (0: no limit); then the plan is Ipopt's "
       "current iterate if it keeps every limit, else the previous plan replayed, else "
       "(softened) the least-violating of those and braking, else Ipopt solves on "
       "(reproducible, unlike --replan-budget)")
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
       "false: every neighbour in the radius, its footprint alone decides)")
      ("progress", po::value<bool>(&options.progress)->default_value(true),
       "progress line on stderr (only when stderr is a terminal)");

  po::variables_map vm;
  try {
    po::store(po::command_line_parser(own_args).options(desc).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "inlane sim: " << e.what() << " (see inlane sim --help)\n";
    return kExitUsage;
  }
  if (vm.count("help")) {
    std::cout << desc << '\n';
    return 0;
  }
  const auto usage_error = [](const std::string& message) {
    std::cerr << "inlane sim: " << message << '\n';
    return kExitUsage;
  };
  if (options.sumo.config_path.empty()) return usage_error("--config: a .sumocfg file is required");
  if (run.out_dir.empty()) return usage_error("--out: an output folder is required");
  if (ego.empty()) return usage_error("--ego: expected a vehicle id");
  if (controller != "planner" && controller != "sumo")
    return usage_error("--controller: expected planner or sumo, got '" + controller + "'");
  if (preset != "comfort" && preset != "sport")
    return usage_error("--preset: expected comfort or sport, got '" + preset + "'");
  if (solver != "ipopt" && solver != "stagewise")
    return usage_error("--solver: expected ipopt or stagewise, got '" + solver + "'");
  if (!finite_positive(run.horizon_s) || run.horizon_s > 60.0)
    return usage_error("--horizon: expected seconds in (0, 60], got " + std::to_string(run.horizon_s));
  if (vm.count("end") && !(std::isfinite(end_s) && end_s >= 0.0))
    return usage_error("--end: expected SUMO seconds >= 0, got " + std::to_string(end_s));
  if (!finite_positive(run.planning.neighbour_radius_m))
    return usage_error("--neighbour-radius: expected metres > 0");
  if (!finite_positive(run.depart_timeout_s)) return usage_error("--depart-timeout: expected seconds > 0");
  const double plan_dt_s = run.planning.dt_s;
  if (!finite_positive(plan_dt_s) || plan_dt_s > run.horizon_s / 2.0 || run.horizon_s / plan_dt_s > kMaxPlanSteps)
    return usage_error("--plan-dt: expected seconds > 0, at most half the horizon and at least 1/" +
                       std::to_string(static_cast<int>(kMaxPlanSteps)) + " of it");
  // Finer knots only slow Phase I down (0.01 m: 90 000 knots on uturn, no end in sight).
  if (!std::isfinite(run.guide_line.knot_spacing_m) || run.guide_line.knot_spacing_m < kMinKnotSpacing_m)
    return usage_error("--knot-spacing: expected metres >= 0.5");
  if (run.planning.replan_iterations < 0)
    return usage_error("--replan-iterations: expected a count >= 0 (0: no limit), got " +
                       std::to_string(run.planning.replan_iterations));
  if (!(std::isfinite(run.planning.replan_budget_ms) && run.planning.replan_budget_ms >= 0.0))
    return usage_error("--replan-budget: expected milliseconds >= 0 (0: no budget), got " +
                       std::to_string(run.planning.replan_budget_ms));
  if (!finite_positive(run.guide_line.max_deviation_m)) return usage_error("--max-deviation: expected metres > 0");
  try {
    run.planning.prediction = sim::parse_prediction_model(prediction) == sim::PredictionModel::ConstantSpeed
                                  ? inlane::Prediction::ConstantSpeed
                                  : inlane::Prediction::ConstantAcceleration;
    (void)sim::sumo_command_line(options.sumo);  // the config must be readable
  } catch (const std::invalid_argument& e) {
    return usage_error(e.what());
  }
  {
    std::error_code error;
    std::filesystem::create_directories(run.out_dir, error);
    if (!error && !std::filesystem::is_directory(run.out_dir, error))
      error = std::make_error_code(std::errc::not_a_directory);
    if (!error && access(run.out_dir.c_str(), W_OK) != 0) error = std::error_code(errno, std::generic_category());
    if (error) return usage_error("--out: cannot create or write the folder '" + run.out_dir + "': " + error.message());
  }

  options.end_s = end_s;
  run.vehicles.ids = {ego};
  run.driver = controller == "planner" ? inlane::Driver::Planner : inlane::Driver::Sumo;
  run.preset = preset == "comfort" ? inlane::Preset::Comfort : inlane::Preset::Sport;
  run.solver = solver == "stagewise" ? inlane::Solver::Stagewise : inlane::Solver::Ipopt;
  run.config_path = options.sumo.config_path;
  run.command_line = "inlane sim";
  for (int i = 1; i < argc; ++i) run.command_line += std::string(" ") + argv[i];
  // Whatever the checks above let through, the API checks too (one line naming the field).
  if (const std::string error = inlane::validate(run); !error.empty()) return usage_error(error);

  options.stop_requested = &g_stop_requested;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const inlane::RunSummary summary = sim::run_closed_loop(options);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!summary.complete) {
    std::cerr << "inlane sim: run incomplete: " << summary.reason << " (" << run.out_dir << "/summary.json)\n";
    return kExitIncomplete;
  }
  return 0;
}

}  // namespace inlane::cli
