// LineProjector: the path-time graph's fast Frenet projection, against the exact
// circle and GuideLine::project, along a U-turn with a hint, and past the line's ends.
#include "planner/geometry/line_projector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include "tests/support/guide_lines.hpp"


namespace inlane {
namespace {

using test_lines::circle_arc;
using test_lines::hairpin_line;
using test_lines::straight_line;

constexpr double kPi = 3.14159265358979323846;

TEST(LineProjector, IsExactOnAStraightLineAndExtrapolatesPastTheEnds) {
  const LineProjector projector(straight_line(100.0));
  int hint = -1;
  const LineFoot f = projector.project(42.3, -1.7, hint);
  EXPECT_NEAR(f.s, 42.3, 1e-9);
  EXPECT_NEAR(f.d, -1.7, 1e-9);
  EXPECT_NEAR(f.theta, 0.0, 1e-12);
  const LineFoot before = projector.project(-3.0, 0.5, hint);
  EXPECT_NEAR(before.s, -3.0, 1e-9);
  EXPECT_NEAR(before.d, 0.5, 1e-9);
  const LineFoot after = projector.project(104.0, 0.0, hint);
  EXPECT_NEAR(after.s, 104.0, 1e-9);
}

TEST(LineProjector, MatchesTheCircleAndGuideLineProjectOnBends) {
  const double radius = 12.0;
  const GuideLine arc = circle_arc(radius, kPi, 6);  // a hairpin
  const LineProjector projector(arc);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0.05, kPi - 0.05);
  std::uniform_real_distribution<double> offset(-5.0, 5.0);
  int hint = -1;
  for (int k = 0; k < 300; ++k) {
    const double phi = angle(rng);
    const double d = offset(rng);
    const double r = radius - d;  // left of the line is towards the centre
    const double x = r * std::sin(phi);
    const double y = radius - r * std::cos(phi);
    const LineFoot f = projector.project(x, y, hint);
    EXPECT_NEAR(f.s, radius * phi, 2e-3) << "phi " << phi << " d " << d;
    EXPECT_NEAR(f.d, d, 2e-3);
    EXPECT_NEAR(f.theta, phi, 2e-3);
    const FrenetPoint exact = arc.project(x, y, f.s);
    EXPECT_NEAR(f.s, exact.s, 5e-3);
    EXPECT_NEAR(f.d, exact.d, 5e-3);
  }
}

TEST(LineProjector, FollowsAHintAlongAUTurnWithoutJumpingLegs) {
  // Straight 30 m, a 180-degree turn over 20 m (kappa 0 at both ends), straight 30 m
  // back: the legs are 8.15 m apart. A point 5.5 m left of the outbound leg is 2.65 m
  // from the return leg: tracked from the outbound leg, it must stay there.
  const GuideLine line = hairpin_line(30.0, 20.0);
  const double gap = line.knots()[2].y;
  ASSERT_NEAR(gap, 8.15, 0.01);
  const LineProjector projector(line);
  int hint = -1;
  projector.project(5.0, 0.0, hint);  // start on the outbound leg
  for (double x = 5.0; x < 25.0; x += 0.5) {
    const LineFoot f = projector.project(x, 5.5, hint);
    EXPECT_NEAR(f.s, x, 1e-6);
    EXPECT_NEAR(f.d, 5.5, 1e-6);
  }
  // A global start finds the nearer return leg: s runs backwards along it.
  int fresh = -1;
  const LineFoot global = projector.project(10.0, 5.5, fresh);
  EXPECT_NEAR(global.s, 30.0 + 20.0 + 20.0, 1e-3);
  EXPECT_NEAR(global.d, gap - 5.5, 1e-3);  // left of the return leg (heading -x)
}

TEST(LineProjector, RejectsAnEmptyLine) {
  EXPECT_THROW(LineProjector(GuideLine{}), std::invalid_argument);
  EXPECT_THROW(LineProjector(std::vector<GuidePoint>{{0, 0, 0, 0, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(LineProjector(std::vector<GuidePoint>{{1, 0, 0, 0, 0, 0}, {1, 1, 0, 0, 0, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace inlane
