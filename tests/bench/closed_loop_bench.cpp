// Whole closed-loop runs of every scenario with the planner (8 s horizon, comfort):
// wall time per run, and as counters the real-time factor and the per-step planning
// time p50/p99 (predictions + path-time graph + Phase II, as steps.csv's solve_ms).
// libsumo restarts cleanly in one process, one run at a time.
//   closed_loop_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "sim/control/closed_loop.hpp"

namespace {

namespace fs = std::filesystem;

// Repository root from this file's path (CMake compiles it by absolute path).
// The checkout (a compile definition: __FILE__ is relative under ccache's base_dir).
fs::path repo_root() { return fs::path(INLANE_SOURCE_DIR); }

void run_scenario(benchmark::State& state, const std::string& scenario, double end_s) {
  using namespace inlane::sim;
  const fs::path config = repo_root() / "routes" / (scenario + ".sumocfg");
  if (!fs::exists(config)) {
    state.SkipWithError(("no scenario " + config.string()).c_str());
    return;
  }
  const fs::path out = fs::temp_directory_path() / ("inlane_closed_loop_bench_" + scenario);
  inlane::RunSummary summary;
  for (auto _ : state) {
    ClosedLoopOptions options;
    options.sumo.config_path = config.string();
    options.sumo.sumo_args = {"--seed", "42", "--no-warnings", "true"};
    options.controller.out_dir = out.string();
    options.end_s = end_s;
    summary = run_closed_loop(options);
    if (!summary.complete) state.SkipWithError(("run incomplete: " + summary.reason).c_str());
  }
  if (summary.vehicles.empty()) return;
  const inlane::VehicleSummary& ego = summary.vehicles.front();
  state.counters["realtime_factor"] = summary.realtime_factor;
  state.counters["plan_ms_p50"] = ego.solve_ms_p50;
  state.counters["plan_ms_p99"] = ego.solve_ms_p99;
  state.counters["solver_ms_p99"] = ego.solver_ms_p99;
  state.counters["sim_s"] = summary.sim_time_s;
  state.counters["max_abs_ac"] = ego.max_abs_ac;
  fs::remove_all(out);
}

// End times: the whole run where it is short, a representative stretch otherwise.
#define INLANE_SCENARIO_BENCH(name, scenario, end_s)                                                \
  void name(benchmark::State& state) { run_scenario(state, scenario, end_s); }                      \
  BENCHMARK(name)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime()

INLANE_SCENARIO_BENCH(BM_ClosedLoop_uturn, "uturn", -1.0);
INLANE_SCENARIO_BENCH(BM_ClosedLoop_uturn_stop, "uturn-stop", -1.0);
INLANE_SCENARIO_BENCH(BM_ClosedLoop_uturn_lead, "uturn-lead", -1.0);
INLANE_SCENARIO_BENCH(BM_ClosedLoop_signal, "signal", -1.0);
INLANE_SCENARIO_BENCH(BM_ClosedLoop_mountain, "mountain", 120.0);
INLANE_SCENARIO_BENCH(BM_ClosedLoop_scurve_traffic, "scurve-traffic", 60.0);
INLANE_SCENARIO_BENCH(BM_ClosedLoop_town, "town", 60.0);

}  // namespace
