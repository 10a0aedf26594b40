#pragma once
// `inlane sweep`: scenarios x controllers x presets x seeds expanded into independent
// `inlane sim` runs, each with its own output folder and its exact command line.
#include <filesystem>
#include <string>
#include <vector>

namespace inlane::sim {

struct SweepRequest {
  std::vector<std::string> scenarios;  // names of routes_dir/<name>.sumocfg
  std::vector<std::string> controllers = {"planner", "sumo"};
  std::vector<std::string> presets = {"comfort", "sport"};  // planner runs only
  std::vector<int> seeds;              // SUMO --seed, one run each
  double end_s = 0.0;                  // 0: each scenario's own end
  std::vector<std::string> planner_args;  // extra `inlane sim` options of planner runs
  std::filesystem::path routes_dir;    // absolute
  std::filesystem::path out_dir;       // absolute
  std::filesystem::path inlane_exe;    // absolute: the binary every run (and Slurm task) starts
};

// One run of a sweep. Its folder is relative to the sweep's, so a sweep folder can be
// moved and still collected; its command uses absolute paths, so it can be pasted anywhere.
struct SweepRun {
  int index = 0;  // row of runs.csv, 0-based (the Slurm array index with one run per task)
  std::string scenario;
  std::string controller;  // planner | sumo
  std::string preset;      // empty for sumo
  int seed = 0;
  std::string run_dir;     // runs/<scenario>/<controller>[-<preset>]/seed-<n>
  std::vector<std::string> argv;  // argv[0] is the inlane binary
  std::string label() const { return preset.empty() ? controller : controller + "-" + preset; }
};

// Throws std::invalid_argument naming the option: no scenarios or a missing .sumocfg,
// an unknown controller or preset, a name listed twice, no seeds, --end < 0.
void validate_sweep_request(const SweepRequest& request);

// Every run, in the order scenario, controller, preset, seed (seeds of one group are
// neighbours, so a Slurm chunk holds seeds of the same configuration).
std::vector<SweepRun> expand_sweep(const SweepRequest& request);

}  // namespace inlane::sim
