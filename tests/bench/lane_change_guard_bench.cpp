// The per-step cost of LaneChangeGuard::assess (sim/control/lane_change_guard.hpp), run
// on the main thread for every planner-driven vehicle each step: a three-lane road, 200 m
// straight then a bend drawn every 3 degrees, the car in the middle lane (both
// neighbours checked), before and in the bend.
//   lane_change_guard_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

#include "sim/control/lane_change_guard.hpp"
#include "tests/support/lane_shapes.hpp"

namespace {

using namespace inlane;
using namespace inlane::sim;

std::map<std::string, LaneInfo> three_lane_bend() {
  std::map<std::string, LaneInfo> lanes;
  const auto add = [&](const std::string& id, const std::string& edge, std::vector<Point2> shape,
                       std::vector<LaneLink> links) {
    lanes[id] = test_lanes::lane_from_shape(id, edge, std::move(shape), std::move(links));
  };
  for (int lane = 0; lane < 3; ++lane) {
    const double radius = 60.0 - 3.2 * lane;
    const std::string r = "r_" + std::to_string(lane), b = "b_" + std::to_string(lane);
    add(r, "r", {{0, 60.0 - radius}, {200, 60.0 - radius}}, {{b, ""}});
    std::vector<Point2> bend;
    for (int k = 0; k <= 60; ++k) {
      const double phi = -M_PI / 2 + k * M_PI / 60;
      bend.push_back({200 + radius * std::cos(phi), 60 + radius * std::sin(phi)});
    }
    add(b, "b", bend, {});
  }
  return lanes;
}

void BM_LaneChangeGuardAssess(benchmark::State& state) {
  const std::map<std::string, LaneInfo> lanes = three_lane_bend();
  LaneChangeGuardOptions options;
  options.limits.ac_max_mps2 = 2.0;
  LaneChangeGuard guard(options, [&lanes](const std::string& id) -> const LaneInfo& { return lanes.at(id); });
  EgoState ego;
  ego.lane_id = state.range(0) == 0 ? "r_1" : "b_1";
  ego.lane_pos_m = state.range(0) == 0 ? 150.0 : 40.0;
  ego.speed_mps = 12.0;
  ego.route_edges_ahead = state.range(0) == 0 ? std::vector<std::string>{"b"} : std::vector<std::string>{};
  int hazards = 0;
  for (auto _ : state) {
    const LaneChangeHazard h = guard.assess(ego);
    hazards += h.any();
    benchmark::DoNotOptimize(hazards);
  }
}
BENCHMARK(BM_LaneChangeGuardAssess)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
