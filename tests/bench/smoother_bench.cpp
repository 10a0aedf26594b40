// Phase I speed: the paper's 17-knot U-turn (948 ms in the paper; our bar: median <= 20 ms
// with Ipopt), and roads of 100 and 500 knots to show the growth with the knot count.
//   smoother_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <stdexcept>

#include "planner/smoothing/guide_line_smoother.hpp"
#include "tests/fixtures/arc_road.hpp"
#include "tests/fixtures/uturn.hpp"

namespace inlane {
namespace {

// A road with knots about 10 m apart: 200 m straights and 112.5 m bends of radius 60 m
// to 400 m either way, repeated (the same road as smoother_test's 5 km case).
std::vector<Point2> long_road_knots(int knots) {
  const double length = 10.0 * (knots - 1);
  const double radii[] = {60.0, 400.0, -120.0, 200.0, -80.0, 300.0, -60.0, 150.0};
  std::vector<fixtures::ArcPiece> pieces;
  double total = 0.0;
  for (int k = 0; total < length; ++k) {
    pieces.push_back({200.0, 0.0});
    pieces.push_back({112.5, 1.0 / radii[k % 8]});
    total += 312.5;
  }
  pieces.back().length_m -= total - length;  // trim to the exact length
  return fixtures::perturbed(fixtures::ArcRoad(pieces).knots(knots));
}

void run(benchmark::State& state, const std::vector<Point2>& knots, SmootherSolver solver) {
  SmootherSettings settings;
  settings.solver = solver;
  settings.fallback_to_slsqp = false;  // time the solver asked for, nothing else
  int iterations = 0;
  for (auto _ : state) {
    const SmoothResult result = smooth_guide_line(knots, settings);
    if (!result.ok()) {
      state.SkipWithError(result.message.c_str());
      return;
    }
    iterations = result.iterations;
    benchmark::DoNotOptimize(result.line.length());
  }
  state.counters["solver_iterations"] = iterations;
  state.counters["knots"] = static_cast<double>(knots.size());
}

void BM_UturnIpopt(benchmark::State& state) { run(state, fixtures::uturn_knots(), SmootherSolver::Ipopt); }
void BM_UturnSlsqp(benchmark::State& state) { run(state, fixtures::uturn_knots(), SmootherSolver::Slsqp); }
void BM_Bend108Ipopt(benchmark::State& state) { run(state, fixtures::bend108_knots(), SmootherSolver::Ipopt); }
void BM_RoadIpopt(benchmark::State& state) {
  run(state, long_road_knots(static_cast<int>(state.range(0))), SmootherSolver::Ipopt);
}
void BM_RoadSlsqp(benchmark::State& state) {
  run(state, long_road_knots(static_cast<int>(state.range(0))), SmootherSolver::Slsqp);
}

BENCHMARK(BM_UturnIpopt)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UturnSlsqp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Bend108Ipopt)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RoadIpopt)->Arg(17)->Arg(100)->Arg(500)->Unit(benchmark::kMillisecond);
// SLSQP beyond 25 knots runs in overlapping windows (SmootherSettings::slsqp_window_knots).
BENCHMARK(BM_RoadSlsqp)->Arg(17)->Arg(100)->Arg(500)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace inlane
