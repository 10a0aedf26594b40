// Phase I smoother: exact derivatives, the paper's U-turn (Ipopt and SLSQP), other shapes.
#include "planner/smoothing/guide_line_smoother.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "tests/fixtures/arc_road.hpp"
#include "tests/fixtures/uturn.hpp"
#include "tests/support/derivative_check.hpp"

namespace inlane {
namespace {

constexpr double kPi = fixtures::kPi;

// Initial point moved off the guess and random multipliers, so every term is exercised.
void expect_exact_derivatives(const SmootherProblem& problem, std::uint32_t seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> x(problem.num_variables());
  problem.initial_point(x.data());
  const SmootherLayout& layout = problem.layout();
  for (int i = 0; i < layout.knots; ++i) {
    x[layout.theta(i)] += 0.05 * unit(generator);
    x[layout.kappa(i)] += 0.02 * unit(generator);
    x[layout.dkappa(i)] += 0.01 * unit(generator);
    x[layout.x(i)] += 0.05 * unit(generator);
    x[layout.y(i)] += 0.05 * unit(generator);
  }
  for (int i = 0; i < layout.segments(); ++i) x[layout.ds(i)] *= 1.0 + 0.05 * unit(generator);
  std::vector<double> lambda(problem.num_constraints());
  for (double& l : lambda) l = unit(generator);
  const auto check = testing::check_derivatives(problem, x, lambda, 0.7);
  EXPECT_LT(check.gradient.worst_error, 1e-6) << check.gradient.where;
  EXPECT_LT(check.jacobian.worst_error, 1e-6) << check.jacobian.where;
  EXPECT_LT(check.hessian.worst_error, 1e-5) << check.hessian.where;
}

TEST(SmootherProblem, DerivativesMatchFiniteDifferences) {
  SmootherWeights weights;
  weights.d2kappa = 3.0;  // exercise the optional term too
  const SmootherProblem problem(fixtures::uturn_knots(), fixtures::kMaxDeviationM, weights);
  expect_exact_derivatives(problem, 1);
  const SmootherProblem pinned(fixtures::bend108_knots(), 0.2, weights, SmootherStartPose{0.01, -0.02, 0.03, 0.001, 0.0002});
  expect_exact_derivatives(pinned, 2);
}

TEST(SmootherProblem, SparsityIsBandedAndGrowsLinearly) {
  auto pattern_of = [](int knots) {
    std::vector<Point2> points;
    for (int i = 0; i < knots; ++i) points.push_back({10.0 * i, 0.5 * std::sin(0.3 * i)});
    const SmootherProblem problem(points, 0.1, SmootherWeights{});
    const SparsityPattern& jacobian = problem.jacobian_pattern();
    const SparsityPattern& hessian = problem.hessian_pattern();
    int bandwidth = 0;
    std::set<std::pair<int, int>> seen;
    for (int k = 0; k < hessian.nonzeros(); ++k) {
      EXPECT_GE(hessian.rows[k], hessian.cols[k]);  // lower triangle
      EXPECT_TRUE(seen.insert({hessian.rows[k], hessian.cols[k]}).second) << "duplicate Hessian entry";
      bandwidth = std::max(bandwidth, hessian.rows[k] - hessian.cols[k]);
    }
    EXPECT_EQ(jacobian.nonzeros(), 18 * (knots - 1) + 2 * knots);  // 9 per continuity row, 2 per disc
    EXPECT_LE(bandwidth, 2 * SmootherLayout::kPerKnot);  // a segment couples neighbouring knots only
    return hessian.nonzeros();
  };
  // A fixed number of Hessian entries per segment: 50 more segments add twice what 25 add.
  const int h26 = pattern_of(26);
  const int h51 = pattern_of(51);
  const int h101 = pattern_of(101);
  EXPECT_EQ(h101 - h51, 2 * (h51 - h26));
}

// Ipopt's checker perturbs the start by up to 10 in every variable, which for headings
// and curvatures is absurd (the objective reaches 1e7 and forward differences lose three
// digits to rounding). Bounds near the start keep its random point realistic.
class NearStart : public NlpProblem {
 public:
  NearStart(const NlpProblem& inner, double radius) : inner_(inner), radius_(radius) {}
  int num_variables() const override { return inner_.num_variables(); }
  int num_constraints() const override { return inner_.num_constraints(); }
  void variable_bounds(double* lower, double* upper) const override {
    std::vector<double> x(num_variables());
    inner_.initial_point(x.data());
    for (int v = 0; v < num_variables(); ++v) {
      lower[v] = x[v] - radius_;
      upper[v] = x[v] + radius_;
    }
  }
  void constraint_bounds(double* lower, double* upper) const override { inner_.constraint_bounds(lower, upper); }
  void initial_point(double* x) const override { inner_.initial_point(x); }
  double objective(const double* x) const override { return inner_.objective(x); }
  void objective_gradient(const double* x, double* g) const override { inner_.objective_gradient(x, g); }
  void constraints(const double* x, double* g) const override { inner_.constraints(x, g); }
  const SparsityPattern& jacobian_pattern() const override { return inner_.jacobian_pattern(); }
  void jacobian_values(const double* x, double* v) const override { inner_.jacobian_values(x, v); }
  const SparsityPattern& hessian_pattern() const override { return inner_.hessian_pattern(); }
  void hessian_values(const double* x, double sigma, const double* lambda, double* v) const override {
    inner_.hessian_values(x, sigma, lambda, v);
  }

 private:
  const NlpProblem& inner_;
  double radius_;
};

TEST(SmootherProblem, IpoptDerivativeCheckerFindsNoErrors) {
  const SmootherProblem problem(fixtures::uturn_knots(), fixtures::kMaxDeviationM, SmootherWeights{});
  const DerivativeCheckReport report = ipopt_derivative_check(NearStart(problem, 0.05));
  EXPECT_EQ(report.errors, 0) << report.output;
}

// Checks every smoothed line must pass, whatever its shape.
void expect_valid_line(const SmoothResult& result, const std::vector<Point2>& input, double max_deviation_m) {
  ASSERT_TRUE(result.ok()) << to_string(result.status) << ": " << result.message;
  const GuideLine& line = result.line;
  ASSERT_EQ(line.knots().size(), input.size());
  for (std::size_t i = 0; i < input.size(); ++i)
    EXPECT_LE(std::hypot(line.knots()[i].x - input[i].x, line.knots()[i].y - input[i].y), max_deviation_m + 1e-6)
        << "knot " << i;
  EXPECT_LE(result.max_deviation_m, max_deviation_m + 1e-6);
  EXPECT_LT(line.max_joint_gap(), 1e-6);
  // kappa and dkappa continuous at the knots (evaluate switches segment there).
  for (std::size_t k = 1; k + 1 < line.knot_s().size(); ++k) {
    const double s = line.knot_s()[k];
    const CurvatureJet before = line.curvature(s - 1e-7);
    const CurvatureJet after = line.curvature(s + 1e-7);
    EXPECT_NEAR(before.kappa, after.kappa, 1e-6) << "knot " << k;
    EXPECT_NEAR(before.dkappa, after.dkappa, 1e-5) << "knot " << k;
  }
  // Positions from integrating theta (composite Simpson, independent of the quadrature
  // used inside) agree with evaluate()'s x, y.
  const double h = 0.01;
  double x = line.evaluate(0.0).x;
  double y = line.evaluate(0.0).y;
  double worst = 0.0;
  for (double s = 0.0; s + h <= line.length() + 1e-12; s += h) {
    const double t0 = line.evaluate(s).theta;
    const double tm = line.evaluate(s + 0.5 * h).theta;
    const double t1 = line.evaluate(s + h).theta;
    x += h / 6.0 * (std::cos(t0) + 4.0 * std::cos(tm) + std::cos(t1));
    y += h / 6.0 * (std::sin(t0) + 4.0 * std::sin(tm) + std::sin(t1));
    const GuidePoint p = line.evaluate(s + h);
    worst = std::max(worst, std::hypot(p.x - x, p.y - y));
  }
  EXPECT_LT(worst, 1e-4) << "integrated theta drifts from x, y";
  for (const GuidePoint& p : line.sample(0.5))
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta) && std::isfinite(p.kappa) &&
                std::isfinite(p.dkappa));
}

using fixtures::CentrePoint;

// Nearest arc length on an exact centre line (dense search, for classifying samples).
template <typename Line>
double centre_s(const Line& line, double length_m, double x, double y) {
  double best_s = 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (double s = 0.0; s <= length_m; s += 0.02) {
    const CentrePoint p = line.at(s);
    const double d = std::hypot(p.x - x, p.y - y);
    if (d < best) {
      best = d;
      best_s = s;
    }
  }
  return best_s;
}

// The paper's acceptance on a bend: |kappa| within 10% of 1/R on the arc and below 0.02
// on the straights, both at least kTransitionMarginM from an arc end (a C2 line cannot
// jump from 0 to 1/R; within 0.1 m of the knots it ramps over a few metres).
constexpr double kTransitionMarginM = 5.0;
void expect_bend_curvature(const GuideLine& line, const fixtures::BendCentreLine& centre,
                           double arc_tolerance = 0.1, double sample_step_m = 0.25) {
  const double arc_kappa = 1.0 / centre.radius_m;
  int arc_samples = 0;
  int straight_samples = 0;
  for (const GuidePoint& p : line.sample(sample_step_m)) {
    const double s = centre_s(centre, centre.total_length_m, p.x, p.y);
    if (s > centre.arc_start_s() + kTransitionMarginM && s < centre.arc_end_s() - kTransitionMarginM) {
      EXPECT_NEAR(p.kappa, arc_kappa, arc_tolerance * arc_kappa) << "arc at s=" << p.s;
      ++arc_samples;
    } else if (s < centre.arc_start_s() - kTransitionMarginM || s > centre.arc_end_s() + kTransitionMarginM) {
      EXPECT_LT(std::abs(p.kappa), 0.02) << "straight at s=" << p.s;
      ++straight_samples;
    }
  }
  EXPECT_GT(arc_samples * sample_step_m, 5.0);
  EXPECT_GT(straight_samples * sample_step_m, 25.0);
}

TEST(Smoother, PaperUturnWithIpopt) {
  const auto knots = fixtures::uturn_knots();
  const SmoothResult result = smooth_guide_line(knots);
  EXPECT_EQ(result.status, SmoothStatus::Solved);
  EXPECT_EQ(result.solver, SolverKind::Ipopt);
  EXPECT_GT(result.iterations, 0);
  EXPECT_GT(result.solve_ms, 0.0);
  expect_valid_line(result, knots, fixtures::kMaxDeviationM);
  expect_bend_curvature(result.line, fixtures::uturn_line());
  // Headings unwrapped: from about 0 to about pi, never a 2 pi jump.
  EXPECT_NEAR(result.line.evaluate(0.0).theta, 0.0, 0.05);
  EXPECT_NEAR(result.line.evaluate(result.line.length()).theta, kPi, 0.05);
  EXPECT_NEAR(result.line.length(), fixtures::kUturnLengthM, 1.0);
}

TEST(Smoother, PaperUturnWithSlsqp) {
  const auto knots = fixtures::uturn_knots();
  SmootherSettings settings;
  settings.solver = SmootherSolver::Slsqp;
  const SmoothResult result = smooth_guide_line(knots, settings);
  EXPECT_EQ(result.status, SmoothStatus::Solved);
  EXPECT_EQ(result.solver, SolverKind::Slsqp);
  ASSERT_EQ(result.attempts.size(), 1u);
  expect_valid_line(result, knots, fixtures::kMaxDeviationM);
  expect_bend_curvature(result.line, fixtures::uturn_line());
  // Same problem, same optimum as Ipopt's (to the solvers' tolerances).
  const SmoothResult ipopt = smooth_guide_line(knots);
  for (double s = 0.0; s < result.line.length(); s += 5.0)
    EXPECT_NEAR(result.line.kappa(s), ipopt.line.kappa(s), 2e-3) << "s=" << s;
}

TEST(Smoother, Paper108DegreeBend) {
  const auto knots = fixtures::bend108_knots();
  const SmoothResult result = smooth_guide_line(knots);
  EXPECT_EQ(result.status, SmoothStatus::Solved);
  expect_valid_line(result, knots, fixtures::kMaxDeviationM);
  expect_bend_curvature(result.line, fixtures::bend108_line());
  EXPECT_NEAR(result.line.evaluate(result.line.length()).theta, fixtures::kBend108TurnRad, 0.05);
}

// The fixed seed is the paper's case; other seeds must solve too. Over 50 seeds the
// worst arc curvature error was 11.5% (U-turn) and 10.2% (108 deg), hence 15% here.
TEST(Smoother, RandomisedBendsAllSolve) {
  for (std::uint32_t seed = 100; seed < 110; ++seed) {
    for (const auto& centre : {fixtures::uturn_line(), fixtures::bend108_line()}) {
      const auto knots = fixtures::perturbed(fixtures::exact_knots(centre), fixtures::kKnotNoiseM, seed);
      const SmoothResult result = smooth_guide_line(knots);
      EXPECT_EQ(result.status, SmoothStatus::Solved) << "seed " << seed;
      EXPECT_LE(result.iterations, 20) << "seed " << seed;
      expect_valid_line(result, knots, fixtures::kMaxDeviationM);
      expect_bend_curvature(result.line, centre, 0.15, 1.0);
    }
  }
}

TEST(Smoother, RetriesIpoptWithTheMonotoneBarrier) {
  const auto knots = fixtures::uturn_knots();
  SmootherSettings settings;
  settings.ipopt.max_iterations = 1;  // the first run cannot converge in one iteration
  const SmoothResult result = smooth_guide_line(knots, settings);
  EXPECT_EQ(result.status, SmoothStatus::SolvedByFallback);
  EXPECT_EQ(result.solver, SolverKind::Ipopt);
  ASSERT_EQ(result.attempts.size(), 2u);
  EXPECT_FALSE(result.attempts[0].success);
  EXPECT_TRUE(result.attempts[1].success);
  expect_valid_line(result, knots, fixtures::kMaxDeviationM);
}

TEST(Smoother, FallsBackToSlsqpWhenIpoptFails) {
  const auto knots = fixtures::uturn_knots();
  SmootherSettings settings;
  settings.ipopt.max_iterations = 1;  // Ipopt cannot converge in one iteration
  settings.ipopt_retry->max_iterations = 1;
  const SmoothResult result = smooth_guide_line(knots, settings);
  EXPECT_EQ(result.status, SmoothStatus::SolvedByFallback);
  EXPECT_EQ(result.solver, SolverKind::Slsqp);
  ASSERT_EQ(result.attempts.size(), 3u);
  EXPECT_EQ(result.attempts[0].solver, SolverKind::Ipopt);
  EXPECT_FALSE(result.attempts[0].success);
  EXPECT_FALSE(result.attempts[1].success);
  EXPECT_EQ(result.attempts[2].solver, SolverKind::Slsqp);
  expect_valid_line(result, knots, fixtures::kMaxDeviationM);
}

TEST(Smoother, SparseKnotsSmoothLikeDenseOnes) {
  // A 500 m radius with knots 100 m apart, and 1 km radius... 5 km with knots 1 km apart:
  // the solver frame (smoother_frame.hpp) makes both look like the paper's spacing.
  for (const double spacing : {100.0, 1000.0}) {
    const double radius = 5.0 * spacing;
    const fixtures::ArcRoad road({{11 * spacing, 1.0 / radius}});
    const auto knots = road.knots(12);
    const SmoothResult result = smooth_guide_line(knots);
    EXPECT_EQ(result.status, SmoothStatus::Solved) << "spacing " << spacing << ": " << result.message;
    expect_valid_line(result, knots, 0.1);
    for (double s = spacing; s < result.line.length() - spacing; s += spacing / 7)
      EXPECT_NEAR(result.line.kappa(s), 1.0 / radius, 0.02 / radius) << "spacing " << spacing << " s " << s;
  }
}

TEST(Smoother, ReportsWhenNoSolverConverges) {
  SmootherSettings settings;
  settings.ipopt.max_iterations = 1;
  settings.ipopt_retry.reset();
  settings.fallback_to_slsqp = false;
  const SmoothResult result = smooth_guide_line(fixtures::uturn_knots(), settings);
  EXPECT_EQ(result.status, SmoothStatus::NotConverged);
  EXPECT_NE(result.message.find("ipopt"), std::string::npos) << result.message;
  EXPECT_FALSE(result.line.empty());  // the least-bad line, flagged, never nothing
  for (const GuidePoint& p : result.line.sample(1.0)) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.kappa));
}

TEST(Smoother, StraightLineHasZeroCurvature) {
  const fixtures::ArcRoad road({{120.0, 0.0}}, 0.7);
  const auto knots = road.knots(13);
  const SmoothResult result = smooth_guide_line(knots);
  expect_valid_line(result, knots, 0.1);
  for (const GuidePoint& p : result.line.sample(0.5)) {
    EXPECT_NEAR(p.kappa, 0.0, 1e-6);
    EXPECT_NEAR(p.theta, 0.7, 1e-6);
  }
}

TEST(Smoother, SBends) {
  const double radius = 25.0;
  const fixtures::ArcRoad road({{20.0, 0.0}, {radius * kPi / 2, 1.0 / radius}, {radius * kPi / 2, -1.0 / radius}, {20.0, 0.0}});
  const auto knots = fixtures::perturbed(road.knots(21));
  const SmoothResult result = smooth_guide_line(knots);
  expect_valid_line(result, knots, 0.1);
  // Left then right, each near 1/R in its middle; the heading comes back to 0.
  const double left_mid = 20.0 + radius * kPi / 4;
  const double right_mid = 20.0 + 3 * radius * kPi / 4;
  EXPECT_NEAR(result.line.kappa(left_mid), 1.0 / radius, 0.15 / radius);
  EXPECT_NEAR(result.line.kappa(right_mid), -1.0 / radius, 0.15 / radius);
  EXPECT_NEAR(result.line.evaluate(result.line.length()).theta, 0.0, 0.05);
}

TEST(Smoother, FullCircleKeepsHeadingUnwrapped) {
  const double radius = 20.0;
  const fixtures::ArcRoad road({{2 * kPi * radius, 1.0 / radius}});
  auto knots = fixtures::perturbed(road.knots(17));
  const SmoothResult result = smooth_guide_line(knots);
  expect_valid_line(result, knots, 0.1);
  // About one full turn (the free ends may straighten a little within their discs).
  EXPECT_NEAR(result.line.evaluate(result.line.length()).theta - result.line.evaluate(0.0).theta, 2 * kPi, 0.1);
  for (double s = 10.0; s < result.line.length() - 10.0; s += 1.0)
    EXPECT_NEAR(result.line.kappa(s), 1.0 / radius, 0.1 / radius) << "s=" << s;
  // Headings increase monotonically: never a jump by 2 pi.
  double previous = result.line.evaluate(0.0).theta;
  for (const GuidePoint& p : result.line.sample(0.5)) {
    EXPECT_GE(p.theta, previous - 1e-9);
    previous = p.theta;
  }
}

TEST(Smoother, RoadOfSeveralKilometres) {
  // 5 km: straights and bends of radius 60 m to 400 m both ways, knots every 10 m.
  std::vector<fixtures::ArcPiece> pieces;
  const double radii[] = {60.0, 400.0, -120.0, 200.0, -80.0, 300.0, -60.0, 150.0};
  for (int k = 0; k < 16; ++k) {
    pieces.push_back({200.0, 0.0});
    pieces.push_back({112.5, 1.0 / radii[k % 8]});
  }
  const fixtures::ArcRoad road(pieces);
  ASSERT_NEAR(road.length(), 5000.0, 1e-9);
  const auto knots = fixtures::perturbed(road.knots(501));
  const SmoothResult result = smooth_guide_line(knots);
  EXPECT_EQ(result.status, SmoothStatus::Solved);
  expect_valid_line(result, knots, 0.1);
  EXPECT_NEAR(result.line.length(), road.length(), 2.0);
  // Away from the transitions the curvature follows the road.
  for (double s = 0.0; s < road.length(); s += 7.0) {
    const double in_piece = std::fmod(s, 312.5);
    if (in_piece < 10.0 || (in_piece > 190.0 && in_piece < 210.0) || in_piece > 302.5) continue;
    const double expected = in_piece < 200.0 ? 0.0 : 1.0 / radii[static_cast<int>(s / 312.5) % 8];
    const GuidePoint p = result.line.evaluate(result.line.project(road.at(s).x, road.at(s).y, s).s);
    EXPECT_NEAR(p.kappa, expected, 0.004) << "road s=" << s;
  }
}

// The road of RoadOfSeveralKilometres, first n knots (10 m apart).
std::vector<Point2> long_road_knots(int n) {
  std::vector<fixtures::ArcPiece> pieces;
  const double radii[] = {60.0, 400.0, -120.0, 200.0, -80.0, 300.0, -60.0, 150.0};
  for (int k = 0; k < 16; ++k) {
    pieces.push_back({200.0, 0.0});
    pieces.push_back({112.5, 1.0 / radii[k % 8]});
  }
  auto knots = fixtures::perturbed(fixtures::ArcRoad(pieces).knots(501));
  knots.resize(n);
  return knots;
}

TEST(Smoother, SlsqpSolvesLongInputsInWindowsJoinedC2) {
  const auto knots = long_road_knots(101);  // 1 km: one dense SLSQP solve would take minutes
  SmootherSettings settings;
  settings.solver = SmootherSolver::Slsqp;
  const SmoothResult result = smooth_guide_line(knots, settings);
  EXPECT_EQ(result.status, SmoothStatus::Solved) << result.message;
  EXPECT_EQ(result.solver, SolverKind::Slsqp);
  ASSERT_EQ(result.attempts.size(), 1u);
  EXPECT_GT(result.attempts[0].windows, 4);
  expect_valid_line(result, knots, 0.1);  // includes kappa, dkappa continuity at every knot
  // Close to Ipopt's single solve (the windows see a shorter road ahead).
  const SmoothResult ipopt = smooth_guide_line(knots);
  ASSERT_TRUE(ipopt.ok());
  for (double s = 0.0; s < result.line.length(); s += 5.0)
    EXPECT_NEAR(result.line.kappa(s), ipopt.line.kappa(s), 2e-3) << "s=" << s;
}

TEST(Smoother, StartPoseWithDkappaJoinsC2) {
  const SmootherStartPose pose{0.0, 0.0, 0.02, 0.001, -0.0002};
  const SmoothResult result = smooth_guide_line(fixtures::uturn_knots(), {}, pose);
  ASSERT_TRUE(result.ok()) << result.message;
  const CurvatureJet jet = result.line.curvature(0.0);
  EXPECT_NEAR(jet.kappa, 0.001, 1e-12);
  EXPECT_NEAR(jet.dkappa, -0.0002, 1e-12);
}

TEST(Smoother, StartPosePinsTheFirstKnot) {
  auto knots = fixtures::uturn_knots();
  const SmootherStartPose pose{0.3, -0.2, 0.05, 0.0, std::nullopt};
  const SmoothResult result = smooth_guide_line(knots, {}, pose);
  ASSERT_TRUE(result.ok()) << result.message;
  const GuidePoint start = result.line.evaluate(0.0);
  EXPECT_NEAR(start.x, pose.x, 1e-9);
  EXPECT_NEAR(start.y, pose.y, 1e-9);
  EXPECT_NEAR(start.theta, pose.theta, 1e-9);
  EXPECT_NEAR(start.kappa, 0.0, 1e-9);
  EXPECT_LT(result.line.max_joint_gap(), 1e-6);
  for (std::size_t i = 1; i < knots.size(); ++i)
    EXPECT_LE(std::hypot(result.line.knots()[i].x - knots[i].x, result.line.knots()[i].y - knots[i].y), 0.1 + 1e-6);
  // A pose heading given on another branch of the angle keeps it (no 2 pi jump).
  const SmoothResult wrapped = smooth_guide_line(knots, {}, SmootherStartPose{0.3, -0.2, 0.05 + 2 * kPi, 0.0, std::nullopt});
  ASSERT_TRUE(wrapped.ok()) << wrapped.message;
  EXPECT_NEAR(wrapped.line.evaluate(wrapped.line.length()).theta, 3 * kPi, 0.05);
}

TEST(Smoother, FarAwayCoordinatesGiveTheSameLine) {
  auto knots = fixtures::uturn_knots();
  for (Point2& p : knots) {
    p.x += 4.5e5;  // UTM-like offsets
    p.y += 5.4e6;
  }
  const SmoothResult far = smooth_guide_line(knots);
  const SmoothResult near = smooth_guide_line(fixtures::uturn_knots());
  ASSERT_TRUE(far.ok() && near.ok());
  EXPECT_NEAR(far.line.length(), near.line.length(), 1e-5);
  EXPECT_NEAR(far.line.kappa(75.0), near.line.kappa(75.0), 1e-5);
}

TEST(Smoother, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto rejected = [](const std::vector<Point2>& knots, const SmootherSettings& settings, const std::string& needle) {
    const SmoothResult result = smooth_guide_line(knots, settings);
    EXPECT_EQ(result.status, SmoothStatus::ErrorInvalidInput);
    EXPECT_TRUE(result.line.empty());
    EXPECT_NE(result.message.find(needle), std::string::npos) << result.message;
  };
  rejected({}, {}, "at least 2");
  rejected({{1.0, 2.0}}, {}, "at least 2");
  rejected({{0.0, 0.0}, {nan, 1.0}, {2.0, 0.0}}, {}, "knots[1]");
  rejected({{0.0, 0.0}, {1.0, inf}}, {}, "knots[1]");
  rejected({{3.0, 3.0}, {3.0, 3.0}}, {}, "coincides");
  SmootherSettings zero_deviation;
  zero_deviation.max_deviation_m = 0.0;
  rejected(fixtures::uturn_knots(), zero_deviation, "max_deviation_m");
  SmootherSettings negative_weight;
  negative_weight.weights.dkappa = -1.0;
  rejected(fixtures::uturn_knots(), negative_weight, "weights.dkappa");
  SmootherSettings no_points;
  no_points.weights.internal_points = 0;
  rejected(fixtures::uturn_knots(), no_points, "internal_points");
}

}  // namespace
}  // namespace inlane
