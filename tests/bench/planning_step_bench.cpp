// One closed-loop planning step with 100 and 200 predicted vehicles inside the
// neighbour radius (150 m): the path-time graph on the guide line's samples, then
// Phase II (warm replan 0.1 s after the previous one, the controller's iteration
// budget), as PlannerController::control does after predicting. Issue 11's bar:
// p99 <= 25 ms per step. The line: Phase I over 1 km of lanes of SUMO's OSM town (as
// phase_one_bench); the ego drives its own plan along it. Traffic moves with the ego:
// a queue ahead in its lane, a lane beside it each way, oncoming traffic and vehicles
// crossing it. Phase II by Ipopt (the default) and by the stagewise solver
// (`--solver stagewise`) side by side. Counters step_ms_p50/p99 (graph + Phase II, wall clock), the same in
// this thread's CPU time (step_cpu_ms_*), graph_ms_p99.
//   planning_step_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <random>
#include <vector>

#include "planner/obstacles/path_time_graph.hpp"
#include "planner/speed/speed_planner.hpp"
#include "sim/control/phase_one_builder.hpp"
#include "sim/io/knots_csv.hpp"
#include "sim/control/planner_controller.hpp"

namespace {

using namespace inlane;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadiusM = 150.0;

const GuideLine& osm_line() {
  static const GuideLine line =
      sim::phase_one_builder()(sim::read_knots_csv(INLANE_OSM_LANES_CSV), std::nullopt);
  return line;
}

struct Traffic {
  int kind = 0;  // 0 queue ahead in the ego's lane, 1 lane to the right, 2 oncoming, 3 crossing
  double offset_m = 0.0;  // from the ego along the line
  double speed_mps = 0.0;
};

std::vector<Traffic> traffic(int vehicles) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> offset(-kRadiusM, kRadiusM);
  std::uniform_real_distribution<double> speed(3.0, 12.0);
  std::vector<Traffic> out;
  int queued = 0;
  for (int j = 0; j < vehicles; ++j) {
    Traffic t;
    t.kind = j % 10 < 2 ? 0 : j % 10 < 5 ? 1 : j % 10 < 8 ? 2 : 3;
    t.speed_mps = speed(rng);
    t.offset_m = t.kind == 0 ? 40.0 + 7.5 * queued++ : offset(rng);  // the queue: 7.5 m apart
    if (t.kind == 0) t.speed_mps = 8.0;
    out.push_back(t);
  }
  return out;
}

PredictedPose pose_at(const GuideLine& line, double s, double d, double heading_offset, double t) {
  const GuidePoint g = line.evaluate(std::clamp(s, 0.0, line.length()));
  return {t, g.x - d * std::sin(g.theta), g.y + d * std::cos(g.theta), g.theta + heading_offset};
}

std::vector<PredictedVehicle> predict(const GuideLine& line, const std::vector<Traffic>& traffic, double ego_s,
                                      const TimeGrid& grid) {
  std::vector<PredictedVehicle> out;
  for (std::size_t j = 0; j < traffic.size(); ++j) {
    const Traffic& v = traffic[j];
    PredictedVehicle p{"v" + std::to_string(j), 4.5, 1.8, {}, RightOfWay::Unknown, std::nullopt};
    const double s0 = ego_s + v.offset_m;
    for (int i = 0; i < grid.num_points; ++i) {
      const double t = grid.time(i);
      if (v.kind == 0) p.poses.push_back(pose_at(line, s0 + v.speed_mps * t, 0.0, 0.0, t));
      if (v.kind == 1) p.poses.push_back(pose_at(line, s0 + v.speed_mps * t, -3.2, 0.0, t));
      if (v.kind == 2) p.poses.push_back(pose_at(line, s0 - v.speed_mps * t, 3.2, kPi, t));
      if (v.kind == 3) {  // crossing from the right, 20 m away at t = 0
        const double across = -20.0 + v.speed_mps * t;
        p.poses.push_back(pose_at(line, s0, across, kPi / 2.0, t));
      }
    }
    out.push_back(std::move(p));
  }
  return out;
}

// This thread's CPU time: the machine may be shared, and a preempted step is not slower.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<std::size_t>(q * (values.size() - 1) + 0.5))];
}

void BM_PlanningStep(benchmark::State& state) {
  const GuideLine& line = osm_line();
  const LineProjector projector(line);
  const sim::PlannerControllerOptions controller;
  const std::vector<Traffic> cars = traffic(static_cast<int>(state.range(0)));
  SpeedPlannerSettings settings;
  settings.ac_margin_mps2 = controller.ac_margin_mps2;
  settings.replan_budget_iterations = controller.replan_budget_iterations;
  settings.use_stagewise = state.range(1) == 1;  // `--solver stagewise`: Ipopt behind it
  SpeedPlanner planner(line, settings, {{0.0, line.length(), 13.89}});
  PathTimeOptions pt = controller.path_time;
  pt.ego_max_speed_mps = controller.limits.v_max_mps;
  pt.ego_max_accel_mps2 = controller.limits.a_max_mps2;
  pt.ego_max_decel_mps2 = -controller.limits.a_min_mps2;

  SpeedPlannerInput in;
  in.horizon_s = controller.horizon_s;
  in.dt_s = controller.dt_s;
  in.limits = controller.limits;
  in.weights = preset_weights(controller.preset);
  in.v_ref_mps = 13.89;
  const TimeGrid grid{0.0, in.dt_s, in.num_points()};
  const MotionState start{kRadiusM, 8.0, 0.0};
  in.start = start;
  bool have_plan = false;
  PlanResult plan;
  std::vector<double> step_ms, graph_ms, step_cpu_ms;
  for (auto _ : state) {
    state.PauseTiming();
    if (in.start.s > line.length() - 2.0 * kRadiusM) {  // back to the start of the line
      in.start = start;
      have_plan = false;
    }
    const auto predictions = predict(line, cars, in.start.s, grid);
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = thread_cpu_ms();
    const PathTimeGraph graph = build_path_time_graph(projector, EgoGeometry{5.0, 1.8}, in.start.s, in.start.v,
                                                      predictions, grid, pt);
    const auto t1 = std::chrono::steady_clock::now();
    in.s_min.assign(graph.s_min.size(), -kNlpInfinity);  // as respect_pass_ahead = false
    in.s_max = graph.s_max;
    plan = have_plan ? planner.replan(in, in.dt_s) : planner.plan(in);
    const auto t2 = std::chrono::steady_clock::now();
    step_cpu_ms.push_back(thread_cpu_ms() - cpu0);
    graph_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    step_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t0).count());
    have_plan = plan.trajectory.size() > 1;
    if (!have_plan) {
      state.SkipWithError(("no plan: " + plan.message).c_str());
      return;
    }
    // As the controller does: the measured speed is >= 0, the acceleration within limits.
    in.start = {plan.trajectory[1].s, std::max(0.0, plan.trajectory[1].v),
                std::clamp(plan.trajectory[1].a, in.limits.a_min_mps2, in.limits.a_max_mps2)};
  }
  state.counters["step_ms_p50"] = percentile(step_ms, 0.5);
  state.counters["step_ms_p99"] = percentile(step_ms, 0.99);
  state.counters["graph_ms_p99"] = percentile(graph_ms, 0.99);
  state.counters["step_cpu_ms_p50"] = percentile(step_cpu_ms, 0.5);
  state.counters["step_cpu_ms_p99"] = percentile(step_cpu_ms, 0.99);
  state.counters["vehicles"] = static_cast<double>(cars.size());
}
// Args: vehicles, solver (0 Ipopt, the default rung; 1 the stagewise interior point).
BENCHMARK(BM_PlanningStep)
    ->ArgsProduct({{100, 200}, {0, 1}})
    ->ArgNames({"vehicles", "stagewise"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace
