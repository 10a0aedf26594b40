// `inlane sweep`: scenarios x controllers x presets x seeds, on this machine or on Slurm.
#include <boost/program_options.hpp>

#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "sim/cli/commands.hpp"
#include "sim/cli/option_lists.hpp"
#include "sim/sweep/runs_csv.hpp"
#include "sim/sweep/seed_list.hpp"
#include "sim/sweep/sweep_collect.hpp"
#include "sim/sweep/sweep_driver.hpp"

namespace inlane::cli {
namespace {

namespace fs = std::filesystem;
namespace po = boost::program_options;

constexpr const char* kUsage =
    "usage: inlane sweep --scenarios A,B --seeds 1-20 --out DIR [options]\n"
    "       inlane sweep --out DIR [--rerun-failed]   (again: runs what DIR/runs.csv has left)\n"
    "       inlane sweep --status DIR | --collect DIR\n\n"
    "Expands scenarios x controllers x presets x seeds into `inlane sim` runs (SUMO --seed n),\n"
    "writes their plan to DIR/runs.csv (one row per run: its folder runs/<scenario>/\n"
    "<controller>[-<preset>]/seed-<n> and its command line) and runs them: here, --jobs at once\n"
    "(--engine local), or as a Slurm job array (--engine slurm: DIR/sweep.sbatch, submitted with\n"
    "sbatch, and a job after it that collects). Collecting writes DIR/summary.csv (one row per\n"
    "run), DIR/report.md (mean, sd, min/max and 95 % CI over seeds per scenario x controller x\n"
    "preset) and box plots in DIR/plots/. Runs that completed are never run again; failed ones\n"
    "only with --rerun-failed. Exit: 0 every run complete (slurm: submitted); 2 bad options,\n"
    "no sbatch; 3 some runs failed; --status: 3 some failed, 4 some not finished yet.\n\noptions";

struct CliValues {
  std::string scenarios, presets = "comfort,sport", controllers = "planner,sumo", seeds, out, engine = "local";
  std::string planner_options, status_dir, collect_dir, task_dir;
  std::string routes_dir = std::string(INLANE_SOURCE_DIR) + "/routes";
  int task_id = -1;
};

po::options_description describe(CliValues& v, sim::SweepRequest& request, sim::SweepSettings& settings) {
  po::options_description plan("plan");
  plan.add_options()
      ("help", "this text")
      ("scenarios", po::value(&v.scenarios), "comma-separated scenario names (routes/<name>.sumocfg)")
      ("seeds", po::value(&v.seeds), "SUMO seeds: ranges and lists, e.g. 1-20 or 1-5,9")
      ("controllers", po::value(&v.controllers)->default_value(v.controllers), "planner, sumo or both")
      ("presets", po::value(&v.presets)->default_value(v.presets), "planner presets: comfort, sport or both")
      ("end", po::value(&request.end_s)->default_value(0.0), "simulated seconds per run (0: the scenario's own end)")
      ("planner-options", po::value(&v.planner_options),
       "extra `inlane sim` options of every planner run, space-separated, e.g. "
       "--planner-options=\"--replan-iterations 7\"")
      ("routes-dir", po::value(&v.routes_dir)->default_value(v.routes_dir), "where the scenarios' .sumocfg files are")
      ("out", po::value(&v.out), "the sweep's folder");
  po::options_description run("running");
  run.add_options()
      ("engine", po::value(&v.engine)->default_value(v.engine), "local (this machine) or slurm (a job array)")
      ("jobs", po::value(&settings.local.jobs)->default_value(settings.local.jobs), "local: runs at once")
      ("run-timeout", po::value(&settings.local.run_timeout_s)->default_value(settings.local.run_timeout_s),
       "wall seconds after which a run is killed (and counted failed)")
      ("rerun-failed", "run only the runs that failed or timed out, again")
      ("status", po::value(&v.status_dir), "print how many runs of DIR are complete, failed, pending")
      ("collect", po::value(&v.collect_dir), "write DIR's summary.csv, report.md and plots from what finished")
      ("no-plots", "skip tools/sweep_plots.py");
  po::options_description slurm("slurm engine");
  slurm.add_options()
      ("partition", po::value(&settings.slurm.partition), "sbatch --partition")
      ("time", po::value(&settings.slurm.time), "sbatch --time per array task (e.g. 0:30:00)")
      ("cpus-per-task", po::value(&settings.slurm.cpus_per_task)->default_value(1), "sbatch --cpus-per-task")
      ("mem", po::value(&settings.slurm.mem), "sbatch --mem (e.g. 2G)")
      ("account", po::value(&settings.slurm.account), "sbatch --account")
      ("chunk", po::value(&settings.slurm.chunk)->default_value(1), "runs per array task, one after another")
      ("max-running", po::value(&settings.slurm.max_running)->default_value(0),
       "at most this many array tasks at once (--array=...%N; 0: no limit)")
      ("no-submit", "write DIR/sweep.sbatch and DIR/collect.sbatch, submit nothing")
      ("run-task", po::value(&v.task_dir), "(what an array task runs) the runs of task --task-id of DIR")
      ("task-id", po::value(&v.task_id), "(with --run-task) $SLURM_ARRAY_TASK_ID");
  po::options_description all(kUsage);
  all.add(plan).add(run).add(slurm);
  return all;
}

int usage_error(const std::string& message) {
  std::cerr << "inlane sweep: " << message << " (see inlane sweep --help)\n";
  return 2;
}

fs::path plot_script(const po::variables_map& vm) {
  const fs::path script = fs::path(INLANE_SOURCE_DIR) / "tools" / "sweep_plots.py";
  return vm.count("no-plots") || !fs::exists(script) ? fs::path() : script;
}

// The sweep's runs: a new plan from the options (written to runs.csv), or DIR/runs.csv's.
std::vector<sim::SweepRun> plan_or_resume(const CliValues& v, sim::SweepRequest& request) {
  request.out_dir = fs::absolute(v.out);
  const fs::path runs_csv = request.out_dir / "runs.csv";
  if (v.scenarios.empty()) {
    if (!v.seeds.empty()) throw std::invalid_argument("--scenarios: required with --seeds");
    if (!fs::exists(runs_csv))
      throw std::invalid_argument("--scenarios and --seeds: required for a new sweep (no " + runs_csv.string() + ")");
    return sim::read_runs_csv(runs_csv);
  }
  if (v.seeds.empty()) throw std::invalid_argument("--seeds: required (e.g. --seeds 1-20)");
  request.scenarios = split_list(v.scenarios);
  request.controllers = split_list(v.controllers);
  request.presets = split_list(v.presets);
  request.seeds = sim::parse_seed_list(v.seeds);
  std::istringstream words(v.planner_options);
  for (std::string word; words >> word;) request.planner_args.push_back(word);
  request.routes_dir = fs::absolute(v.routes_dir);
  sim::validate_sweep_request(request);
  const auto runs = sim::expand_sweep(request);
  std::error_code error;
  fs::create_directories(request.out_dir, error);
  if (error) throw std::invalid_argument("--out: cannot create the folder '" + request.out_dir.string() + "': " + error.message());
  sim::write_runs_csv(runs_csv, runs);
  return runs;
}

int run_mode(const CliValues& v, const po::variables_map& vm, sim::SweepRequest& request, sim::SweepSettings& settings) {
  const auto selection = vm.count("rerun-failed") ? sim::RunSelection::kFailed : sim::RunSelection::kNotStarted;
  if (!v.status_dir.empty()) {
    const fs::path dir = fs::absolute(v.status_dir);
    return sim::print_sweep_status(dir, sim::read_sweep_rows(dir, sim::read_runs_csv(dir / "runs.csv")), std::cout);
  }
  if (!v.collect_dir.empty()) {
    const fs::path dir = fs::absolute(v.collect_dir);
    const auto rows = sim::collect_sweep(dir, plot_script(vm));
    sim::print_sweep_status(dir, rows, std::cout);
    std::cout << "report: " << (dir / "report.md").string() << '\n';
    return 0;
  }
  if (!v.task_dir.empty()) {
    if (v.task_id < 0) throw std::invalid_argument("--task-id: required with --run-task (>= 0)");
    return sim::run_slurm_task(fs::absolute(v.task_dir), v.task_id, settings.slurm.chunk,
                               settings.local.run_timeout_s, selection);
  }
  if (v.out.empty()) throw std::invalid_argument("--out: the sweep's folder is required");
  if (v.engine != "local" && v.engine != "slurm") throw std::invalid_argument("--engine: expected local or slurm, got '" + v.engine + "'");
  if (settings.local.jobs < 1) throw std::invalid_argument("--jobs: expected >= 1");
  settings.slurm.run_timeout_s = settings.local.run_timeout_s;
  sim::validate_slurm_options(settings.slurm);
  request.inlane_exe = settings.inlane_exe;
  const auto runs = plan_or_resume(v, request);
  settings.sweep_dir = request.out_dir;
  settings.plot_script = plot_script(vm);
  settings.engine = v.engine == "slurm" ? sim::SweepEngine::kSlurm : sim::SweepEngine::kLocal;
  settings.selection = selection;
  settings.submit = vm.count("no-submit") == 0;
  return sim::execute_sweep(settings, runs);
}

}  // namespace

int sweep_command(int argc, char** argv) {
  CliValues values;
  sim::SweepRequest request;
  sim::SweepSettings settings;
  settings.local.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  settings.inlane_exe = fs::read_symlink("/proc/self/exe");
  const auto desc = describe(values, request, settings);
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, desc), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    return usage_error(e.what());
  }
  if (vm.count("help")) {
    std::cout << desc << '\n';
    return 0;
  }
  try {
    return run_mode(values, vm, request, settings);
  } catch (const std::invalid_argument& e) {
    return usage_error(e.what());
  } catch (const sim::RunsCsvError& e) {
    std::cerr << "inlane sweep: " << e.what() << '\n';
    return 2;
  } catch (const sim::SlurmUnavailable& e) {
    std::cerr << "inlane sweep: " << e.what() << '\n';
    return 2;
  }
}

}  // namespace inlane::cli
