// `inlane sim`: one closed-loop SUMO run of a scenario's ego, with the planner or with
// SUMO's own driver, writing DIR/steps.csv and DIR/summary.json (sim/control/closed_loop.hpp).
#include <boost/program_options.hpp>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "planner/speed/speed_presets.hpp"
#include "sim/cli/commands.hpp"
#include "sim/control/closed_loop.hpp"
#include "sim/control/planner_controller.hpp"
#include "sim/io/number_text.hpp"

namespace inlane::cli {
namespace po = boost::program_options;

namespace {

constexpr int kExitIncomplete = 1;
constexpr int kExitUsage = 2;
constexpr double kMaxPlanSteps = 20000.0;    // Phase II's own limit on the grid
constexpr double kMinKnotSpacing_m = 0.5;
// Phase I's discs: below a millimetre the smoother fails on every rung (1e-300: the run
// ended in "kkt ordering: half-bandwidth 136 exceeds 64"), above a kilometre they mean nothing.
constexpr double kMinDeviation_m = 1e-3;
constexpr double kMaxDeviation_m = 1e3;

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

  std::string controller = "planner";
  std::string preset = "comfort";
  std::string solver = "ipopt";
  std::string prediction = "constant-speed";
  double end_s = -1.0;
  double plan_dt_s = 0.1;
  double replan_budget_ms = 0.0;
  int replan_budget_iterations = 15;
  bool right_of_way = true;
  bool lane_relations = true;
  po::options_description desc(kUsage);
  desc.add_options()
      ("help", "this text")
      ("config", po::value<std::string>(&options.sumo.config_path), "the scenario's .sumocfg (required)")
      ("ego", po::value<std::string>(&options.ego_id)->default_value("ego"), "id of the vehicle to drive")
      ("controller", po::value<std::string>(&controller)->default_value("planner"),
       "planner (the two-phase planner commands the speed) or sumo (SUMO's own model)")
      ("preset", po::value<std::string>(&preset)->default_value("comfort"), "planner weights: comfort or sport")
      ("solver", po::value<std::string>(&solver)->default_value("ipopt"),
       "Phase II first rung: ipopt, or stagewise (the banded interior-point solver, Ipopt behind it)")
      ("horizon", po::value<double>(&options.horizon_s)->default_value(8.0, "8"), "planning horizon, s")
      ("end", po::value<double>(&end_s), "stop at this SUMO time, s (default: the config's end)")
      ("out", po::value<std::string>(&options.out_dir), "output folder (required; created)")
      ("prediction", po::value<std::string>(&prediction)->default_value("constant-speed"),
       "neighbour prediction: constant-speed or constant-acceleration (to standstill)")
      ("neighbour-radius", po::value<double>(&options.reader.neighbour_radius_m)->default_value(150.0, "150"),
       "radius of the SUMO context subscription for neighbours, m")
      ("depart-timeout", po::value<double>(&options.depart_timeout_s)->default_value(300.0, "300"),
       "SUMO seconds to wait for the ego to depart")
      ("plan-dt", po::value<double>(&plan_dt_s)->default_value(0.1, "0.1"), "Phase II time grid step, s")
      ("replan-iterations", po::value<int>(&replan_budget_iterations)->default_value(15),
       "Ipopt iterations a step's replan may take (0: no limit); then the plan is Ipopt's "
       "current iterate if it keeps every limit, else the previous plan replayed, else "
       "(softened) the least-violating of those and braking, else Ipopt solves on "
       "(reproducible, unlike --replan-budget)")
      ("replan-budget", po::value<double>(&replan_budget_ms)->default_value(0.0, "0"),
       "wall-clock budget of a step's planning, ms (0: none), with the same fallbacks")
      ("knot-spacing", po::value<double>(&options.phase_one.knot_spacing_m)->default_value(8.0, "8"),
       "Phase I knot spacing along the lanes, m")
      ("max-deviation", po::value<double>(&options.phase_one.max_deviation_m)->default_value(0.1, "0.1"),
       "Phase I: how far a knot may move, m")
      ("right-of-way", po::value<bool>(&right_of_way)->default_value(true),
       "give way by SUMO's link priorities at the next junction (false: the path-time "
       "graph's dynamics alone decide crossings)")
      ("lane-relations", po::value<bool>(&lane_relations)->default_value(true),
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
  if (options.out_dir.empty()) return usage_error("--out: an output folder is required");
  if (options.ego_id.empty()) return usage_error("--ego: expected a vehicle id");
  if (controller != "planner" && controller != "sumo")
    return usage_error("--controller: expected planner or sumo, got '" + controller + "'");
  const auto parsed_preset = parse_speed_preset(preset);
  if (!parsed_preset) return usage_error("--preset: expected comfort or sport, got '" + preset + "'");
  if (solver != "ipopt" && solver != "stagewise")
    return usage_error("--solver: expected ipopt or stagewise, got '" + solver + "'");
  if (!finite_positive(options.horizon_s) || options.horizon_s > 60.0)
    return usage_error("--horizon: expected seconds in (0, 60], got " + sim::number_text(options.horizon_s));
  if (vm.count("end") && !(std::isfinite(end_s) && end_s >= 0.0))
    return usage_error("--end: expected SUMO seconds >= 0, got " + sim::number_text(end_s));
  if (!finite_positive(options.reader.neighbour_radius_m))
    return usage_error("--neighbour-radius: expected metres > 0");
  if (!finite_positive(options.depart_timeout_s)) return usage_error("--depart-timeout: expected seconds > 0");
  if (!finite_positive(plan_dt_s) || plan_dt_s > options.horizon_s / 2.0 ||
      options.horizon_s / plan_dt_s > kMaxPlanSteps)
    return usage_error("--plan-dt: expected seconds > 0, at most half the horizon and at least 1/" +
                       std::to_string(static_cast<int>(kMaxPlanSteps)) + " of it");
  // Finer knots only slow Phase I down (0.01 m: 90 000 knots on uturn, no end in sight).
  if (!std::isfinite(options.phase_one.knot_spacing_m) || options.phase_one.knot_spacing_m < kMinKnotSpacing_m)
    return usage_error("--knot-spacing: expected metres >= 0.5");
  if (replan_budget_iterations < 0)
    return usage_error("--replan-iterations: expected a count >= 0 (0: no limit), got " +
                       std::to_string(replan_budget_iterations));
  if (!(std::isfinite(replan_budget_ms) && replan_budget_ms >= 0.0))
    return usage_error("--replan-budget: expected milliseconds >= 0 (0: no budget), got " +
                       sim::number_text(replan_budget_ms));
  if (!(options.phase_one.max_deviation_m >= kMinDeviation_m && options.phase_one.max_deviation_m <= kMaxDeviation_m))
    return usage_error("--max-deviation: expected metres in [" + sim::number_text(kMinDeviation_m) + ", " +
                       sim::number_text(kMaxDeviation_m) + "], got " + sim::number_text(options.phase_one.max_deviation_m));
  sim::PlannerControllerOptions planner_options;
  try {
    planner_options.predictor.model = sim::parse_prediction_model(prediction);
    (void)sim::sumo_command_line(options.sumo);  // the config must be readable
  } catch (const std::invalid_argument& e) {
    return usage_error(e.what());
  }
  {
    std::error_code error;
    std::filesystem::create_directories(options.out_dir, error);
    if (!error && !std::filesystem::is_directory(options.out_dir, error))
      error = std::make_error_code(std::errc::not_a_directory);
    if (!error && access(options.out_dir.c_str(), W_OK) != 0) error = std::error_code(errno, std::generic_category());
    if (error) return usage_error("--out: cannot create or write the folder '" + options.out_dir + "': " + error.message());
  }

  options.end_s = end_s;
  options.command_line = "inlane sim";
  for (int i = 1; i < argc; ++i) options.command_line += std::string(" ") + argv[i];
  options.controller_name = controller;
  options.preset_name = preset;
  planner_options.preset = *parsed_preset;
  planner_options.horizon_s = options.horizon_s;
  planner_options.dt_s = plan_dt_s;
  planner_options.replan_budget_ms = replan_budget_ms;
  planner_options.replan_budget_iterations = replan_budget_iterations;
  planner_options.use_stagewise = solver == "stagewise";
  planner_options.respect_right_of_way = right_of_way;
  planner_options.use_lane_relations = lane_relations;
  planner_options.limits = options.limits;
  planner_options.predictor.horizon_s = options.horizon_s;
  options.predictor = planner_options.predictor;

  std::unique_ptr<sim::Controller> driver;
  if (controller == "planner")
    driver = std::make_unique<sim::PlannerController>(planner_options);
  else
    driver = std::make_unique<sim::SumoController>();

  options.stop_requested = &g_stop_requested;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const sim::RunSummary summary = sim::run_closed_loop(options, *driver);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!summary.complete) {
    // One line: SUMO's messages can span several (a route file's "In file ... At line ...").
    std::string reason = summary.reason;
    for (char& c : reason)
      if (c == '\n' || c == '\r') c = ' ';
    std::cerr << "inlane sim: run incomplete: " << reason << " (" << options.out_dir << "/summary.json)\n";
    return kExitIncomplete;
  }
  return 0;
}

}  // namespace inlane::cli
