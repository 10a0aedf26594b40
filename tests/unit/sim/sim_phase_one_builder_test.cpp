// Phase I as the loop runs it (sim/control/phase_one_builder.hpp) on a build that went
// wrong in the a10kw penetration study: pre578's third guide line at P = 1 (250 s, seed
// 42, binary of 1003a1e). Its lanes, as guide_line_tracker.cpp hands them to Phase I,
// end 0.25 m past a lane joint that turns 36 degrees; that last knot interval left the
// stagewise solver and Ipopt at their iteration limits (10 s of build time in the run),
// and the retry's "acceptable" point looped all along the line: kappa 0.2-0.5 1/m on
// straights, 0.21 under the ego (3.38 m/s^2 at 4 m/s). A jog (:2699976596_0_0, 4.4 m
// across in 3.3 m) lies 47 m after the line's start, which made it look like the cause.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "planner/geometry/lane_jogs.hpp"
#include "sim/control/phase_one_builder.hpp"
#include "sim/io/knots_csv.hpp"

namespace inlane::sim {
namespace {

// knots.csv build 3 (lanes().path: the last 47 m of 264306385_0, the jog, 264308375_0
// and on, cut where the build's length ran out).
std::vector<Point2> pre578_build3_path() {
  return {{1332.51274, 2642.268028}, {1370.63, 2614.27}, {1371.2, 2609.9}, {1484.65, 2528.06},
          {1485.41, 2527.51}, {1485.92, 2527.12}, {1486.41, 2526.7}, {1487.11, 2526.08},
          {1530.32, 2487.67}, {1537.47, 2477.2}, {1541.4, 2469.17}, {1544.34, 2461.13},
          {1546.6, 2454.96}, {1548.3, 2448.8}, {1549.78, 2442.39}, {1550.42, 2435.94},
          {1551, 2427.12}, {1550.58, 2418.47}, {1545.42, 2384.91}, {1542.41, 2368.19},
          {1540.14, 2353.89}, {1540.92, 2336.34}, {1540.94, 2335.86}, {1540.97, 2335.53},
          {1541.04, 2335.21}, {1541.17, 2334.75}, {1545.32, 2321.02}, {1550.59, 2309.69},
          {1558.39, 2299.39}, {1567.95, 2289.38}, {1578.25, 2280.51}, {1619.16, 2248.8},
          {1642.31, 2229.41}, {1644.49, 2227.73}, {1654.21, 2220.82}, {1662.11, 2214.41},
          {1677.23, 2206.01}, {1691.61, 2199.31}, {1703.34, 2195.71}, {1715.78, 2192.27},
          {1722.76, 2190.81}, {1729.96, 2189.71}, {1735.29, 2189.81}, {1738.74, 2191.13},
          {1740.31, 2193.65}, {1749.9, 2240.61}, {1758.62, 2288.1}, {1763.24, 2313.55},
          {1764.65, 2325.94}, {1766.19, 2345.33}, {1766.46, 2359.72}, {1766.26, 2375.4},
          {1764.18, 2395.77}, {1758.67, 2432.02}, {1750.74, 2463.24}, {1750.547941, 2463.400193}};
}

double max_abs_kappa(const GuideLine& line, double from, double to) {
  double most = 0.0;
  for (double s = from; s < std::min(to, line.length()); s += 0.25) most = std::max(most, std::abs(line.kappa(s)));
  return most;
}

TEST(PhaseOneBuilder, Pre578sThirdBuildIsSmoothAlongItsLanes) {
  const std::vector<Point2> path = pre578_build3_path();
  const BridgedPolyline polyline = bridge_jogs(path, [](double) { return 27.78; });  // the jog's speed limit
  ASSERT_EQ(polyline.jogs, 1);
  // The build continued build 2 (guide_line.csv build 3, s = 0: the old line's pose).
  const SmootherStartPose start{1332.336815, 2642.037381, -0.6516081926, -0.0005103104596, 1.086939475e-05};
  const GuideLine line = phase_one_builder()(polyline.points, start);
  // No loops: the line is about as long as its lanes (the looping line was 1142 m).
  EXPECT_NEAR(line.length(), polyline_length(polyline.points), 5.0);
  // Under the ego (58 m on, 6.6 m past the jog) and on the straight after it (to the lane
  // joint at 1485, 2527) the lanes (the jog bridged) turn by less than 0.003 1/m.
  EXPECT_LT(max_abs_kappa(line, 50.0, 180.0), 0.003);
  // Everywhere before the 77-degree turn at 1738, 2191 (kappa 0.26 there, as
  // the lanes draw it) the line stays within the ramp's bends and lane joints.
  EXPECT_LT(max_abs_kappa(line, 0.0, 640.0), 0.05);
  // The turn and the line's end (the cut past the lane joint) read as the lanes do.
  EXPECT_LT(max_abs_kappa(line, 640.0, line.length()), 0.3);
  EXPECT_LT(max_abs_kappa(line, 700.0, line.length()), 0.01);
}


TEST(PhaseOneBuilder, ALineThatLoopsIsCaught) {
  // The knots Phase I had for that build before corners next to the ends were chorded
  // over (tests/fixtures/knots/pre578_build3_before_fix.csv: prepare_knots as it was
  // before 6a635a3, on the bridged path above; the 36-degree joint 0.25 m before the end
  // a knot).
  // Phase I loops on them again; line_loops says so (phase_one_builder() then throws:
  // a failed build).
  const std::vector<Point2> knots =
      read_knots_csv(std::string(INLANE_SOURCE_DIR) + "/tests/fixtures/knots/pre578_build3_before_fix.csv");
  ASSERT_EQ(knots.size(), 142u);
  const SmootherStartPose start{1332.336815, 2642.037381, -0.6516081926, -0.0005103104596, 1.086939475e-05};
  const SmoothResult looping = smooth_guide_line(knots, phase_one_smoother_settings(), start);
  ASSERT_FALSE(looping.line.empty());
  EXPECT_GT(max_abs_kappa(looping.line, 50.0, 180.0), 0.1);  // the loops
  EXPECT_NE(line_loops(looping.line, knots).find("loops"), std::string::npos)
      << looping.line.length() << " m on " << polyline_length(knots) << " m";
  // The line on today's knots of the same lanes does not loop.
  const BridgedPolyline polyline = bridge_jogs(pre578_build3_path(), [](double) { return 27.78; });
  const std::vector<Point2> today = prepare_knots(polyline.points, phase_one_knot_settings());
  EXPECT_EQ(line_loops(smooth_guide_line(today, phase_one_smoother_settings(), start).line, today), "");
}

}  // namespace
}  // namespace inlane::sim
