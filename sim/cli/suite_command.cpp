// `inlane suite`: every scenario with every planner preset and the SUMO baseline.
#include <boost/program_options.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "sim/io/atomic_file.hpp"
#include "sim/cli/commands.hpp"
#include "sim/cli/option_lists.hpp"
#include "sim/io/number_text.hpp"
#include "sim/suite/penetration_study.hpp"
#include "sim/suite/suite.hpp"
#include "sim/suite/suite_report.hpp"

namespace inlane::cli {
namespace {

namespace fs = std::filesystem;
namespace po = boost::program_options;

}  // namespace

int suite_command(int argc, char** argv) {
  std::string scenarios, presets = "comfort,sport", out, routes_dir = std::string(INLANE_SOURCE_DIR) + "/routes";
  std::string planner_options, penetrations;
  sim::SuiteOptions options;
  options.jobs = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  po::options_description desc(
      "usage: inlane suite [options] --out DIR\n\n"
      "Runs every scenario (routes/<name>.sumocfg) with the planner, once per preset, and\n"
      "with SUMO's own driver, each as its own `inlane sim` process; writes DIR/<scenario>/\n"
      "<controller>[-<preset>]/ per run, DIR/summary.csv, DIR/report.md and DIR/plots/.\n"
      "Exit 0 when every run completed, 3 when some failed (they are in the report).\n\noptions");
  desc.add_options()
      ("help", "this text")
      ("scenarios", po::value(&scenarios), "comma-separated scenario names (default: every .sumocfg in --routes-dir)")
      ("presets", po::value(&presets)->default_value(presets), "planner presets, comma-separated: comfort,sport")
      ("end", po::value(&options.end_s)->default_value(0.0), "simulated seconds per run (0: the scenario's own end)")
      ("out", po::value(&out), "output folder (required)")
      ("routes-dir", po::value(&routes_dir)->default_value(routes_dir), "where the scenarios' .sumocfg files are")
      ("seed", po::value(&options.seed)->default_value(options.seed), "SUMO --seed for every run")
      ("jobs", po::value(&options.jobs)->default_value(options.jobs),
       "runs at once (default: the number of cores); they share the cores, so use --jobs 1 "
       "for timing studies (report.md says how many ran at once)")
      ("run-timeout", po::value(&options.run_timeout_s)->default_value(options.run_timeout_s), "wall seconds after which a run is killed")
      ("planner-options", po::value(&planner_options),
       "extra `inlane sim` options for every planner run, space-separated, e.g. "
       "--planner-options=\"--replan-budget 20 --replan-iterations 0\" (not checked here: "
       "a bad one fails every planner run, its sim.log says why)")
      ("penetration", po::value(&penetrations),
       "the penetration study instead: shares of planner-driven vehicles, comma-separated "
       "(e.g. 0,0.1,0.25,0.5,1), each scenario once per share with the first preset; writes "
       "DIR/<scenario>/p-<P>/, DIR/penetration.csv, DIR/report.md, DIR/plots/<scenario>_penetration.png")
      ("resume", "keep the runs whose summary.json is already complete (a long study continued)")
      ("no-plots", "skip tools/report.py (tools/penetration_report.py for a study)");
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, desc), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "inlane suite: " << e.what() << " (see inlane suite --help)\n";
    return 2;
  }
  if (vm.count("help")) {
    std::cout << desc << '\n';
    return 0;
  }
  if (out.empty()) {
    std::cerr << "inlane suite: --out is required (see --help)\n";
    return 2;
  }
  if (options.seed < 0) {
    std::cerr << "inlane suite: --seed: expected a whole number >= 0, got " << options.seed << '\n';
    return 2;
  }
  if (options.jobs < 1) {
    std::cerr << "inlane suite: --jobs: expected a number of runs at once >= 1, got " << options.jobs << '\n';
    return 2;
  }
  for (const std::string& share : split_list(penetrations)) {
    std::size_t used = 0;
    double value = -1.0;
    try {
      value = std::stod(share, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != share.size() || !(value >= 0.0 && value <= 1.0)) {
      std::cerr << "inlane suite: --penetration: expected shares in [0, 1] separated by commas, got '" << share << "'\n";
      return 2;
    }
    options.penetrations.push_back(value);
  }
  options.resume = vm.count("resume") > 0;
  options.scenarios = split_list(scenarios);
  options.presets = split_list(presets);
  {
    std::istringstream words(planner_options);
    for (std::string word; words >> word;) options.planner_args.push_back(word);
  }
  options.out_dir = fs::absolute(out);
  options.routes_dir = fs::absolute(routes_dir);
  options.inlane_exe = fs::read_symlink("/proc/self/exe");
  const bool study = !options.penetrations.empty();
  const fs::path script = fs::path(INLANE_SOURCE_DIR) / "tools" / (study ? "penetration_report.py" : "report.py");
  if (!vm.count("no-plots") && fs::exists(script)) options.report_script = script;
  try {
    sim::validate_suite_options(options);
  } catch (const std::invalid_argument& e) {
    std::cerr << "inlane suite: " << e.what() << '\n';
    return 2;
  }
  std::error_code out_error;
  fs::create_directories(options.out_dir, out_error);
  if (out_error) {
    std::cerr << "inlane suite: --out: cannot create the folder '" << options.out_dir.string() << "': " << out_error.message() << '\n';
    return 2;
  }

  std::vector<sim::SuiteRun> runs;
  try {
    runs = sim::run_suite(options);
  } catch (const std::invalid_argument& e) {  // what only the folders show (no scenario in --routes-dir)
    std::cerr << "inlane suite: " << e.what() << '\n';
    return 2;
  }
  std::string command = "inlane";
  for (int i = 0; i < argc; ++i) command += std::string(" ") + argv[i];
  auto context = sim::describe_environment(INLANE_SOURCE_DIR, command);
  context.jobs = runs.empty() ? options.jobs : runs.front().jobs;
  int failed = 0;
  if (study) {
    std::vector<sim::PenetrationRow> rows;
    for (const auto& run : runs) rows.push_back(sim::read_penetration_row(run, options.out_dir));
    for (const auto& row : rows) failed += row.complete ? 0 : 1;
    sim::write_file_atomically(options.out_dir / "penetration.csv", sim::penetration_csv(rows));
    sim::write_file_atomically(options.out_dir / "report.md", sim::penetration_markdown(rows, context));
  } else {
    std::vector<sim::SuiteRow> rows;
    for (const auto& run : runs) rows.push_back(sim::read_suite_row(run, options.out_dir));
    for (const auto& row : rows) failed += row.complete ? 0 : 1;
    sim::write_file_atomically(options.out_dir / "summary.csv", sim::summary_csv(rows));
    sim::write_file_atomically(options.out_dir / "report.md", sim::report_markdown(rows, context));
  }

  if (!options.report_script.empty())
    for (const auto& log : sim::draw_report_plots(options, runs))
      std::cerr << "inlane suite: plotting failed, see " << log.string() << '\n';

  std::cerr << "inlane suite: " << runs.size() - failed << " of " << runs.size() << " runs complete; report: "
            << (options.out_dir / "report.md").string() << '\n';
  return failed == 0 ? 0 : 3;
}

}  // namespace inlane::cli
