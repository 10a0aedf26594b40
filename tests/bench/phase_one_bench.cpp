// Phase I as the closed loop builds it (sim/control/phase_one_builder.cpp: knots 8 m apart with
// corners kept, the stagewise interior point, Ipopt and SLSQP behind it) on 1 km of real OpenStreetMap lanes: the lane
// shapes of a route through SUMO's OSM town (tools/game/DRT/osm.net.xml, internal
// junction lanes included), written at build time by osm_lane_route.py. Issue 11's bar:
// one build <= 50 ms. Free: the first line of a run; pinned: a rebuild continuing the
// previous line C2 (start pose pinned), over the last 900 m of the same lanes.
//   phase_one_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "planner/smoothing/guide_line_smoother.hpp"
#include "planner/geometry/knots.hpp"
#include "sim/control/phase_one_builder.hpp"
#include "sim/io/knots_csv.hpp"
#include "sim/sumo/polyline.hpp"

namespace {

using inlane::Point2;

const std::vector<Point2>& osm_lanes() {
  static const std::vector<Point2> points = inlane::sim::read_knots_csv(INLANE_OSM_LANES_CSV);
  return points;
}

// The lanes from path_s on, and the pose of `line` where they start (as the tracker
// pins a rebuild on the same lanes).
struct Rebuild {
  std::vector<Point2> polyline;
  inlane::SmootherStartPose start;
};

Rebuild rebuild_from(const inlane::GuideLine& line, const std::vector<Point2>& lanes, double path_s) {
  const inlane::sim::Polyline path(lanes);
  Rebuild out;
  out.polyline.push_back(path.point_at(path_s));
  double s = 0.0;
  for (std::size_t i = 1; i < lanes.size(); ++i) {
    s += std::hypot(lanes[i].x - lanes[i - 1].x, lanes[i].y - lanes[i - 1].y);
    if (s > path_s + 1e-3) out.polyline.push_back(lanes[i]);
  }
  const Point2 p0 = out.polyline.front();
  const inlane::GuidePoint g = line.evaluate(line.project(p0.x, p0.y, path_s).s);
  out.start = {g.x, g.y, g.theta, g.kappa, g.dkappa};
  return out;
}

void report(benchmark::State& state, const std::vector<Point2>& polyline) {
  const auto knots = inlane::prepare_knots(polyline, inlane::sim::phase_one_knot_settings());
  state.counters["knots"] = static_cast<double>(knots.size());
  state.counters["lanes_m"] = inlane::polyline_length(polyline);
}

// The builder's smoother run once more with its own settings, for its iterations and
// the solver that gave the line (2: Ipopt).
void report_solve(benchmark::State& state, const std::vector<Point2>& polyline,
                  const std::optional<inlane::SmootherStartPose>& start) {
  const auto knots = inlane::sim::phase_one_knot_settings();
  const auto settings = inlane::sim::phase_one_smoother_settings();
  const inlane::SmoothResult result = inlane::smooth_guide_line(inlane::prepare_knots(polyline, knots), settings, start);
  state.counters["iterations"] = result.iterations;
  state.counters["stagewise"] = result.solver == inlane::SolverKind::Stagewise ? 1.0 : 2.0;
}

void BM_OsmFree(benchmark::State& state) {
  const auto build = inlane::sim::phase_one_builder();
  for (auto _ : state) benchmark::DoNotOptimize(build(osm_lanes(), std::nullopt).length());
  report(state, osm_lanes());
  report_solve(state, osm_lanes(), std::nullopt);
}

void BM_OsmPinned(benchmark::State& state) {
  const auto build = inlane::sim::phase_one_builder();
  const Rebuild rebuild = rebuild_from(build(osm_lanes(), std::nullopt), osm_lanes(), 100.0);
  for (auto _ : state) benchmark::DoNotOptimize(build(rebuild.polyline, rebuild.start).length());
  report(state, rebuild.polyline);
  report_solve(state, rebuild.polyline, rebuild.start);
}

// The first Ipopt run alone, with no CPU-time limit, so that valgrind's slowdown does
// not turn it into a fallback (compare versions by instruction count):
//   valgrind --tool=callgrind phase_one_bench --benchmark_filter=OsmIpopt --benchmark_min_time=0
void BM_OsmIpopt(benchmark::State& state) {
  inlane::KnotSettings knot_settings;
  knot_settings.spacing_m = inlane::sim::PhaseOneOptions{}.knot_spacing_m;
  const std::vector<Point2> knots = inlane::prepare_knots(osm_lanes(), knot_settings);
  inlane::SmootherSettings settings;
  settings.fallback_to_slsqp = false;
  settings.ipopt_retry.reset();
  settings.ipopt.max_cpu_s = 1e4;
  inlane::SmoothResult result;
  for (auto _ : state) {
    result = inlane::smooth_guide_line(knots, settings);
    if (!result.ok()) state.SkipWithError(result.solver_status.c_str());
  }
  state.counters["iterations"] = result.iterations;
  state.counters["knots"] = static_cast<double>(knots.size());
}

// The same knots with the banded interior point alone (stagewise_solver.hpp, as
// SmootherSettings::default_stagewise() runs it), no Ipopt behind it.
void BM_OsmStagewise(benchmark::State& state) {
  inlane::KnotSettings knot_settings;
  knot_settings.spacing_m = inlane::sim::PhaseOneOptions{}.knot_spacing_m;
  const std::vector<Point2> knots = inlane::prepare_knots(osm_lanes(), knot_settings);
  inlane::SmootherSettings settings;
  settings.solver = inlane::SmootherSolver::Stagewise;
  settings.fallback_to_slsqp = false;
  settings.ipopt_retry.reset();
  inlane::SmoothResult result;
  for (auto _ : state) {
    result = inlane::smooth_guide_line(knots, settings);
    if (!result.ok() || result.solver != inlane::SolverKind::Stagewise)
      state.SkipWithError(("stagewise: " + result.attempts.front().status).c_str());
  }
  state.counters["iterations"] = result.iterations;
  state.counters["knots"] = static_cast<double>(knots.size());
  state.counters["max_dev_m"] = result.max_deviation_m;
  state.counters["max_violation"] = result.max_violation;
}

BENCHMARK(BM_OsmFree)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OsmPinned)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OsmIpopt)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OsmStagewise)->Unit(benchmark::kMillisecond);

}  // namespace
