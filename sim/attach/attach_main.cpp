// `inlane attach` (the inlane-attach executable, built against libtraci; `inlane attach`
// runs it): drive vehicles of a SUMO that another program runs and steps.
#include <boost/program_options.hpp>

#include <cmath>
#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "sim/attach/attach_loop.hpp"
#include "sim/cli/controller_cli.hpp"

namespace {

namespace po = boost::program_options;

constexpr int kExitIncomplete = 1;
constexpr int kExitUsage = 2;

const char* kUsage =
    "usage: inlane attach --port P [--host localhost] [--client-order 2] [--ego ego]\n"
    "                     [--controller planner|sumo] [--preset comfort|sport]\n"
    "                     [--end SECONDS] --out DIR\n\n"
    "Connects to a running SUMO as one more TraCI client (SUMO started with\n"
    "--num-clients N --remote-port P; every client sets its order), drives the ego with the\n"
    "two-phase planner after every step while the other client(s) step the simulation,\n"
    "and writes DIR/steps.csv, summary.json, ... as `inlane sim` does. It leaves when the\n"
    "ego is done or at --end (SUMO goes on with the others), or when SUMO ends.\n"
    "Exit 0 when the run completed; 1 when it did not (no SUMO at the port, the ego never\n"
    "departed or left early: summary.json says why); 2 on bad options.\n\noptions";

// Ctrl-C (or a kill) leaves after the current step with the files written.
volatile std::sig_atomic_t g_stop_requested = 0;
extern "C" void request_stop(int) { g_stop_requested = 1; }

int usage_error(const std::string& message) {
  std::cerr << "inlane attach: " << message << '\n';
  return kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  // A connection SUMO refused or closed must come back as an error, not kill us.
  std::signal(SIGPIPE, SIG_IGN);
  inlane::sim::AttachOptions options;
  inlane::cli::ControllerCli cli;
  po::options_description desc(kUsage);
  desc.add_options()
      ("help", "this text")
      ("port", po::value<int>(&options.port), "SUMO's --remote-port (required)")
      ("host", po::value<std::string>(&options.host)->default_value("localhost"), "where SUMO runs")
      ("client-order", po::value<int>(&options.client_order)->default_value(2),
       "this client's place in SUMO's order of clients (Simulation::setOrder; distinct per client)")
      ("connect-retries", po::value<int>(&options.connect_retries)->default_value(60),
       "seconds to keep trying to connect while SUMO starts")
      ("end", po::value<double>(&options.end_s), "leave at this SUMO time, s (default: when the ego is done)");
  inlane::cli::add_controller_options(desc, cli);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(desc).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    return usage_error(std::string(e.what()) + " (see inlane attach --help)");
  }
  if (vm.count("help")) {
    std::cout << desc << '\n';
    return 0;
  }
  // Over TraCI every vehicle's read is a round trip, and the SUMO we attach to writes no
  // tripinfo for us: the traffic level is inlane sim's unless asked for.
  if (vm["traffic"].defaulted()) cli.run.observe_traffic = false;
  if (!vm.count("port") || options.port <= 0 || options.port > 65535)
    return usage_error("--port: expected SUMO's --remote-port, 1 to 65535");
  if (vm.count("end") && !(std::isfinite(options.end_s) && options.end_s >= 0.0))
    return usage_error("--end: expected SUMO seconds >= 0, got " + std::to_string(options.end_s));
  if (options.connect_retries < 0) return usage_error("--connect-retries: expected a count >= 0");
  if (cli.run.out_dir.empty()) return usage_error("--out: an output folder is required");
  std::string command_line = "inlane attach";
  for (int i = 1; i < argc; ++i) command_line += std::string(" ") + argv[i];
  if (const std::string error = inlane::cli::check_controller_options(cli, command_line); !error.empty())
    return usage_error(error);
  if (const std::string error = inlane::cli::check_out_folder(cli.run.out_dir); !error.empty())
    return usage_error(error);
  options.controller = cli.run;
  options.controller.config_path = "attached to " + options.host + ":" + std::to_string(options.port);

  options.stop_requested = &g_stop_requested;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const inlane::RunSummary summary = inlane::sim::run_attached(options);
  if (!summary.complete) {
    std::cerr << "inlane attach: run incomplete: " << summary.reason << " (" << cli.run.out_dir << "/summary.json)\n";
    return kExitIncomplete;
  }
  return 0;
}
