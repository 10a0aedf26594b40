#pragma once
// `inlane suite`: every scenario x controller (x preset), each run an independent
// `inlane sim` process, then summary.csv and report.md over all of them.
#include <filesystem>
#include <string>
#include <vector>

namespace inlane::sim {

struct SuiteOptions {
  std::vector<std::string> scenarios;  // names of routes/<name>.sumocfg; empty: all found
  std::vector<std::string> presets = {"comfort", "sport"};
  double end_s = 0.0;                  // 0: each scenario's own end
  std::filesystem::path routes_dir;    // where <name>.sumocfg live
  std::filesystem::path out_dir;
  std::filesystem::path inlane_exe;    // the `inlane` binary that runs each `sim`
  std::filesystem::path report_script; // tools/report.py; empty: no plots
  double run_timeout_s = 900.0;        // a run still going after this is killed and reported
  int seed = 42;
  int jobs = 1;                        // runs at once (they share the cores: timings with it)
  // Extra `inlane sim` options for every planner run (e.g. --replan-budget 20).
  std::vector<std::string> planner_args;
  // Non-empty: the penetration study instead (sim/suite/penetration_study.hpp): each
  // scenario once per share, a fleet of planner-driven vehicles (the first preset).
  std::vector<double> penetrations;
  // Keep the runs whose summary.json is already complete (a long study continued).
  bool resume = false;
};

// "0.25" -> "p-0.25": a penetration run's folder.
std::string penetration_label(double share);

// One run of the suite, as planned and as it ended.
struct SuiteRun {
  std::string scenario;
  std::string controller;  // planner | sumo
  std::string preset;      // empty for sumo
  double penetration = -1.0;  // the share of a penetration study's run; < 0: not one
  std::string label() const {
    if (penetration >= 0.0) return penetration_label(penetration);
    return preset.empty() ? controller : controller + "-" + preset;
  }
  std::filesystem::path dir;
  int exit_code = -1;
  bool timed_out = false;
  double wall_s = 0.0;
  int jobs = 1;            // runs the suite had going at once (its timings depend on it)
  std::string failure;     // empty when the run completed
  bool resumed = false;    // kept from an earlier suite (--resume), not run again
};

// Scenario names found in routes_dir (every *.sumocfg, sorted).
std::vector<std::string> discover_scenarios(const std::filesystem::path& routes_dir);

// Throws std::invalid_argument naming the option when the request cannot be run.
void validate_suite_options(const SuiteOptions& options);

// Runs everything; returns the runs with their outcome. Progress goes to stderr.
std::vector<SuiteRun> run_suite(const SuiteOptions& options);

// Runs options.report_script on out_dir, one process per scenario of runs, options.jobs
// at once (output in out_dir/plots/<scenario>.log); returns the logs of those that failed.
std::vector<std::filesystem::path> draw_report_plots(const SuiteOptions& options, const std::vector<SuiteRun>& runs);

}  // namespace inlane::sim
