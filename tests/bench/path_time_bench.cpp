// Path-time graph cost for the closed loop: 50 predicted vehicles x 81 grid times
// (8 s at 0.1 s) on a curvy two-way road with side lanes and crossings.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "planner/obstacles/path_time_graph.hpp"

namespace inlane {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kPoints = 81;
constexpr double kDt = 0.1;
constexpr int kObstacles = 50;

// A road whose heading swings +-0.6 rad every 150 m (radius down to 40 m), 450 m long.
GuideLine curvy_road() {
  const double amplitude = 0.6;
  const double period = 150.0;
  const double w = 2 * kPi / period;
  auto theta = [&](double s) { return amplitude * std::sin(w * s); };
  std::vector<GuideKnot> knots;
  std::vector<double> lengths;
  const double knot_step = 10.0;
  double x = 0.0;
  double y = 0.0;
  for (double s = 0.0; s <= 450.0 + 1e-9; s += knot_step) {
    if (s > 0.0) {
      // Simpson's rule for the position between knots.
      const int n = 64;
      const double h = knot_step / n;
      double cx = 0.0;
      double cy = 0.0;
      for (int k = 0; k <= n; ++k) {
        const double weight = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        cx += weight * std::cos(theta(s - knot_step + k * h));
        cy += weight * std::sin(theta(s - knot_step + k * h));
      }
      x += cx * h / 3.0;
      y += cy * h / 3.0;
      lengths.push_back(knot_step);
    }
    knots.push_back({x, y, theta(s), amplitude * w * std::cos(w * s), -amplitude * w * w * std::sin(w * s)});
  }
  return GuideLine(knots, lengths);
}

// Same-direction traffic in the ego's lane and the right lane, oncoming traffic in the
// left lane, a few cut-ins and vehicles crossing the road.
std::vector<PredictedVehicle> traffic(const GuideLine& line, int points = kPoints) {
  std::mt19937 rng(50);
  std::uniform_real_distribution<double> s_start(0.0, 350.0);
  std::uniform_real_distribution<double> speed(5.0, 20.0);
  std::vector<PredictedVehicle> out;
  for (int j = 0; j < kObstacles; ++j) {
    const int kind = j % 10;  // 0-2 ego lane, 3-4 right lane, 5-7 oncoming, 8 cut-in, 9 crossing
    const double s0 = s_start(rng);
    const double v = speed(rng);
    PredictedVehicle p{"v" + std::to_string(j), 4.5, 1.8, {}, RightOfWay::Unknown, std::nullopt};
    for (int i = 0; i < points; ++i) {
      const double t = i * kDt;
      double s = s0 + v * t;
      double d = 0.0;
      double heading_offset = 0.0;
      if (kind == 3 || kind == 4) d = -3.5;
      if (kind >= 5 && kind <= 7) {
        s = 400.0 - v * t - s0 * 0.5;
        d = 3.5;
        heading_offset = kPi;
      }
      if (kind == 8) d = -3.5 * (1.0 - std::clamp((t - 2.0) / 3.0, 0.0, 1.0));
      if (kind == 9) {
        const GuidePoint g = line.evaluate(s0);
        const double across = -15.0 + v * t;
        p.poses.push_back({t, g.x - across * std::sin(g.theta), g.y + across * std::cos(g.theta), g.theta + kPi / 2});
        continue;
      }
      const GuidePoint g = line.evaluate(std::clamp(s, 0.0, line.length()));
      p.poses.push_back({t, g.x - d * std::sin(g.theta), g.y + d * std::cos(g.theta), g.theta + heading_offset});
    }
    out.push_back(std::move(p));
  }
  return out;
}

void BM_PathTimeGraph50x81(benchmark::State& state) {
  const GuideLine line = curvy_road();
  const LineProjector projector(line);
  const auto vehicles = traffic(line);
  const TimeGrid grid{0.0, kDt, kPoints};
  std::size_t blocked = 0;
  for (auto _ : state) {
    const PathTimeGraph g = build_path_time_graph(projector, {}, 60.0, 15.0, vehicles, grid);
    blocked = g.blocked.size();
    benchmark::DoNotOptimize(g.s_max.data());
  }
  state.counters["blocked_regions"] = static_cast<double>(blocked);
}
BENCHMARK(BM_PathTimeGraph50x81)->Unit(benchmark::kMicrosecond);

// Including the one-off sampling of the guide line (once per guide line in the loop).
void BM_PathTimeGraph50x81WithLineSampling(benchmark::State& state) {
  const GuideLine line = curvy_road();
  const auto vehicles = traffic(line);
  const TimeGrid grid{0.0, kDt, kPoints};
  for (auto _ : state) {
    const PathTimeGraph g = build_path_time_graph(line, {}, 60.0, 15.0, vehicles, grid);
    benchmark::DoNotOptimize(g.s_max.data());
  }
}
BENCHMARK(BM_PathTimeGraph50x81WithLineSampling)->Unit(benchmark::kMicrosecond);

// The paper's offline horizon: 18 s, 181 grid times.
void BM_PathTimeGraph50x181(benchmark::State& state) {
  const GuideLine line = curvy_road();
  const LineProjector projector(line);
  const int points = 181;
  const auto vehicles = traffic(line, points);
  const TimeGrid grid{0.0, kDt, points};
  for (auto _ : state) {
    const PathTimeGraph g = build_path_time_graph(projector, {}, 60.0, 15.0, vehicles, grid);
    benchmark::DoNotOptimize(g.s_max.data());
  }
}
BENCHMARK(BM_PathTimeGraph50x181)->Unit(benchmark::kMicrosecond);

void BM_LineProjectorBuild450m(benchmark::State& state) {
  const GuideLine line = curvy_road();
  for (auto _ : state) {
    const LineProjector projector(line);
    benchmark::DoNotOptimize(projector.length());
  }
}
BENCHMARK(BM_LineProjectorBuild450m)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace inlane
