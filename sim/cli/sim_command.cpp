// `inlane sim`: one closed-loop SUMO run of a scenario's ego, with the planner or with
// SUMO's own driver, writing DIR/steps.csv and DIR/summary.json (sim/control/closed_loop.hpp,
// on the public API sim/inlane/controller.hpp).
#include <boost/program_options.hpp>

#include <algorithm>
#include <csignal>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "sim/cli/commands.hpp"
#include "sim/cli/controller_cli.hpp"
#include "planner/solvers/fault_injection.hpp"
#include "sim/control/closed_loop.hpp"
#include "sim/io/number_text.hpp"
#ifdef LIBTRACI
#include "sim/gui/gui_view.hpp"
#else
#include "sim/cli/sibling.hpp"
#endif

namespace inlane::cli {
namespace po = boost::program_options;

namespace {

constexpr int kExitIncomplete = 1;
constexpr int kExitUsage = 2;

const char* kUsage =
    "usage: inlane sim --config SCENARIO.sumocfg [--ego ego] [--controller planner|sumo]\n"
    "                  [--preset comfort|sport] [--solver ipopt|stagewise] [--horizon 8]\n"
    "                  [--end SECONDS] [--gui [--screenshot PNG --screenshot-at T]] --out DIR\n"
    "                  [-- SUMO_ARGS...]\n\n"
    "Drives the ego of a SUMO scenario with the two-phase planner (or leaves it to SUMO's\n"
    "own car-following model) and writes DIR/steps.csv, DIR/summary.json, and\n"
    "DIR/guide_line.csv, knots.csv, plans.csv, path_time.csv for the report. Everything\n"
    "after -- goes to SUMO unchanged (e.g. --fcd-output f.xml --collision-output c.xml).\n"
    "--gui runs the same in sumo-gui (over TraCI; needs a display): controlled vehicles\n"
    "coloured by the rung that planned them (green optimal, orange a fallback, red braking),\n"
    "their planned path drawn, parameters inlane.ac, inlane.ac_lane, inlane.rung.\n"
    "Exit 0 when the run completed; 1 when it did not (the ego never departed or left\n"
    "early, SUMO refused an argument or failed, Ctrl-C: summary.json says why, steps.csv\n"
    "keeps the rows so far); 2 on bad options or input (nothing is written).\n\noptions";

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

  ControllerCli cli;
  double end_s = -1.0;
  po::options_description desc(kUsage);
  desc.add_options()
      ("help", "this text")
      ("config", po::value<std::string>(&options.sumo.config_path), "the scenario's .sumocfg (required)")
      ("end", po::value<double>(&end_s), "stop at this SUMO time, s (default: the config's end)")
      ("progress", po::value<bool>(&options.progress)->default_value(true),
       "progress line on stderr (only when stderr is a terminal)")
      ("gui", po::bool_switch(), "run in sumo-gui (the same physics as without it)")
      ("screenshot", po::value<std::string>(), "with --gui: save the view as this image (PNG)")
      ("screenshot-at", po::value<double>()->default_value(10.0), "with --gui: SUMO time of the screenshot, s");
  add_controller_options(desc, cli);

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
  const bool gui = vm["gui"].as<bool>();
#ifndef LIBTRACI
  if (gui) return run_sibling("inlane-gui", "sim --gui", argc, argv);
#endif
  const auto usage_error = [](const std::string& message) {
    std::cerr << "inlane sim: " << message << '\n';
    return kExitUsage;
  };
  if (options.sumo.config_path.empty()) return usage_error("--config: a .sumocfg file is required");
  if (cli.run.out_dir.empty()) return usage_error("--out: an output folder is required");
  if (vm.count("end") && !(std::isfinite(end_s) && end_s >= 0.0))
    return usage_error("--end: expected SUMO seconds >= 0, got " + sim::number_text(end_s));
  std::string command_line = "inlane sim";
  for (int i = 1; i < argc; ++i) command_line += std::string(" ") + argv[i];
  if (const std::string error = check_controller_options(cli, command_line); !error.empty()) return usage_error(error);
  try {
    (void)sim::sumo_command_line(options.sumo);  // the config must be readable
  } catch (const std::invalid_argument& e) {
    return usage_error(e.what());
  }
  if (const std::string error = check_out_folder(cli.run.out_dir); !error.empty()) return usage_error(error);
  if (!fault::spec_error().empty()) return usage_error(fault::spec_error());  // test-only INLANE_FAULT
  options.end_s = end_s;
  // One seed for the run: --seed is also SUMO's unless SUMO's own arguments give one.
  const auto& sumo_args = options.sumo.sumo_args;
  if (!vm["seed"].defaulted() && std::find(sumo_args.begin(), sumo_args.end(), "--seed") == sumo_args.end())
    options.sumo.sumo_args.insert(options.sumo.sumo_args.begin(), {"--seed", std::to_string(cli.seed)});
  options.controller = cli.run;
  options.controller.config_path = options.sumo.config_path;

  if (vm.count("screenshot") && !gui) return usage_error("--screenshot: needs --gui");
#ifdef LIBTRACI
  sim::GuiViewOptions view_options;
  if (vm.count("screenshot")) view_options.screenshot_path = vm["screenshot"].as<std::string>();
  view_options.screenshot_at_s = vm["screenshot-at"].as<double>();
  sim::GuiView view(view_options);
  options.sumo.binary = "sumo-gui";
  // Start at once, close at the end, no delay between steps.
  options.sumo.sumo_args.insert(options.sumo.sumo_args.begin(), {"--start", "--quit-on-end", "--delay", "0", "--window-size", "1280,800"});
  options.after_step = [&view](const inlane::Controller& controller, double t_s) { view.show(controller, t_s); };
#endif
  options.stop_requested = &g_stop_requested;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const inlane::RunSummary summary = sim::run_closed_loop(options);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!summary.complete) {
    // One line: SUMO's messages can span several (a route file's "In file ... At line ...").
    std::string reason = summary.reason;
    for (char& c : reason)
      if (c == '\n' || c == '\r') c = ' ';
    std::cerr << "inlane sim: run incomplete: " << reason << " (" << cli.run.out_dir << "/summary.json)\n";
    return kExitIncomplete;
  }
  return 0;
}

}  // namespace inlane::cli
