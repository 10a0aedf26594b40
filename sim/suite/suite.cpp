#include "sim/suite/suite.hpp"

#include <cmath>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include <fstream>

#include "sim/suite/penetration_study.hpp"
#include "sim/suite/process_pool.hpp"
#include "sim/suite/suite_progress.hpp"

namespace inlane::sim {
namespace {

namespace fs = std::filesystem;

std::vector<SuiteRun> plan_runs(const SuiteOptions& options, const std::vector<std::string>& scenarios) {
  if (!options.penetrations.empty()) return plan_penetration_runs(options, scenarios);
  std::vector<SuiteRun> runs;
  for (const auto& scenario : scenarios) {
    auto add = [&](const std::string& controller, const std::string& preset) {
      SuiteRun run;
      run.scenario = scenario;
      run.controller = controller;
      run.preset = preset;
      runs.push_back(run);
    };
    for (const auto& preset : options.presets) add("planner", preset);
    add("sumo", "");
  }
  for (auto& run : runs) run.dir = options.out_dir / run.scenario / run.label();
  return runs;
}

std::vector<std::string> sim_arguments(const SuiteOptions& options, const SuiteRun& run) {
  std::vector<std::string> args = {options.inlane_exe.string(), "sim",
                                   "--config", (options.routes_dir / (run.scenario + ".sumocfg")).string(),
                                   "--controller", run.controller, "--out", run.dir.string()};
  if (!run.preset.empty()) args.insert(args.end(), {"--preset", run.preset});
  if (run.penetration >= 0.0) {
    std::ostringstream share;
    share << run.penetration;
    args.insert(args.end(), {"--ego", "", "--penetration", share.str()});
  }
  if (options.end_s > 0) args.insert(args.end(), {"--end", std::to_string(options.end_s)});
  if (run.controller == "planner") args.insert(args.end(), options.planner_args.begin(), options.planner_args.end());
  args.insert(args.end(), {"--", "--seed", std::to_string(options.seed)});
  return args;
}

// --resume: a run whose summary.json says complete is kept (its wall time from it).
bool already_complete(const SuiteRun& run, double& wall_s) {
  std::ifstream in(run.dir / "summary.json");
  if (!in) return false;
  try {
    const nlohmann::json summary = nlohmann::json::parse(in);
    if (!summary.value("complete", false)) return false;
    if (run.penetration >= 0.0 && !summary.contains("traffic")) return false;
    wall_s = summary.value("wall_s", 0.0);
    return true;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

// The last non-empty line a failed run printed: usually its one-line reason.
std::string last_line(const fs::path& log) {
  FILE* file = std::fopen(log.c_str(), "r");
  if (file == nullptr) return "";
  std::string line, last;
  char buffer[1024];
  while (std::fgets(buffer, sizeof buffer, file) != nullptr) {
    line = buffer;
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    if (!line.empty()) last = line;
  }
  std::fclose(file);
  return last.substr(0, 200);
}

}  // namespace

std::vector<std::string> discover_scenarios(const fs::path& routes_dir) {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(routes_dir, error))
    if (entry.path().extension() == ".sumocfg") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

void validate_suite_options(const SuiteOptions& options) {
  if (options.out_dir.empty()) throw std::invalid_argument("--out: a folder is required");
  if (!fs::is_directory(options.routes_dir))
    throw std::invalid_argument("--routes-dir: " + options.routes_dir.string() + " is not a folder");
  for (const auto& scenario : options.scenarios)
    if (!fs::is_regular_file(options.routes_dir / (scenario + ".sumocfg")))
      throw std::invalid_argument("--scenarios: no " + (options.routes_dir / (scenario + ".sumocfg")).string());
  for (const auto& preset : options.presets)
    if (preset != "comfort" && preset != "sport")
      throw std::invalid_argument("--presets: '" + preset + "' is not comfort or sport");
  if (!(options.end_s >= 0 && std::isfinite(options.end_s))) throw std::invalid_argument("--end: expected seconds >= 0");
  if (!(options.run_timeout_s > 0)) throw std::invalid_argument("--run-timeout: expected seconds > 0");
  if (options.jobs < 1) throw std::invalid_argument("--jobs: expected a number of runs at once >= 1");
  for (const double share : options.penetrations)
    if (!(share >= 0.0 && share <= 1.0)) throw std::invalid_argument("--penetration: expected shares in [0, 1]");
}

std::vector<SuiteRun> run_suite(const SuiteOptions& options) {
  validate_suite_options(options);
  const auto scenarios = options.scenarios.empty() ? discover_scenarios(options.routes_dir) : options.scenarios;
  if (scenarios.empty()) throw std::invalid_argument("--routes-dir: no .sumocfg in " + options.routes_dir.string());
  auto runs = plan_runs(options, scenarios);
  std::vector<ProcessJob> jobs;
  std::vector<std::size_t> job_run;  // jobs[k] runs runs[job_run[k]]
  for (std::size_t i = 0; i < runs.size(); ++i) {
    auto& run = runs[i];
    if (options.resume && already_complete(run, run.wall_s)) {
      run.resumed = true;
      run.exit_code = 0;
      std::cerr << "suite: keeping " << run.scenario << " " << run.label() << " (complete, --resume)\n";
      continue;
    }
    fs::create_directories(run.dir);
    jobs.push_back({sim_arguments(options, run), run.dir / "sim.log", options.run_timeout_s});
    job_run.push_back(i);
  }
  const int parallel = static_cast<int>(std::min<std::size_t>(options.jobs, std::max<std::size_t>(jobs.size(), 1)));
  for (auto& run : runs) run.jobs = parallel;
  SuiteProgress progress(std::cerr, isatty(STDERR_FILENO) != 0, jobs.size(), parallel);
  auto label = [&](std::size_t k) { return runs[job_run[k]].scenario + " " + runs[job_run[k]].label(); };
  run_processes(
      jobs, parallel, [&](std::size_t k) { progress.started(label(k)); },
      [&](std::size_t k, const ProcessOutcome& outcome) {
        auto& run = runs[job_run[k]];
        run.exit_code = outcome.exit_code;
        run.timed_out = outcome.timed_out;
        run.wall_s = outcome.wall_s;
        run.jobs = parallel;
        if (run.timed_out)
          run.failure = "killed after " + std::to_string(static_cast<int>(options.run_timeout_s)) + " s";
        else if (run.exit_code != 0)
          run.failure = "exit " + std::to_string(run.exit_code) + ": " + last_line(run.dir / "sim.log");
        progress.finished(label(k), run.wall_s, run.failure);
      });
  progress.close();
  return runs;
}

std::vector<fs::path> draw_report_plots(const SuiteOptions& options, const std::vector<SuiteRun>& runs) {
  std::vector<std::string> scenarios;
  for (const auto& run : runs)
    if (std::find(scenarios.begin(), scenarios.end(), run.scenario) == scenarios.end()) scenarios.push_back(run.scenario);
  const fs::path plots = options.out_dir / "plots";
  fs::create_directories(plots);
  std::vector<ProcessJob> jobs;
  for (const auto& scenario : scenarios)
    jobs.push_back({{"/usr/bin/python3", options.report_script.string(), options.out_dir.string(), scenario},
                    plots / (scenario + ".log"), options.run_timeout_s});
  std::cerr << "suite: plotting " << scenarios.size() << " scenarios, " << std::min<std::size_t>(options.jobs, jobs.size())
            << " at once\n";
  const auto outcomes = run_processes(jobs, options.jobs);
  std::vector<fs::path> failed;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (outcomes[i].exit_code != 0) failed.push_back(jobs[i].log);
  return failed;
}

}  // namespace inlane::sim
