#include "sim/sweep/sweep_plan.hpp"

#include <cmath>
#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>

namespace inlane::sim {
namespace {

namespace fs = std::filesystem;

void check_names(const std::string& option, const std::vector<std::string>& names,
                 const std::vector<std::string>& allowed) {
  if (names.empty()) throw std::invalid_argument(option + ": expected at least one name");
  std::set<std::string> seen;
  for (const auto& name : names) {
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw std::invalid_argument(option + ": '" + name + "' is not one of " + list);
    }
    if (!seen.insert(name).second) throw std::invalid_argument(option + ": '" + name + "' is listed twice");
  }
}

// Enough digits that --end 1234.5 stays 1234.5 (std::to_string would write 1234.500000).
std::string seconds_text(double seconds) {
  std::ostringstream out;
  out.precision(12);
  out << seconds;
  return out.str();
}

std::vector<std::string> sim_argv(const SweepRequest& request, const SweepRun& run) {
  std::vector<std::string> argv = {request.inlane_exe.string(), "sim",
                                   "--config", (request.routes_dir / (run.scenario + ".sumocfg")).string(),
                                   "--controller", run.controller};
  if (!run.preset.empty()) argv.insert(argv.end(), {"--preset", run.preset});
  if (request.end_s > 0) argv.insert(argv.end(), {"--end", seconds_text(request.end_s)});
  if (run.controller == "planner") argv.insert(argv.end(), request.planner_args.begin(), request.planner_args.end());
  argv.insert(argv.end(), {"--out", (request.out_dir / run.run_dir).string(), "--", "--seed", std::to_string(run.seed)});
  return argv;
}

}  // namespace

void validate_sweep_request(const SweepRequest& request) {
  check_names("--scenarios", request.scenarios, {});
  for (const auto& scenario : request.scenarios)
    if (!fs::is_regular_file(request.routes_dir / (scenario + ".sumocfg")))
      throw std::invalid_argument("--scenarios: no " + (request.routes_dir / (scenario + ".sumocfg")).string());
  check_names("--controllers", request.controllers, {"planner", "sumo"});
  const bool has_planner =
      std::find(request.controllers.begin(), request.controllers.end(), "planner") != request.controllers.end();
  if (has_planner) check_names("--presets", request.presets, {"comfort", "sport"});
  if (request.seeds.empty()) throw std::invalid_argument("--seeds: expected at least one seed");
  if (!(request.end_s >= 0 && std::isfinite(request.end_s))) throw std::invalid_argument("--end: expected seconds >= 0");
  if (request.out_dir.empty()) throw std::invalid_argument("--out: a folder is required");
}

std::vector<SweepRun> expand_sweep(const SweepRequest& request) {
  std::vector<SweepRun> runs;
  for (const auto& scenario : request.scenarios)
    for (const auto& controller : request.controllers) {
      const std::vector<std::string> presets =
          controller == "planner" ? request.presets : std::vector<std::string>{""};
      for (const auto& preset : presets)
        for (const int seed : request.seeds) {
          SweepRun run;
          run.index = static_cast<int>(runs.size());
          run.scenario = scenario;
          run.controller = controller;
          run.preset = preset;
          run.seed = seed;
          run.run_dir = "runs/" + scenario + "/" + run.label() + "/seed-" + std::to_string(seed);
          run.argv = sim_argv(request, run);
          runs.push_back(std::move(run));
        }
    }
  return runs;
}

}  // namespace inlane::sim
