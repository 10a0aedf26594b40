// What the traffic observer (sim/sumo/traffic_observer.hpp) costs per SUMO step on a10kw,
// the motorway interchange with thousands of vehicles: SUMO runs to --at seconds (the
// network full), then each iteration steps SUMO (not timed) and observes every vehicle
// (timed). Counters: vehicles seen per step, and the cost per vehicle.
//   traffic_observer_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <libsumo/libsumo.h>

#include <filesystem>
#include <memory>
#include <set>
#include <string>

#include "sim/sumo/sumo_session.hpp"
#include "sim/sumo/traffic_observer.hpp"

namespace {

namespace fs = std::filesystem;

// a10kw run to state.range(0) seconds; none (and the benchmark skipped) without the scenario.
std::unique_ptr<inlane::sim::SumoSession> a10kw_at(benchmark::State& state) {
  using namespace inlane::sim;
  const fs::path config = fs::path(INLANE_SOURCE_DIR) / "routes" / "a10kw.sumocfg";
  if (!fs::exists(config) || !fs::exists(fs::path(INLANE_SOURCE_DIR) / "routes" / "generated" / "a10kw.traffic.rou.xml")) {
    state.SkipWithError("no a10kw scenario (cmake --build build makes routes/generated/)");
    return nullptr;
  }
  SumoSessionOptions options;
  options.config_path = config.string();
  options.sumo_args = {"--seed", "42", "--no-warnings", "true", "--end", "3600"};
  auto session = std::make_unique<SumoSession>(options);
  while (session->time_s() < static_cast<double>(state.range(0))) session->step();
  return session;
}

void BM_TrafficObserverStep(benchmark::State& state) {
  using namespace inlane::sim;
  const auto owned = a10kw_at(state);
  if (!owned) return;
  SumoSession& session = *owned;
  TrafficObserver observer(2.0, session.step_length_s());
  const std::set<std::string> controlled;
  double vehicles = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    session.step();
    state.ResumeTiming();
    observer.step(session.time_s(), controlled);
    vehicles += static_cast<double>(libsumo::Vehicle::getIDCount());
  }
  state.counters["vehicles"] = benchmark::Counter(vehicles, benchmark::Counter::kAvgIterations);
  state.counters["s_per_vehicle"] =
      benchmark::Counter(vehicles, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  session.close();
}
// SUMO's own step at the same point, for scale.
void BM_SumoStepAlone(benchmark::State& state) {
  const auto session = a10kw_at(state);
  if (!session) return;
  for (auto _ : state) session->step();
  session->close();
}
BENCHMARK(BM_SumoStepAlone)->Arg(200)->Unit(benchmark::kMillisecond)->Iterations(300)->UseRealTime();

// Warm-up 200 s: ~1200 vehicles have entered a10kw, several hundred drive at once.
BENCHMARK(BM_TrafficObserverStep)->Arg(200)->Unit(benchmark::kMillisecond)->Iterations(300)->UseRealTime();

}  // namespace
