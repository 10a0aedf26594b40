// GuideLine: construction checks, evaluate across knots, projection (U-turn safe).
#include "planner/geometry/guide_line.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "planner/smoothing/guide_line_smoother.hpp"
#include "tests/fixtures/uturn.hpp"
#include "tests/support/guide_lines.hpp"

namespace inlane {
namespace {

using test_lines::chained_line;
using test_lines::circle_arc;
using test_lines::hairpin_line;

constexpr double kPi = 3.14159265358979323846;

// Straight 20 m, one segment turning 180 deg over 30 m (kappa 0 at both ends), straight back.
GuideLine hairpin() {
  return hairpin_line(20.0, 30.0);
}

TEST(GuideLine, StraightLine) {
  const GuideLine line({{1.0, 2.0, 0.5, 0.0, 0.0}, {1.0 + 10 * std::cos(0.5), 2.0 + 10 * std::sin(0.5), 0.5, 0.0, 0.0}},
                       {10.0});
  EXPECT_DOUBLE_EQ(line.length(), 10.0);
  const GuidePoint p = line.evaluate(4.0);
  EXPECT_NEAR(p.x, 1.0 + 4 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(p.y, 2.0 + 4 * std::sin(0.5), 1e-12);
  EXPECT_EQ(p.kappa, 0.0);
  EXPECT_EQ(line.curvature(7.0).d2kappa, 0.0);
  // Clamped outside [0, length].
  EXPECT_DOUBLE_EQ(line.evaluate(-3.0).s, 0.0);
  EXPECT_DOUBLE_EQ(line.evaluate(99.0).s, 10.0);
}

TEST(GuideLine, CircleArcMatchesTheCircle) {
  const double radius = 20.0;
  const GuideLine line = circle_arc(radius, 1.5 * kPi, 6);
  EXPECT_NEAR(line.length(), radius * 1.5 * kPi, 1e-12);
  EXPECT_LT(line.max_joint_gap(), 1e-10);
  for (double s = 0.0; s <= line.length(); s += 0.77) {
    const GuidePoint p = line.evaluate(s);
    const double phi = s / radius;
    EXPECT_NEAR(p.x, radius * std::sin(phi), 1e-9);
    EXPECT_NEAR(p.y, radius * (1.0 - std::cos(phi)), 1e-9);
    EXPECT_NEAR(p.theta, phi, 1e-12);  // unwrapped: goes past pi without jumping
    EXPECT_NEAR(p.kappa, 1.0 / radius, 1e-12);
    EXPECT_NEAR(p.dkappa, 0.0, 1e-12);
  }
}

TEST(GuideLine, ContinuousAcrossKnots) {
  const GuideLine line = hairpin();
  for (double knot : line.knot_s()) {
    const GuidePoint before = line.evaluate(knot - 1e-7);
    const GuidePoint after = line.evaluate(knot + 1e-7);
    EXPECT_NEAR(before.x, after.x, 1e-6);
    EXPECT_NEAR(before.y, after.y, 1e-6);
    EXPECT_NEAR(before.theta, after.theta, 1e-6);
    EXPECT_NEAR(before.kappa, after.kappa, 1e-6);
    EXPECT_NEAR(before.dkappa, after.dkappa, 1e-5);
  }
}

TEST(GuideLine, SampleEndsExactlyAtTheEnd) {
  const GuideLine line = hairpin();
  const auto points = line.sample(0.5);
  EXPECT_DOUBLE_EQ(points.front().s, 0.0);
  EXPECT_DOUBLE_EQ(points.back().s, line.length());
  for (std::size_t k = 1; k < points.size(); ++k) EXPECT_LE(points[k].s - points[k - 1].s, 0.5 + 1e-12);
  EXPECT_EQ(circle_arc(10.0, 1.0, 2).sample(3.0).size(), 5u);  // 0, 3, 6, 9, 10
  EXPECT_THROW(line.sample(0.0), std::invalid_argument);
}

TEST(GuideLine, ProjectRecoversFrenetCoordinates) {
  const double radius = 20.0;
  const GuideLine line = circle_arc(radius, 1.5 * kPi, 6);
  for (double s : {0.5, 9.0, 31.0, 52.0, 80.0}) {
    for (double d : {-3.0, 0.0, 2.5}) {
      // Left of a left-turning arc is towards the centre (0, radius).
      const double phi = s / radius;
      const double x = (radius - d) * std::sin(phi);
      const double y = radius - (radius - d) * std::cos(phi);
      const FrenetPoint f = line.project(x, y);
      EXPECT_NEAR(f.s, s, 1e-7) << "s=" << s << " d=" << d;
      EXPECT_NEAR(f.d, d, 1e-7) << "s=" << s << " d=" << d;
      const FrenetPoint tracked = line.project(x, y, s + 3.0);
      EXPECT_NEAR(tracked.s, s, 1e-7);
    }
  }
}

TEST(GuideLine, ProjectAgreesWithBruteForce) {
  const GuideLine line = hairpin();
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> coordinate(-10.0, 40.0);
  const auto dense = line.sample(0.002);
  for (int trial = 0; trial < 200; ++trial) {
    const double x = coordinate(generator);
    const double y = coordinate(generator);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : dense) best = std::min(best, std::hypot(p.x - x, p.y - y));
    const FrenetPoint f = line.project(x, y);
    const GuidePoint foot = line.evaluate(f.s);
    EXPECT_LE(std::hypot(foot.x - x, foot.y - y), best + 1e-9) << x << "," << y;
  }
}

TEST(GuideLine, HintKeepsAUturnOnItsLeg) {
  const GuideLine line = hairpin();
  // The legs: y = 0 for s in [0, 20]; the return leg at y = width, heading -x.
  const double width = line.evaluate(line.length()).y;
  ASSERT_GT(width, 5.0);
  const double return_leg_start_x = line.evaluate(50.0).x;
  // A point just nearer the return leg, above s = 10 of the first leg.
  const double x = 10.0;
  const double y = 0.5 * width + 0.4;
  const FrenetPoint global = line.project(x, y);
  EXPECT_GT(global.s, 50.0);  // the nearest point is on the return leg
  EXPECT_NEAR(global.s, 50.0 + (return_leg_start_x - x), 1e-6);
  const FrenetPoint tracked = line.project(x, y, 9.0);
  EXPECT_NEAR(tracked.s, 10.0, 1e-6);
  EXPECT_NEAR(tracked.d, y, 1e-6);
}

TEST(GuideLine, TrackingOnTheSmoothedPaperUturnNeverJumpsLegs) {
  const SmoothResult smoothed = smooth_guide_line(fixtures::uturn_knots());
  ASSERT_TRUE(smoothed.ok());
  const GuideLine& line = smoothed.line;
  // Drive the first leg 11 m to the left of it: nearer the return leg (20 m away) than
  // to the first, so only the hint keeps the projection where the car is.
  double hint = 0.0;
  for (double s = 5.0; s < 50.0; s += 0.5) {
    const GuidePoint p = line.evaluate(s);
    const double x = p.x - 11.0 * std::sin(p.theta);
    const double y = p.y + 11.0 * std::cos(p.theta);
    const FrenetPoint tracked = line.project(x, y, hint);
    EXPECT_NEAR(tracked.s, s, 1e-6);
    EXPECT_NEAR(tracked.d, 11.0, 1e-6);
    hint = tracked.s;
    EXPECT_GT(line.project(x, y).s, 90.0);  // globally nearest: the other leg
  }
}

TEST(GuideLine, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(GuideLine({{0, 0, 0, 0, 0}}, {}), std::invalid_argument);
  EXPECT_THROW(GuideLine({{0, 0, 0, 0, 0}, {1, 0, 0, 0, 0}}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(GuideLine({{0, 0, 0, 0, 0}, {1, 0, 0, 0, 0}}, {0.0}), std::invalid_argument);
  EXPECT_THROW(GuideLine({{0, nan, 0, 0, 0}, {1, 0, 0, 0, 0}}, {1.0}), std::invalid_argument);
  EXPECT_THROW(GuideLine({{0, 0, 0, 0, 0}, {1, 0, 0, 0, 0}}, {nan}), std::invalid_argument);
  try {
    GuideLine({{0, 0, 0, 0, 0}, {1, 0, 0, 0, 0}}, {-1.0});
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("segment_lengths[0]"), std::string::npos) << e.what();
  }
  const GuideLine empty;
  EXPECT_TRUE(empty.empty());
  EXPECT_THROW(empty.evaluate(0.0), std::logic_error);
}

}  // namespace
}  // namespace inlane
