// Knot preparation: dense, irregular SUMO-like polylines -> knots that keep the shape.
#include "planner/knots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "planner/guide_line_smoother.hpp"
#include "tests/fixtures/uturn.hpp"

namespace inlane {
namespace {

// A SUMO-like lane shape of the paper's U-turn: irregular spacing (0.1 m to 12 m),
// duplicated points and colinear runs on the straights.
std::vector<Point2> sumo_like_uturn() {
  const fixtures::BendCentreLine line = fixtures::uturn_line();
  std::mt19937 generator(3);
  std::uniform_real_distribution<double> step(0.1, 1.5);
  std::vector<Point2> points;
  double s = 0.0;
  while (s < line.total_length_m) {
    const fixtures::CentrePoint p = line.at(s);
    points.push_back({p.x, p.y});
    if (points.size() % 7 == 0) points.push_back({p.x, p.y});  // duplicate
    const bool straight = s < line.arc_start_s() - 12.0 || s > line.arc_end_s() + 12.0;
    s += straight && points.size() % 3 == 0 ? 12.0 : step(generator);  // long colinear hops
  }
  const fixtures::CentrePoint end = line.at(line.total_length_m);
  points.push_back({end.x, end.y});
  return points;
}

double distance_to_centre(const fixtures::BendCentreLine& line, const Point2& q) {
  double best = std::numeric_limits<double>::infinity();
  for (double s = 0.0; s <= line.total_length_m; s += 0.01) {
    const fixtures::CentrePoint p = line.at(s);
    best = std::min(best, std::hypot(p.x - q.x, p.y - q.y));
  }
  return best;
}

TEST(Knots, ResamplesADenseUturnToThePapersSeventeenKnots) {
  const auto polyline = sumo_like_uturn();
  KnotSettings settings;
  settings.spacing_m = fixtures::kUturnLengthM / (fixtures::kUturnKnotCount - 1);
  const auto knots = prepare_knots(polyline, settings);
  ASSERT_EQ(static_cast<int>(knots.size()), fixtures::kUturnKnotCount);
  EXPECT_DOUBLE_EQ(knots.front().x, polyline.front().x);
  EXPECT_DOUBLE_EQ(knots.back().y, polyline.back().y);
  const auto line = fixtures::uturn_line();
  for (const Point2& k : knots) EXPECT_LT(distance_to_centre(line, k), 0.02);  // on the shape
  for (std::size_t i = 1; i < knots.size(); ++i) {
    const double gap = std::hypot(knots[i].x - knots[i - 1].x, knots[i].y - knots[i - 1].y);
    EXPECT_GT(gap, 8.5);   // chords of 9.4 m of arc length
    EXPECT_LT(gap, 9.5);
  }
}

TEST(Knots, PreparedSumoShapeSmoothsLikeThePaper) {
  KnotSettings settings;
  settings.spacing_m = 9.375;
  const auto knots = prepare_knots(sumo_like_uturn(), settings);
  const SmoothResult result = smooth_guide_line(knots);
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_NEAR(result.line.kappa(75.0), 0.1, 0.01);  // the middle of the arc
  EXPECT_NEAR(result.line.kappa(20.0), 0.0, 0.005);
  EXPECT_NEAR(result.line.kappa(130.0), 0.0, 0.005);
}

TEST(Knots, KeepsCorners) {
  // An L: 50 m east, then 50 m north; a 10 m spacing must not cut the corner.
  std::vector<Point2> polyline;
  for (double x = 0.0; x <= 50.0; x += 0.5) polyline.push_back({x, 0.0});
  for (double y = 0.5; y <= 50.0; y += 0.5) polyline.push_back({50.0, y});
  KnotSettings settings;
  settings.spacing_m = 10.0;
  const auto knots = prepare_knots(polyline, settings);
  ASSERT_EQ(knots.size(), 11u);
  EXPECT_NEAR(knots[5].x, 50.0, 1e-9);
  EXPECT_NEAR(knots[5].y, 0.0, 1e-9);
}

TEST(Knots, SpacingRoundsToEvenPieces) {
  const std::vector<Point2> polyline = {{0, 0}, {0.1, 0}, {0.1, 0}, {33.0, 0}, {101.0, 0}};
  KnotSettings settings;
  settings.spacing_m = 10.0;
  const auto knots = prepare_knots(polyline, settings);
  ASSERT_EQ(knots.size(), 11u);  // 101 m / 10 m -> 10 pieces of 10.1 m
  for (std::size_t i = 0; i < knots.size(); ++i) EXPECT_NEAR(knots[i].x, 10.1 * i, 1e-9);
  // Shorter than the spacing: just the two ends.
  settings.spacing_m = 500.0;
  EXPECT_EQ(prepare_knots(polyline, settings).size(), 2u);
}

TEST(Knots, WithoutSpacingThePointsAreTheKnots) {
  const std::vector<Point2> polyline = {{0, 0}, {1, 0}, {1, 0}, {2, 1}, {2, 1.0000001}};
  const auto knots = prepare_knots(polyline);
  ASSERT_EQ(knots.size(), 3u);  // duplicates merged, the end point kept exactly
  EXPECT_DOUBLE_EQ(knots[1].x, 1.0);
  EXPECT_DOUBLE_EQ(knots[2].y, 1.0000001);
}

TEST(Knots, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto message = [](const std::vector<Point2>& points, KnotSettings settings = {}) {
    try {
      prepare_knots(points, settings);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({}).find("at least 2 distinct"), std::string::npos);
  EXPECT_NE(message({{1, 1}}).find("at least 2 distinct"), std::string::npos);
  EXPECT_NE(message({{1, 1}, {1, 1}, {1, 1}}).find("zero length"), std::string::npos);
  EXPECT_NE(message({{0, 0}, {nan, 1}}).find("point 1"), std::string::npos);
  EXPECT_NE(message({{0, 0}, {1, std::numeric_limits<double>::infinity()}}).find("point 1"), std::string::npos);
  KnotSettings zero;
  zero.spacing_m = 0.0;
  EXPECT_NE(message({{0, 0}, {1, 0}}, zero).find("spacing"), std::string::npos);
  KnotSettings negative;
  negative.spacing_m = -3.0;
  EXPECT_NE(message({{0, 0}, {1, 0}}, negative).find("spacing"), std::string::npos);
  EXPECT_EQ(validate_polyline({{0, 0}, {1, 0}}), "");
}

}  // namespace
}  // namespace inlane
