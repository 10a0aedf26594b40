// Phase I on the stagewise interior point (SmootherSolver::Stagewise, as the closed loop's
// phase_one_builder runs it) gives Ipopt's line: the paper's U-turn and 108 deg bend,
// and 1 km of SUMO's OSM town lanes (the CSV phase_one_bench reads), free and pinned.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "planner/geometry/knots.hpp"
#include "planner/smoothing/guide_line_smoother.hpp"
#include "sim/control/phase_one_builder.hpp"
#include "sim/io/knots_csv.hpp"
#include "tests/fixtures/uturn.hpp"

namespace inlane {
namespace {

// Both run the same algorithm to the same tolerances (the same iteration counts: 8, 12,
// 20, 18). Measured: objective within 7e-10 relative, knots within 8e-9 m, curvature
// within 2e-9 1/m; the tolerances leave about 100x, far below what a line could show
// (the deviation bound is 0.1 m).
constexpr double kObjectiveRel = 1e-7;
constexpr double kKnotM = 1e-6;
constexpr double kKappaPerM = 1e-6;

void expect_same_line(const std::vector<Point2>& knots, const std::optional<SmootherStartPose>& start = std::nullopt) {
  const SmoothResult ipopt = smooth_guide_line(knots, SmootherSettings{}, start);
  SmootherSettings settings;
  settings.solver = SmootherSolver::Stagewise;
  const SmoothResult stagewise = smooth_guide_line(knots, settings, start);
  ASSERT_EQ(ipopt.status, SmoothStatus::Solved) << ipopt.message;
  ASSERT_EQ(ipopt.solver, SolverKind::Ipopt);
  ASSERT_EQ(stagewise.status, SmoothStatus::Solved) << stagewise.message;
  ASSERT_EQ(stagewise.solver, SolverKind::Stagewise);  // not Ipopt behind it
  EXPECT_LE(stagewise.max_deviation_m, fixtures::kMaxDeviationM + 1e-6);
  EXPECT_NEAR(stagewise.max_deviation_m, ipopt.max_deviation_m, kKnotM);
  EXPECT_LT(stagewise.line.max_joint_gap(), 1e-6);
  EXPECT_NEAR(stagewise.objective, ipopt.objective, kObjectiveRel * std::abs(ipopt.objective));
  const std::vector<GuideKnot>& a = stagewise.line.knots();
  const std::vector<GuideKnot>& b = ipopt.line.knots();
  ASSERT_EQ(a.size(), b.size());
  double worst_knot = 0.0, worst_kappa = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst_knot = std::max(worst_knot, std::hypot(a[i].x - b[i].x, a[i].y - b[i].y));
  const double length = std::min(stagewise.line.length(), ipopt.line.length());
  for (double s = 0.0; s <= length; s += 0.25)
    worst_kappa = std::max(worst_kappa, std::abs(stagewise.line.kappa(s) - ipopt.line.kappa(s)));
  EXPECT_LT(worst_knot, kKnotM);
  EXPECT_LT(worst_kappa, kKappaPerM);
  EXPECT_NEAR(stagewise.line.length(), ipopt.line.length(), kKnotM);
  std::printf("iterations stagewise %d ipopt %d; objective rel %.2e, knots %.2e m, kappa %.2e 1/m\n",
              stagewise.iterations, ipopt.iterations, std::abs(stagewise.objective / ipopt.objective - 1.0),
              worst_knot, worst_kappa);
}

// The closed loop's knots (phase_one_builder.cpp's settings).
std::vector<Point2> builder_knots(const std::vector<Point2>& lanes) {
  const sim::PhaseOneOptions options;
  KnotSettings knots;
  knots.spacing_m = options.knot_spacing_m;
  knots.max_turn_per_knot_rad = options.knot_max_turn_rad;
  knots.min_spacing_m = options.knot_min_spacing_m;
  knots.round_coarse_arcs = true;
  return prepare_knots(lanes, knots);
}

TEST(SmootherStagewise, PaperUturnMatchesIpopt) { expect_same_line(fixtures::uturn_knots()); }

TEST(SmootherStagewise, Paper108DegreeBendMatchesIpopt) { expect_same_line(fixtures::bend108_knots()); }

TEST(SmootherStagewise, OsmRouteMatchesIpopt) {
  expect_same_line(builder_knots(sim::read_knots_csv(INLANE_OSM_LANES_CSV)));
}

// A rebuild pinned to a pose on the first line, 100 m on (as the tracker pins one).
TEST(SmootherStagewise, OsmRoutePinnedMatchesIpopt) {
  const std::vector<Point2> knots = builder_knots(sim::read_knots_csv(INLANE_OSM_LANES_CSV));
  const SmoothResult first = smooth_guide_line(knots);
  ASSERT_TRUE(first.ok());
  std::size_t k = 0;
  while (k + 3 < knots.size() && first.line.knot_s()[k] < 100.0) ++k;
  const GuidePoint g = first.line.evaluate(first.line.knot_s()[k] - 2.0);
  std::vector<Point2> rest{{g.x, g.y}};
  rest.insert(rest.end(), knots.begin() + static_cast<long>(k), knots.end());
  expect_same_line(rest, SmootherStartPose{g.x, g.y, g.theta, g.kappa, g.dkappa});
}

}  // namespace
}  // namespace inlane
