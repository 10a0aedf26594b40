// libFuzzer target: the path-time graph from arbitrary predicted vehicles (poses, sizes,
// right of way, yield lines, blocking windows) and ego states on three roads. What
// validate_input refuses, build_path_time_graph throws for (std::invalid_argument);
// everything else gives one bound pair per grid time with s_min <= s_max, no NaN, one
// decision per vehicle, and bound owners that index the predictions.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "planner/obstacles/path_time_graph.hpp"
#include "tests/fuzz/fuzz_support.hpp"
#include "tests/support/guide_lines.hpp"

namespace {

using inlane::fuzz::number;
using inlane::fuzz::plain;
namespace lines = inlane::test_lines;

const std::vector<inlane::GuideLine>& roads() {
  static const std::vector<inlane::GuideLine> all = {lines::straight_line(300.0), lines::hairpin_line(60.0, 20.0),
                                                     lines::circle_arc(15.0, 1.5 * lines::kPi, 16)};
  return all;
}

inlane::PredictedVehicle fuzz_vehicle(FuzzedDataProvider& data, int index) {
  inlane::PredictedVehicle v;
  v.id = "v" + std::to_string(index);
  v.length = number(data, 0.5, 20.0);
  v.width = number(data, 0.5, 4.0);
  const int poses = data.ConsumeIntegralInRange<int>(0, 40);
  double t = number(data, -2.0, 4.0), x = plain(data, -50.0, 150.0), y = plain(data, -50.0, 50.0);
  double heading = plain(data, -7.0, 7.0);
  const double speed = plain(data, -5.0, 30.0);
  for (int k = 0; k < poses; ++k) {
    if (data.ConsumeIntegralInRange<int>(0, 20) == 0) {
      v.poses.push_back({number(data, -5.0, 20.0), number(data, -100.0, 200.0), number(data, -100.0, 100.0),
                         number(data, -7.0, 7.0)});
      continue;
    }
    const double dt = data.ConsumeIntegralInRange<int>(0, 30) == 0 ? plain(data, -0.2, 0.0) : plain(data, 0.01, 1.0);
    heading += plain(data, -0.5, 0.5);
    x += speed * dt * std::cos(heading);
    y += speed * dt * std::sin(heading);
    t += dt;
    v.poses.push_back({t, x, y, heading});
  }
  v.right_of_way = static_cast<inlane::RightOfWay>(data.ConsumeIntegralInRange<int>(0, 2));
  if (data.ConsumeBool()) v.yield_line_s = number(data, -20.0, 200.0);
  if (data.ConsumeIntegralInRange<int>(0, 3) == 0) {
    v.block_from_s = number(data, -50.0, 200.0);
    v.block_to_s = number(data, -50.0, 300.0);
  }
  v.waits_at_link = data.ConsumeBool();
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  FuzzedDataProvider data(bytes, size);
  const inlane::GuideLine& line = roads()[data.ConsumeIntegralInRange<std::size_t>(0, roads().size() - 1)];
  inlane::EgoGeometry ego{number(data, 1.0, 12.0), number(data, 1.0, 3.0)};
  const double s0 = number(data, -10.0, 250.0), v0 = number(data, 0.0, 30.0);
  inlane::TimeGrid grid{number(data, -1.0, 5.0), number(data, 0.02, 0.5), data.ConsumeIntegralInRange<int>(-1, 200)};
  inlane::PathTimeOptions options;
  options.standstill_buffer_m = number(data, 0.0, 10.0);
  options.time_gap_s = number(data, 0.0, 3.0);
  options.lateral_margin_m = number(data, 0.0, 1.0);
  options.max_lateral_m = number(data, 1.0, 10.0);
  options.ego_max_speed_mps = number(data, 1.0, 40.0);
  options.ego_max_accel_mps2 = number(data, 0.5, 4.0);
  options.ego_max_decel_mps2 = number(data, 0.5, 8.0);
  options.ego_max_jerk_mps3 = number(data, 0.5, 10.0);
  options.pass_ahead_accel_mps2 = number(data, 0.0, 3.0);
  std::vector<inlane::PredictedVehicle> vehicles;
  const int count = data.ConsumeIntegralInRange<int>(0, 12);
  for (int j = 0; j < count; ++j) vehicles.push_back(fuzz_vehicle(data, j));

  const bool valid = inlane::validate_input(ego, s0, v0, vehicles, grid, options).empty();
  inlane::PathTimeGraph graph;
  try {
    graph = inlane::build_path_time_graph(line, ego, s0, v0, vehicles, grid, options);
  } catch (const std::invalid_argument&) {
    INLANE_FUZZ_CHECK(!valid, "valid input thrown out");
    return 0;
  }
  INLANE_FUZZ_CHECK(valid, "refused input accepted");
  const auto n = static_cast<std::size_t>(grid.num_points);
  INLANE_FUZZ_CHECK(graph.s_min.size() == n && graph.s_max.size() == n && graph.s_min_obstacle.size() == n &&
                        graph.s_max_obstacle.size() == n,
                    "bounds sized %zu, grid %zu", graph.s_min.size(), n);
  INLANE_FUZZ_CHECK(graph.decisions.size() == vehicles.size(), "%zu decisions for %zu vehicles", graph.decisions.size(),
                    vehicles.size());
  for (std::size_t i = 0; i < n; ++i) {
    INLANE_FUZZ_CHECK(!std::isnan(graph.s_min[i]) && !std::isnan(graph.s_max[i]), "NaN bound at %zu", i);
    INLANE_FUZZ_CHECK(graph.s_min[i] <= graph.s_max[i], "s_min %g > s_max %g at %zu", graph.s_min[i], graph.s_max[i], i);
    for (const int owner : {graph.s_min_obstacle[i], graph.s_max_obstacle[i]})
      INLANE_FUZZ_CHECK(owner >= -1 && owner < static_cast<int>(vehicles.size()), "owner %d at %zu", owner, i);
  }
  for (const inlane::BlockedRegion& b : graph.blocked)
    INLANE_FUZZ_CHECK(std::isfinite(b.s_lo) && std::isfinite(b.s_hi) && b.s_lo <= b.s_hi && b.obstacle >= 0 &&
                          b.obstacle < static_cast<int>(vehicles.size()),
                      "blocked region [%g, %g] of %d", b.s_lo, b.s_hi, b.obstacle);
  return 0;
}
