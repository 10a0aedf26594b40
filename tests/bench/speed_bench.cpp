// Phase II solve times on the paper's U-turn (v0 15, v_ref 20, comfort, dt 0.1):
//   cold Ipopt and SLSQP (condensed) plans for 41, 81, 181, 361 points, and the
//   closed-loop case: replans 0.1 s apart, warm-started from the shifted previous plan
//   (the first one after a cold plan, and the steady state along the U-turn).
//   The same with the stagewise interior-point solver as the first rung (BM_Stagewise*,
//   planner/solvers/stagewise/): the planner's whole plan()/replan() call in both.
// Run: speed_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Counters: iterations of the solver, solver_ms (inside the solver), total_ms (plan()).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>
#include <stdexcept>
#include <string>

#include "planner/smoothing/guide_line_smoother.hpp"
#include "planner/speed/speed_planner.hpp"
#include "sim/io/replan_snapshot.hpp"
#include "tests/fixtures/smoothed_uturn.hpp"

namespace {

using namespace inlane;

SpeedPlannerInput paper_input(int points) {
  SpeedPlannerInput in;
  in.start = {0.0, 15.0, 0.0};
  in.v_ref_mps = 20.0;
  in.dt_s = 0.1;
  in.horizon_s = (points - 1) * in.dt_s;
  in.weights = preset_weights(SpeedPreset::Comfort);
  return in;
}

void report(benchmark::State& state, const PlanResult& r, Rung expected) {
  if (r.rung != expected || r.status != PlanStatus::Optimal) state.SkipWithError(("plan failed: " + r.message).c_str());
  state.counters["iterations"] = r.iterations;
  state.counters["solver_ms"] = r.solve_ms;
  state.counters["total_ms"] = r.total_ms;
}

SpeedPlannerSettings stagewise_first() {
  SpeedPlannerSettings s;
  s.use_stagewise = true;
  return s;
}

// One cold plan of the paper's U-turn per iteration; the first rung must give it.
void cold_plan(benchmark::State& state, SpeedPreset preset, const SpeedPlannerSettings& settings, Rung expected) {
  auto in = paper_input(static_cast<int>(state.range(0)));
  in.weights = preset_weights(preset);
  SpeedPlanner planner(fixtures::smoothed_uturn(), settings);
  PlanResult r;
  for (auto _ : state) {
    r = planner.plan(in);
    benchmark::DoNotOptimize(r.objective);
  }
  report(state, r, expected);
}

void BM_IpoptCold(benchmark::State& state) { cold_plan(state, SpeedPreset::Comfort, {}, Rung::Ipopt); }
BENCHMARK(BM_IpoptCold)->Arg(41)->Arg(81)->Arg(181)->Arg(361)->Unit(benchmark::kMillisecond);

// The sport preset rides its acceleration and jerk bounds: more active constraints,
// more interior-point iterations (the paper's sport run is 15 s: 151 points).
void BM_IpoptColdSport(benchmark::State& state) { cold_plan(state, SpeedPreset::Sport, {}, Rung::Ipopt); }
BENCHMARK(BM_IpoptColdSport)->Arg(81)->Arg(151)->Unit(benchmark::kMillisecond);

void BM_StagewiseCold(benchmark::State& state) {
  cold_plan(state, SpeedPreset::Comfort, stagewise_first(), Rung::Stagewise);
}
BENCHMARK(BM_StagewiseCold)->Arg(41)->Arg(81)->Arg(181)->Arg(361)->Unit(benchmark::kMillisecond);

void BM_StagewiseColdSport(benchmark::State& state) {
  cold_plan(state, SpeedPreset::Sport, stagewise_first(), Rung::Stagewise);
}
BENCHMARK(BM_StagewiseColdSport)->Arg(81)->Arg(151)->Unit(benchmark::kMillisecond);

void BM_SlsqpCold(benchmark::State& state) {
  SpeedPlannerSettings settings;
  settings.use_ipopt = false;
  settings.slsqp.max_cpu_s = 60.0;
  settings.slsqp.max_evaluations = 2000;
  cold_plan(state, SpeedPreset::Comfort, settings, Rung::Slsqp);
}
BENCHMARK(BM_SlsqpCold)->Arg(41)->Arg(81)->Arg(181)->Arg(361)->Unit(benchmark::kMillisecond);

// The first replan after a cold plan: 0.1 s later, from the state the plan reached.
void warm_replan_after_cold(benchmark::State& state, bool stagewise) {
  const auto in = paper_input(static_cast<int>(state.range(0)));
  SpeedPlanner planner(fixtures::smoothed_uturn(), stagewise ? stagewise_first() : SpeedPlannerSettings{});
  const PlanResult first = planner.plan(in);
  auto next = in;
  next.start = {first.trajectory[1].s, first.trajectory[1].v, first.trajectory[1].a};
  PlanResult r;
  for (auto _ : state) {
    state.PauseTiming();
    planner.plan(in);  // the same previous plan every time
    state.ResumeTiming();
    r = planner.replan(next, in.dt_s);
    benchmark::DoNotOptimize(r.objective);
  }
  report(state, r, stagewise ? Rung::Stagewise : Rung::Ipopt);
}
void BM_IpoptWarmReplanAfterCold(benchmark::State& state) { warm_replan_after_cold(state, false); }
BENCHMARK(BM_IpoptWarmReplanAfterCold)->Arg(41)->Arg(81)->Arg(181)->Unit(benchmark::kMillisecond);
void BM_StagewiseWarmReplanAfterCold(benchmark::State& state) { warm_replan_after_cold(state, true); }
BENCHMARK(BM_StagewiseWarmReplanAfterCold)->Arg(41)->Arg(81)->Arg(181)->Unit(benchmark::kMillisecond);

// The closed loop: every timed iteration is one replan, 0.1 s after the previous one,
// from the state it reached (as the car would drive it); back to the start, untimed,
// once past the U-turn. Counters p50_ms / p99_ms: percentiles of the replans' wall time.
void closed_loop_replans(benchmark::State& state, SpeedPreset preset, bool stagewise = false) {
  auto start = paper_input(static_cast<int>(state.range(0)));
  start.weights = preset_weights(preset);
  SpeedPlanner planner(fixtures::smoothed_uturn(), stagewise ? stagewise_first() : SpeedPlannerSettings{});
  const Rung expected = stagewise ? Rung::Stagewise : Rung::Ipopt;
  std::vector<double> replan_ms;
  PlanResult r = planner.plan(start);
  auto in = start;
  int iterations = 0, replans = 0, max_iterations = 0;
  for (auto _ : state) {
    if (in.start.s > fixtures::uturn_line().arc_end_s() + 20.0) {
      state.PauseTiming();
      in = start;
      r = planner.plan(in);
      state.ResumeTiming();
    }
    in.start = {r.trajectory[1].s, r.trajectory[1].v, r.trajectory[1].a};
    const auto t0 = std::chrono::steady_clock::now();
    r = planner.replan(in, in.dt_s);
    replan_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (r.rung != expected || r.status != PlanStatus::Optimal) state.SkipWithError(("replan failed: " + r.message).c_str());
    iterations += r.iterations;
    max_iterations = std::max(max_iterations, r.iterations);
    ++replans;
  }
  state.counters["mean_iterations"] = replans ? static_cast<double>(iterations) / replans : 0.0;
  state.counters["max_iterations"] = max_iterations;
  if (!replan_ms.empty()) {
    std::sort(replan_ms.begin(), replan_ms.end());
    const auto at = [&](double q) { return replan_ms[static_cast<size_t>(q * (replan_ms.size() - 1))]; };
    state.counters["p50_ms"] = at(0.5);
    state.counters["p99_ms"] = at(0.99);
  }
}

void BM_IpoptClosedLoopReplan(benchmark::State& state) { closed_loop_replans(state, SpeedPreset::Comfort); }
BENCHMARK(BM_IpoptClosedLoopReplan)->Arg(81)->Unit(benchmark::kMillisecond);

// The same with the sport preset, which rides its acceleration and jerk bounds.
void BM_IpoptClosedLoopReplanSport(benchmark::State& state) { closed_loop_replans(state, SpeedPreset::Sport); }
BENCHMARK(BM_IpoptClosedLoopReplanSport)->Arg(81)->Unit(benchmark::kMillisecond);

void BM_StagewiseClosedLoopReplan(benchmark::State& state) { closed_loop_replans(state, SpeedPreset::Comfort, true); }
BENCHMARK(BM_StagewiseClosedLoopReplan)->Arg(81)->Unit(benchmark::kMillisecond);
void BM_StagewiseClosedLoopReplanSport(benchmark::State& state) { closed_loop_replans(state, SpeedPreset::Sport, true); }
BENCHMARK(BM_StagewiseClosedLoopReplanSport)->Arg(81)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {
// A fixed count of closed-loop replans, for instruction counts that compare versions
// (callgrind counts every run Google Benchmark makes to settle its iteration count):
//   valgrind --tool=callgrind --toggle-collect='inlane::SpeedPlanner::replan*'
//     speed_bench --benchmark_filter=BM_StagewiseClosedLoopReplan150
void BM_StagewiseClosedLoopReplan150(benchmark::State& state) {
  closed_loop_replans(state, inlane::SpeedPreset::Comfort, true);
}
BENCHMARK(BM_StagewiseClosedLoopReplan150)->Arg(81)->Iterations(150)->Unit(benchmark::kMillisecond);
}  // namespace

namespace {
// A replan saved from the closed loop (tests/fixtures/replans/, sim/io/replan_snapshot.hpp):
// a10kw town37 at t = 119.8 s, 32 m before a tight turnaround, with the loop's warm start,
// budget (15 iterations) and lane-curvature envelope. The planner is rebuilt, untimed,
// before each timed replan. Counters: iterations, past_budget, braking (1 when the plan
// was the braking profile).
void BM_Town37ApproachReplan(benchmark::State& state) {
  const inlane::sim::ReplanSnapshot snap = inlane::sim::read_replan_snapshot(
      std::string(INLANE_SOURCE_DIR) + "/tests/fixtures/replans/town37_t119.8.json");
  inlane::PlanResult r;
  for (auto _ : state) {
    state.PauseTiming();
    inlane::SpeedPlanner planner = inlane::sim::planner_from_snapshot(snap);
    state.ResumeTiming();
    r = planner.replan(snap.input, snap.elapsed_s);
    benchmark::DoNotOptimize(r.objective);
  }
  state.counters["iterations"] = r.iterations;
  state.counters["past_budget"] = r.past_budget;
  state.counters["braking"] = r.rung == inlane::Rung::Braking;
}
BENCHMARK(BM_Town37ApproachReplan)->Unit(benchmark::kMillisecond);
}  // namespace
