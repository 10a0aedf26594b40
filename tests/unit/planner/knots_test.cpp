// Knot preparation: dense, irregular SUMO-like polylines -> knots that keep the shape.
#include "planner/geometry/knots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "planner/smoothing/guide_line_smoother.hpp"
#include "planner/geometry/lane_curvature.hpp"
#include "tests/fixtures/arc_road.hpp"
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

// The loop's knot settings (sim/control/phase_one_builder.cpp): 8 m, denser where the lane turns.
KnotSettings curvature_knots() {
  KnotSettings settings;
  settings.spacing_m = 8.0;
  settings.max_turn_per_knot_rad = 0.15;
  settings.min_spacing_m = 1.0;
  settings.round_coarse_arcs = true;
  return settings;
}

// A road with a left arc of radius 10 m turning by turn_rad between two 40 m straights,
// drawn as OSM does: one vertex per straight's end and the arc cut into `chords` chords.
std::vector<Point2> coarse_arc(double turn_rad, int chords) {
  const double radius = 10.0, straight = 40.0, arc = radius * turn_rad;
  const fixtures::ArcRoad road({{straight, 0.0}, {arc, 1.0 / radius}, {straight, 0.0}});
  std::vector<Point2> points;
  for (int k = 0; k <= chords; ++k) {
    const auto p = road.at(straight + arc * k / chords);
    points.push_back({p.x, p.y});
  }
  const auto end = road.at(road.length());
  points.insert(points.begin(), Point2{0.0, 0.0});
  points.push_back({end.x, end.y});
  return points;
}

struct ArcCheck {
  double peak_kappa = 0.0;          // on the whole guide line
  double worst_inside_error = 0.0;  // |kappa - 0.1| on the middle half of the arc
  double worst_vertex_offset = 0.0;  // of the lane's vertices from the guide line
};

ArcCheck smooth_and_check(const std::vector<Point2>& lane, double arc_begin_s, double arc_end_s) {
  const SmoothResult result = smooth_guide_line(prepare_knots(lane, curvature_knots()));
  EXPECT_TRUE(result.ok()) << result.message;
  EXPECT_LE(result.max_deviation_m, 0.1 + 1e-6);  // the paper's bound stays
  ArcCheck check;
  const GuideLine& line = result.line;
  for (double s = 0.0; s <= line.length(); s += 0.05) check.peak_kappa = std::max(check.peak_kappa, std::abs(line.kappa(s)));
  const double quarter = 0.25 * (arc_end_s - arc_begin_s);
  for (double s = arc_begin_s + quarter; s <= arc_end_s - quarter; s += 0.05)
    check.worst_inside_error = std::max(check.worst_inside_error, std::abs(line.kappa(s) - 0.1));
  for (const Point2& p : lane) check.worst_vertex_offset = std::max(check.worst_vertex_offset, std::abs(line.project(p.x, p.y).d));
  return check;
}

TEST(Knots, CoarseArcOf108DegreesGivesTheRoadsCurvature) {
  // 108 degrees of radius 10 m in two chords of 9.08 m (issue 11: knots 9 m apart gave a
  // peak of 0.112).
  const double turn = 108.0 * 3.14159265358979323846 / 180.0;
  const ArcCheck check = smooth_and_check(coarse_arc(turn, 2), 40.0, 40.0 + 10.0 * turn);
  EXPECT_NEAR(check.peak_kappa, 0.1, 0.005);
  EXPECT_LT(check.worst_inside_error, 0.005);
  EXPECT_LT(check.worst_vertex_offset, 0.1 + 1e-6);
}

TEST(Knots, CoarseUturnGivesTheRoadsCurvature) {
  // A 10 m U-turn drawn by four chords of 45 degrees (7.65 m).
  const double turn = 3.14159265358979323846;
  const ArcCheck check = smooth_and_check(coarse_arc(turn, 4), 40.0, 40.0 + 10.0 * turn);
  EXPECT_NEAR(check.peak_kappa, 0.1, 0.005);
  EXPECT_LT(check.worst_inside_error, 0.005);
  EXPECT_LT(check.worst_vertex_offset, 0.1 + 1e-6);
}

TEST(Knots, DenseUturnTracksTheArcWithCurvatureKnots) {
  // The SUMO-like dense U-turn: with 8 m knots the guide line's curvature ramps down
  // metres before the lane's; knots by curvature keep it on the road's 0.1 in the arc.
  const auto line = fixtures::uturn_line();
  const ArcCheck check = smooth_and_check(sumo_like_uturn(), line.arc_start_s(), line.arc_end_s());
  // The road's curvature jumps from 0 to 0.1 at the arc's ends; a C2 line within 0.1 m of
  // knots 1.5 m apart overshoots there by a few per cent (0.1053 here), not inside.
  EXPECT_NEAR(check.peak_kappa, 0.1, 0.006);
  EXPECT_LT(check.worst_inside_error, 0.005);
}

TEST(Knots, CurvatureKnotsAreDenseInTheArcOnlyAndCornersStay) {
  const auto knots = prepare_knots(sumo_like_uturn(), curvature_knots());
  const auto line = fixtures::uturn_line();
  int in_arc = 0;
  for (const Point2& k : knots) {
    const auto nearest = line.at(line.arc_start_s() + 15.0);  // the arc's middle
    if (std::hypot(k.x - nearest.x, k.y - nearest.y) < 10.0) ++in_arc;
  }
  EXPECT_GE(in_arc, 10);  // 1.5 m apart in the arc (0.15 rad at radius 10), 8 m on the straights
  EXPECT_LE(knots.size(), 60u);
  // The L keeps its corner with the curvature settings too (a single turn, no arc).
  std::vector<Point2> l_shape = {{0, 0}, {50, 0}, {50, 50}};
  const auto corner = prepare_knots(l_shape, curvature_knots());
  bool kept = false;
  for (const Point2& k : corner) kept = kept || (std::abs(k.x - 50.0) < 1e-9 && std::abs(k.y) < 1e-9);
  EXPECT_TRUE(kept);
}

// Two lanes of a straight road whose joint steps back: the second lane starts 3 cm
// behind (and 1 cm beside) the first one's end, as Braunschweig's 166445406_1 ->
// 166445405_1 does. The knots must go forward and the guide line stay straight.
TEST(Knots, LaneJointThatStepsBackIsNoCorner) {
  for (const double beside : {0.0, 0.01}) {
    std::vector<Point2> lane;
    for (double x = 0.0; x <= 100.0; x += 12.5) lane.push_back({x, 0.0});
    for (double x = 99.97; x <= 200.0; x += 20.0) lane.push_back({x, beside});
    lane.push_back({200.0, beside});
    const std::vector<Point2> knots = prepare_knots(lane, curvature_knots());
    for (std::size_t i = 1; i < knots.size(); ++i) {
      EXPECT_GT(knots[i].x - knots[i - 1].x, 0.5) << "knot " << i << " beside " << beside;
    }
    const SmoothResult result = smooth_guide_line(knots);
    ASSERT_TRUE(result.ok()) << result.message;
    double peak = 0.0;
    for (double s = 0.0; s <= result.line.length(); s += 0.05) peak = std::max(peak, std::abs(result.line.kappa(s)));
    EXPECT_LT(peak, 1e-3) << "beside " << beside;
  }
}

TEST(Knots, DropBacktracksKeepsTurnsAndLongReversals) {
  // A reversal next to a 0.2 m segment goes; a hairpin of short segments turning 60
  // degrees each stays; a reversal between two long segments (a U-turn's apex drawn
  // coarsely) stays.
  const std::vector<Point2> joint = {{0, 0}, {10, 0}, {9.8, 0}, {20, 0}};
  const std::vector<Point2> cleaned = drop_backtracks(joint, 1.0);
  ASSERT_EQ(cleaned.size(), 3u);
  EXPECT_DOUBLE_EQ(cleaned[1].x, 9.8);
  std::vector<Point2> hairpin = {{-10, 0}};
  for (int k = 0; k <= 3; ++k) hairpin.push_back({0.5 * std::sin(k * M_PI / 3), 0.5 - 0.5 * std::cos(k * M_PI / 3)});
  hairpin.push_back({-10, 1});
  EXPECT_EQ(drop_backtracks(hairpin, 1.0).size(), hairpin.size());
  const std::vector<Point2> apex = {{0, 0}, {10, 0}, {0, 2}};
  EXPECT_EQ(drop_backtracks(apex, 1.0).size(), 3u);
}

TEST(Knots, RefinedCoarseArcLiesOnTheCircleAndStraightsStayStraight) {
  const auto lane = coarse_arc(3.14159265358979323846, 4);
  const auto refined = refine_coarse_arcs(lane);
  EXPECT_GT(refined.size(), lane.size() + 8);
  for (const Point2& p : refined) {
    if (p.x < 0.0 || p.y < 0.0) continue;
    const double r = std::hypot(p.x - 40.0, p.y - 10.0);  // circle centre (40, 10)
    if (p.x > 40.0) EXPECT_NEAR(r, 10.0, 1e-6) << p.x << ", " << p.y;  // on the arc
    else EXPECT_TRUE(std::abs(p.y) < 1e-9 || std::abs(p.y - 20.0) < 1e-9) << p.x << ", " << p.y;
  }
  // A single corner between straights is not an arc: nothing inserted.
  EXPECT_EQ(refine_coarse_arcs({{0, 0}, {30, 0}, {60, 5}, {90, 5}}).size(), 4u);
}

TEST(Knots, RefinedPiecesAreShortOnALongChord) {
  // a10kw's 240042212_3: a gentle bend drawn by two vertices 97.7 m apart (turning 4.0
  // and 3.5 degrees). Pieces by turn alone (0.08 rad) put one point mid-chord that turned
  // 0.065 rad, a corner Phase I rounded to kappa 0.005 (car203, P = 0.1: 2.04 m/s^2);
  // pieces of at most 4 m turn by a few milliradians each.
  const std::vector<Point2> lane = {{1873.01, 2289.54}, {1811.27, 2322.75}, {1728.62, 2374.91}, {1648.15, 2432.78}};
  const auto refined = refine_coarse_arcs(lane);
  ASSERT_GE(refined.size(), lane.size() + 24);
  EXPECT_DOUBLE_EQ(refined.front().x, lane.front().x);
  EXPECT_DOUBLE_EQ(refined.back().y, lane.back().y);
  for (std::size_t i = 1; i + 1 < refined.size(); ++i) {
    const Point2 &a = refined[i - 1], &b = refined[i], &c = refined[i + 1];
    if (std::hypot(b.x - a.x, b.y - a.y) > 50.0 || std::hypot(c.x - b.x, c.y - b.y) > 50.0) continue;  // the straights' ends
    const double turn = std::remainder(std::atan2(c.y - b.y, c.x - b.x) - std::atan2(b.y - a.y, b.x - a.x), 2 * M_PI);
    EXPECT_LT(std::abs(turn), 0.01) << i;
    EXPECT_LE(std::hypot(c.x - b.x, c.y - b.y), 4.0 + 1e-9) << i;
  }
}

// A path cut just past a lane joint that turns (a10kw pre578's third build: 0.25 m past
// a 36-degree joint) or that starts just before one: the corner is no knot, so no knot
// interval is shorter than min_spacing_m would allow and Phase I solves as on any road
// (with the 0.25 m interval the stagewise solver and Ipopt ran out of iterations and the
// retry's point looped along the whole line).
TEST(Knots, ACornerNextToThePathsEndIsChordedOver) {
  const double turn = 36.0 * M_PI / 180.0, stub = 0.25;
  std::vector<Point2> ending;
  for (double x = 0.0; x <= 200.0; x += 20.0) ending.push_back({x, 0.0});
  ending.push_back({200.0 + stub * std::cos(turn), stub * std::sin(turn)});
  std::vector<Point2> starting = {{-stub * std::cos(turn), -stub * std::sin(turn)}};
  for (double x = 0.0; x <= 200.0; x += 20.0) starting.push_back({x, 0.0});
  KnotSettings settings;
  settings.spacing_m = 8.0;
  settings.max_turn_per_knot_rad = 0.15;
  settings.min_spacing_m = 1.0;
  settings.round_coarse_arcs = true;
  for (const auto* road : {&ending, &starting}) {
    const std::vector<Point2> knots = prepare_knots(*road, settings);
    for (std::size_t i = 1; i < knots.size(); ++i)
      ASSERT_GT(std::hypot(knots[i].x - knots[i - 1].x, knots[i].y - knots[i - 1].y), 0.5) << i;
    EXPECT_EQ(knots.front().x, road->front().x);  // the ends stay where they are
    EXPECT_EQ(knots.back().x, road->back().x);
    SmootherSettings smoother;
    smoother.solver = SmootherSolver::Stagewise;
    const SmoothResult result = smooth_guide_line(knots, smoother);
    EXPECT_EQ(result.status, SmoothStatus::Solved) << result.message;
    double most = 0.0;
    for (double s = 0.0; s < result.line.length(); s += 0.25) most = std::max(most, std::abs(result.line.kappa(s)));
    EXPECT_LT(most, 0.2);  // the chord turns 36 degrees within a few knot intervals
  }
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
