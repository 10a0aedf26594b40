// Footprints and their projection onto the guide line: box geometry, interpolation of
// predictions, and the blocked interval against a brute-force oracle (the box boundary
// sampled densely and projected exactly with GuideLine::project).
#include "planner/obstacles/footprint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include "tests/support/guide_lines.hpp"

namespace inlane {
namespace {

using test_lines::circle_arc;
using test_lines::straight_line;

constexpr double kPi = 3.14159265358979323846;

// Brute force: s range of the box's part with exact |d| < half_width. The strip is
// unbounded along s, so that part's s extremes lie on the box's boundary: sample the
// boundary every few millimetres and project each point exactly.
std::optional<BlockedInterval> oracle_interval(const GuideLine& line, const OrientedBox& box, double half_width) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  const FrenetPoint centre = line.project(box.cx, box.cy);
  const auto corners = box.corners();
  const int per_edge = 400;
  for (int e = 0; e < 4; ++e) {
    const auto& a = corners[e];
    const auto& b = corners[(e + 1) % 4];
    for (int k = 0; k < per_edge; ++k) {
      const double u = static_cast<double>(k) / per_edge;
      const FrenetPoint f = line.project(a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), centre.s);
      if (std::abs(f.d) < half_width && f.s > 0.0 && f.s < line.length()) {
        lo = std::min(lo, f.s);
        hi = std::max(hi, f.s);
      }
    }
  }
  if (!(lo <= hi)) return std::nullopt;
  return BlockedInterval{lo, hi};
}

TEST(OrientedBox, CornersAreCounterClockwiseFromFrontLeft) {
  const OrientedBox box{10.0, 5.0, kPi / 2, 4.0, 2.0};
  const auto c = box.corners();
  EXPECT_NEAR(c[0][0], 9.0, 1e-12);   // front-left: ahead is +y, left is -x
  EXPECT_NEAR(c[0][1], 7.0, 1e-12);
  EXPECT_NEAR(c[1][0], 9.0, 1e-12);   // rear-left
  EXPECT_NEAR(c[1][1], 3.0, 1e-12);
  EXPECT_NEAR(c[2][0], 11.0, 1e-12);  // rear-right
  EXPECT_NEAR(c[2][1], 3.0, 1e-12);
  EXPECT_NEAR(c[3][0], 11.0, 1e-12);  // front-right
  EXPECT_NEAR(c[3][1], 7.0, 1e-12);
}

TEST(Snapshot, InterpolatesPositionHeadingAndVelocityAndIsAbsentOutsideItsSpan) {
  PredictedVehicle v{"a", 4.0, 1.6, {{1.0, 0.0, 0.0, 3.0}, {2.0, 10.0, 2.0, -3.0}, {3.0, 30.0, 2.0, -3.0}}, RightOfWay::Unknown, std::nullopt};
  std::size_t cursor = 0;
  EXPECT_FALSE(snapshot_at(v, 0.99, cursor));
  const auto mid = snapshot_at(v, 1.5, cursor);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->box.cx, 5.0, 1e-12);
  EXPECT_NEAR(mid->box.cy, 1.0, 1e-12);
  // 3.0 -> -3.0 rad is a 0.283 rad turn through pi, not 6 rad back through 0.
  EXPECT_NEAR(std::abs(mid->box.heading), kPi, 1e-9);
  EXPECT_NEAR(mid->vx, 10.0, 1e-12);
  EXPECT_NEAR(mid->vy, 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(mid->box.length, 4.0);
  EXPECT_DOUBLE_EQ(mid->box.width, 1.6);
  const auto late = snapshot_at(v, 2.75, cursor);
  ASSERT_TRUE(late);
  EXPECT_NEAR(late->box.cx, 25.0, 1e-12);
  EXPECT_NEAR(late->vx, 20.0, 1e-12);
  const auto back_in_time = snapshot_at(v, 1.25, cursor);  // cursor must recover
  ASSERT_TRUE(back_in_time);
  EXPECT_NEAR(back_in_time->box.cx, 2.5, 1e-12);
  EXPECT_TRUE(snapshot_at(v, 3.0, cursor));
  EXPECT_FALSE(snapshot_at(v, 3.01, cursor));

  const PredictedVehicle single{"b", 5.0, 1.8, {{2.0, 1.0, 1.0, 0.0}}, RightOfWay::Unknown, std::nullopt};
  EXPECT_TRUE(snapshot_at(single, 2.0));
  EXPECT_FALSE(snapshot_at(single, 2.1));
  EXPECT_FALSE(snapshot_at(PredictedVehicle{}, 0.0));
}

TEST(ProjectFootprint, AlignedBoxInTheLaneBlocksItsLength) {
  const LineProjector projector(straight_line(100.0));
  FootprintProjectionOptions options;
  options.corridor_half_width_m = 0.9;
  int hint = -1;
  const auto blocked = project_footprint(projector, {20.0, 0.3, 0.0, 5.0, 1.8}, options, hint);
  ASSERT_TRUE(blocked);
  EXPECT_NEAR(blocked->s_lo, 17.5, 1e-9);
  EXPECT_NEAR(blocked->s_hi, 22.5, 1e-9);
  // Exactly as wide as the corridor and centred: its sides only touch the borders, but
  // its ends cross the corridor.
  const auto centred = project_footprint(projector, {20.0, 0.0, 0.0, 5.0, 1.8}, options, hint);
  ASSERT_TRUE(centred);
  EXPECT_NEAR(centred->s_lo, 17.5, 1e-9);
  EXPECT_NEAR(centred->s_hi, 22.5, 1e-9);
}

TEST(ProjectFootprint, LateralOverlapOfTheRectanglesDecidesNotTheCentreDistance) {
  const LineProjector projector(straight_line(100.0));
  FootprintProjectionOptions options;
  options.corridor_half_width_m = 0.9;
  int hint = -1;
  // Centre 1.79 m off the line: its edge is 0.01 m inside the ego's corridor.
  EXPECT_TRUE(project_footprint(projector, {20.0, 1.79, 0.0, 5.0, 1.8}, options, hint));
  EXPECT_FALSE(project_footprint(projector, {20.0, 1.81, 0.0, 5.0, 1.8}, options, hint));
  EXPECT_FALSE(project_footprint(projector, {20.0, -1.81, 0.0, 5.0, 1.8}, options, hint));
  // Centre 3 m off but turned 45 degrees towards the lane: its front corner is inside.
  const OrientedBox turning{20.0, 3.0, -kPi / 4, 5.0, 1.8};
  const auto blocked = project_footprint(projector, turning, options, hint);
  ASSERT_TRUE(blocked);
  const auto expected = oracle_interval(straight_line(100.0), turning, 0.9);
  ASSERT_TRUE(expected);
  EXPECT_NEAR(blocked->s_lo, expected->s_lo, 0.03);
  EXPECT_NEAR(blocked->s_hi, expected->s_hi, 0.03);
  EXPECT_GT(blocked->s_lo, 20.0);  // only the front part
}

TEST(ProjectFootprint, CrossingBoxBlocksItsWidthOnly) {
  const LineProjector projector(straight_line(100.0));
  FootprintProjectionOptions options;
  int hint = -1;
  const auto across = project_footprint(projector, {30.0, 2.0, kPi / 2, 5.0, 1.8}, options, hint);
  ASSERT_TRUE(across);  // spans y in [-0.5, 4.5]
  EXPECT_NEAR(across->s_lo, 29.1, 1e-9);
  EXPECT_NEAR(across->s_hi, 30.9, 1e-9);
  EXPECT_FALSE(project_footprint(projector, {30.0, 3.45, kPi / 2, 5.0, 1.8}, options, hint));
}

TEST(ProjectFootprint, MatchesTheBruteForceOracleOnBends) {
  const GuideLine arc = circle_arc(15.0, kPi, 8);
  const LineProjector projector(arc);
  FootprintProjectionOptions options;
  options.corridor_half_width_m = 0.9;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(0.4, kPi - 0.4);
  std::uniform_real_distribution<double> offset(-3.5, 3.5);
  std::uniform_real_distribution<double> turn(-kPi, kPi);
  int compared = 0;
  int blocking = 0;
  for (int k = 0; k < 60; ++k) {
    const double phi = angle(rng);
    const double r = 15.0 - offset(rng);
    const OrientedBox box{r * std::sin(phi), 15.0 - r * std::cos(phi), phi + turn(rng), 4.5, 1.8};
    int hint = -1;
    const auto got = project_footprint(projector, box, options, hint);
    const auto expected = oracle_interval(arc, box, 0.9);
    ++compared;
    ASSERT_EQ(got.has_value(), expected.has_value()) << "box " << k;
    if (!got) continue;
    ++blocking;
    EXPECT_NEAR(got->s_lo, expected->s_lo, 0.05) << "box " << k;
    EXPECT_NEAR(got->s_hi, expected->s_hi, 0.05) << "box " << k;
  }
  EXPECT_GT(blocking, 10);
  EXPECT_LT(blocking, compared);
}

TEST(ProjectFootprint, OncomingCarInTheOtherLaneOfATightBendDoesNotBlock) {
  const GuideLine arc = circle_arc(15.0, kPi, 8);
  const LineProjector projector(arc);
  FootprintProjectionOptions options;
  int hint = -1;
  for (double phi = 0.2; phi < kPi - 0.2; phi += 0.05) {
    for (double d : {3.2, -3.2}) {  // inside and outside of the bend
      const double r = 15.0 - d;
      const OrientedBox box{r * std::sin(phi), 15.0 - r * std::cos(phi), phi + kPi, 5.0, 2.0};
      EXPECT_FALSE(project_footprint(projector, box, options, hint)) << "phi " << phi << " d " << d;
    }
  }
}

TEST(ProjectFootprint, BeyondTheLineEndsNothingOrAClampedPart) {
  const LineProjector projector(straight_line(50.0));
  FootprintProjectionOptions options;
  int hint = -1;
  EXPECT_FALSE(project_footprint(projector, {60.0, 0.0, 0.0, 5.0, 1.8}, options, hint));
  EXPECT_FALSE(project_footprint(projector, {-10.0, 0.0, 0.0, 5.0, 1.8}, options, hint));
  const auto straddling = project_footprint(projector, {49.0, 0.0, 0.0, 5.0, 1.8}, options, hint);
  ASSERT_TRUE(straddling);
  EXPECT_NEAR(straddling->s_lo, 46.5, 1e-9);
  EXPECT_NEAR(straddling->s_hi, 50.0, 1e-9);
}

}  // namespace
}  // namespace inlane
