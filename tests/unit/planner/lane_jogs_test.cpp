// Lateral jogs in lane shapes (a10kw's :27474176_0_0: 4.1 m across in 3.2 m) are
// bridged by a cosine shift whose length suits the speed; other shapes stay as they are.
#include "planner/geometry/lane_jogs.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/geometry/knots.hpp"
#include "planner/geometry/lane_curvature.hpp"
#include "planner/smoothing/guide_line_smoother.hpp"

namespace inlane {
namespace {

// 120 m east, a jog of 0.9 m along and 4.1 m to the left, 120 m east (as a10kw's lanes
// are drawn: one vertex at each end of the jog, long straights either side).
std::vector<Point2> jogging_road() { return {{0, 0}, {60, 0}, {120, 0}, {120, 0}, {120.9, 4.1}, {180, 4.1}, {240, 4.1}}; }

double peak_kappa(const std::vector<Point2>& points) {
  double peak = 0.0;
  // Without simplification, as the tracker reads the joined lanes.
  for (const CurvatureSpan& span : polyline_curvature(points, 0.05, 0.0)) peak = std::max(peak, std::abs(span.kappa));
  return peak;
}

TEST(LaneJogs, AJogIsSpreadOverALengthThatSuitsTheSpeed) {
  const double v = 27.78, a_jog = 0.5;
  const auto road = jogging_road();
  ASSERT_GT(peak_kappa(road) * v * v, 10.0);  // as drawn: two 78 degree turns 4.2 m apart
  const BridgedPolyline bridged = bridge_jogs(road, [&](double) { return v; });
  EXPECT_EQ(bridged.jogs, 1);
  // L = pi v sqrt(g / (2 a)) = 176.7 m; 120 m of room before, 119 m after: all of it.
  EXPECT_DOUBLE_EQ(bridged.points.front().x, 0.0);
  EXPECT_DOUBLE_EQ(bridged.points.front().y, 0.0);
  EXPECT_NEAR(bridged.points.back().y, 4.1, 1e-9);
  for (const Point2& p : bridged.points) {
    if (p.x < 120.0 - 88.4 - 0.01 || p.x > 120.9 + 88.4 + 0.01) {
      EXPECT_NEAR(p.y, p.x < 100 ? 0.0 : 4.1, 1e-9) << p.x;
    }
  }
  // The lanes' curvature across the jog: the bridge's cosine S, pi^2 g / (2 L^2) =
  // 6.5e-4 at its peak, and nothing of the jog's own turns.
  double lane_peak = 0.0;
  for (const CurvatureSpan& span : lane_curvature_across_jogs(road, [&](double) { return v; }))
    lane_peak = std::max(lane_peak, std::abs(span.kappa));
  EXPECT_NEAR(lane_peak * v * v, a_jog, 0.01);
  EXPECT_LT(peak_kappa(bridged.points) * v * v, 1.1 * a_jog);
  // And the guide line Phase I builds on it.
  KnotSettings knots;
  knots.spacing_m = 8.0;
  knots.max_turn_per_knot_rad = 0.15;
  knots.round_coarse_arcs = true;
  const SmoothResult smooth = smooth_guide_line(prepare_knots(bridged.points, knots));
  ASSERT_TRUE(smooth.ok()) << smooth.message;
  double line_peak = 0.0;
  for (double s = 0.0; s <= smooth.line.length(); s += 0.1) line_peak = std::max(line_peak, std::abs(smooth.line.kappa(s)));
  EXPECT_LT(line_peak * v * v, 1.2 * a_jog);
  // Source arc lengths: monotone, the ends at the ends, the jog's two ends meet halfway.
  for (std::size_t i = 1; i < bridged.source_s.size(); ++i) EXPECT_GT(bridged.source_s[i], bridged.source_s[i - 1]);
  EXPECT_NEAR(source_s_at(bridged, bridged.s.back()), polyline_length(road), 1e-9);
  EXPECT_NEAR(source_s_at(bridged, 0.0), 0.0, 1e-12);
}

TEST(LaneJogs, SlowLanesGetShortBridgesAndRoomIsShared) {
  const auto road = jogging_road();
  // 5 m/s: L = pi 5 sqrt(4.1) = 31.8 m, so nothing moves beyond 16 m of the jog.
  const BridgedPolyline slow = bridge_jogs(road, [](double) { return 5.0; });
  for (const Point2& p : slow.points) {
    if (p.x < 120.0 - 16.0 || p.x > 120.9 + 16.0) {
      EXPECT_NEAR(p.y, p.x < 100 ? 0.0 : 4.1, 1e-9) << p.x;
    }
  }
  // Near the polyline's start the bridge is cut short, the first point stays.
  const std::vector<Point2> early = {{0, 0}, {10, 0}, {10.9, 4.1}, {200, 4.1}};
  const BridgedPolyline cut = bridge_jogs(early, [](double) { return 27.78; });
  EXPECT_EQ(cut.jogs, 1);
  EXPECT_DOUBLE_EQ(cut.points.front().y, 0.0);
  // L = 20 m: pi^2 g / (2 L^2) = 0.051.
  EXPECT_LT(peak_kappa(cut.points), 0.07);
}

TEST(LaneJogs, TheHeadingChangeAcrossAJogStaysOnTheRoadsSegments) {
  // The road after the jog heads 3.5 degrees further left (a10kw: 155.2 -> 151.7 deg
  // the other way): that turn is spread over the half segments either side (120 m and
  // 60 m), as at any vertex, not over the jog's 4 m; with the bridge's S on top.
  const double turn = 3.5 * M_PI / 180.0;
  const std::vector<Point2> road = {
      {0, 0}, {120, 0}, {120.9, 4.1}, {120.9 + 60 * std::cos(turn), 4.1 + 60 * std::sin(turn)}};
  const auto spans = lane_curvature_across_jogs(road, [](double) { return 5.0; });  // L = 31.8 m
  const double expected = turn / 90.0;
  EXPECT_NEAR(curvature_at(spans, 100.0), expected, 1e-9);  // 20 m before the jog
  EXPECT_NEAR(curvature_at(spans, 145.0), expected, 1e-9);  // 20 m after it
  double peak = 0.0;
  for (const CurvatureSpan& span : spans) peak = std::max(peak, std::abs(span.kappa));
  EXPECT_LT(peak, expected + M_PI * M_PI * 4.1 / (2.0 * 31.8 * 31.8) + 1e-3);
  // Without jogs it is polyline_curvature itself.
  const std::vector<Point2> bend = {{0, 0}, {50, 0}, {100, 10}, {150, 30}};
  const auto plain = polyline_curvature(bend, 0.05, 0.0);
  const auto read = lane_curvature_across_jogs(bend, [](double) { return 5.0; });
  ASSERT_EQ(read.size(), plain.size());
  for (std::size_t i = 0; i < plain.size(); ++i) EXPECT_DOUBLE_EQ(read[i].kappa, plain[i].kappa);
}

TEST(LaneJogs, CornersCurvesAndSmallOffsetsAreNoJogs) {
  const auto speed = [](double) { return 20.0; };
  // A 90 degree junction corner: the heading does not come back.
  const std::vector<Point2> corner = {{0, 0}, {50, 0}, {52, 2}, {52, 50}};
  EXPECT_EQ(bridge_jogs(corner, speed).jogs, 0);
  // A U-turn drawn with short chords.
  std::vector<Point2> uturn = {{-50, 0}};
  for (int k = 0; k <= 6; ++k) uturn.push_back({3 * std::sin(k * M_PI / 6), 3 - 3 * std::cos(k * M_PI / 6)});
  uturn.push_back({-50, 6});
  EXPECT_EQ(bridge_jogs(uturn, speed).jogs, 0);
  // A 0.2 m sideways step (below min_offset_m): left as it is.
  const std::vector<Point2> small = {{0, 0}, {50, 0}, {50.1, 0.2}, {100, 0.2}};
  const BridgedPolyline same = bridge_jogs(small, speed);
  EXPECT_EQ(same.jogs, 0);
  ASSERT_EQ(same.points.size(), small.size());
  for (std::size_t i = 0; i < small.size(); ++i) EXPECT_DOUBLE_EQ(same.points[i].y, small[i].y);
}

}  // namespace
}  // namespace inlane
