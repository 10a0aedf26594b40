// Lane curvature as SUMO draws it (a vertex's turn over its half segments) and the
// smooth envelope Phase II plans with.
#include "planner/geometry/lane_curvature.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/geometry/curvature_envelope.hpp"

namespace inlane {
namespace {

constexpr double kPi = 3.14159265358979323846;

// count + 1 points on a left circle of radius r, chord angle step apart.
std::vector<Point2> circle_points(double r, double step_rad, int count) {
  std::vector<Point2> p;
  for (int i = 0; i <= count; ++i) p.push_back({r * std::sin(i * step_rad), r - r * std::cos(i * step_rad)});
  return p;
}

TEST(LaneCurvatureTest, PointsOnACircleGiveItsCurvatureOverTheInteriorSpans) {
  const double r = 10.0, step = 0.2;  // chords 2 m, 5 cm from the arc: all kept
  const auto spans = polyline_curvature(circle_points(r, step, 20));
  ASSERT_EQ(spans.size(), 19u);
  const double chord = 2.0 * r * std::sin(step / 2.0);
  for (size_t i = 0; i < spans.size(); ++i) {
    EXPECT_NEAR(spans[i].kappa, step / chord, 1e-9);  // turn / half-sum of the chords
    EXPECT_NEAR(spans[i].kappa, 1.0 / r, 1e-3);
    EXPECT_NEAR(spans[i].s_begin_m, (i + 0.5) * chord, 1e-9);
    if (i > 0) {
      EXPECT_DOUBLE_EQ(spans[i].s_begin_m, spans[i - 1].s_end_m);  // they tile
    }
  }
  EXPECT_NEAR(curvature_at(spans, 5.0), 1.0 / r, 1e-3);
  EXPECT_EQ(curvature_at(spans, 0.2), 0.0);   // first half segment: the lane's end vertex
  EXPECT_EQ(curvature_at(spans, 100.0), 0.0);  // beyond the line
}

TEST(LaneCurvatureTest, CentimetreRoundingOfADenseShapeIsNotReadAsCurvature) {
  // A radius 100 m bend drawn every 1 m, rounded to 1 cm as SUMO writes net files: raw
  // vertex turns are +-0.02 rad of noise on a true 0.01 rad.
  std::vector<Point2> p;
  for (int i = 0; i <= 100; ++i) {
    const double a = i * 0.01;
    p.push_back({std::round(100.0 * 100.0 * std::sin(a)) / 100.0, std::round(100.0 * (100.0 - 100.0 * std::cos(a))) / 100.0});
  }
  const auto spans = polyline_curvature(p);
  ASSERT_GE(spans.size(), 10u);
  for (const auto& span : spans) EXPECT_NEAR(span.kappa, 0.01, 0.004) << span.s_begin_m;
  // Without the tolerance the noise is what one reads.
  double worst = 0.0;
  for (const auto& span : polyline_curvature(p, 0.05, 0.0)) worst = std::max(worst, std::abs(span.kappa - 0.01));
  EXPECT_GT(worst, 0.005);
}

TEST(LaneCurvatureTest, ATurnIsSpreadOverItsHalfSegmentsWithItsSign) {
  // 90 degrees right between a 10 m and a 2 m segment: kappa = -(pi/2) / 6 on [5, 11].
  const auto spans = polyline_curvature({{0, 0}, {10, 0}, {10, -2}});
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_NEAR(spans[0].kappa, -kPi / 2.0 / 6.0, 1e-12);
  EXPECT_NEAR(spans[0].s_begin_m, 5.0, 1e-12);
  EXPECT_NEAR(spans[0].s_end_m, 11.0, 1e-12);
  EXPECT_NEAR(curvature_at(spans, 10.9), spans[0].kappa, 1e-12);
  EXPECT_EQ(curvature_at(spans, 4.9), 0.0);
}

TEST(LaneCurvatureTest, ARepeatedJointPointDoesNotReadAsASharpTurn) {
  // Two lanes meet at (10, 0); the second repeats it 1 cm off. Without merging the 1 cm
  // segment would turn by ~90 degrees twice within 1 cm.
  const auto spans = polyline_curvature({{0, 0}, {10, 0}, {10.0, 0.01}, {20, 0.01}});
  for (const auto& span : spans) EXPECT_LT(std::abs(span.kappa), 0.01) << span.s_begin_m;
  EXPECT_TRUE(polyline_curvature({{0, 0}, {5, 0}, {10, 0}}).empty());
  // A cut point on the 10 m segment does not shorten the turn's span.
  const auto cut = polyline_curvature({{0, 0}, {4, 0}, {10, 0}, {10, -2}});
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_NEAR(cut[0].kappa, -kPi / 2.0 / 6.0, 1e-12);
  EXPECT_TRUE(polyline_curvature({{0, 0}, {5, 0}}).empty());
}

// A smooth guide curvature with all derivatives (closed form).
CurvatureJet guide_wave(double s) {
  return {0.05 * std::sin(0.2 * s), 0.01 * std::cos(0.2 * s), -0.002 * std::sin(0.2 * s)};
}

TEST(CurvatureEnvelopeTest, BoundsGuideAndLaneCurvatureWithinTheWindow) {
  const std::vector<CurvatureSpan> lanes = {{20.0, 21.0, -0.3}, {21.0, 26.0, 0.12}, {60.0, 60.4, 0.5}};
  const CurvatureEnvelopeOptions options;  // window 2, step 0.5: covered s +- 1.5
  const CurvatureEnvelope env(guide_wave, 100.0, lanes, options);
  const double reach = options.window_m - options.step_m;
  for (double s = 0.0; s <= 100.0; s += 0.05) {
    double need = 0.0;
    for (double q = s - reach; q <= s + reach; q += 0.01) {
      need = std::max(need, std::abs(guide_wave(std::clamp(q, 0.0, 100.0)).kappa) - 1e-3);  // sampled at 0.1 m
      need = std::max(need, std::abs(curvature_at(lanes, q)));
    }
    ASSERT_GE(env(s).kappa, need) << "s = " << s;
  }
  // And it is not much more than that: away from the lane spans, within the window's max.
  EXPECT_LT(env(45.0).kappa, 0.0501);
  EXPECT_NEAR(env(20.5).kappa, 0.3, 1e-12);
  EXPECT_NEAR(env(60.2).kappa, 0.5, 1e-12);
  EXPECT_LT(env(64.0).kappa, 0.06);  // a short sharp vertex does not spread beyond the window
}

TEST(CurvatureEnvelopeTest, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> where(-2.0, 82.0);
  const std::vector<CurvatureSpan> lanes = {{10.0, 13.0, 0.2}, {13.0, 14.0, -0.4}, {30.0, 45.0, 0.09}};
  const CurvatureEnvelope env(guide_wave, 80.0, lanes);
  const double h = 1e-6;
  for (int trial = 0; trial < 400; ++trial) {
    const double s = where(rng);
    const CurvatureJet c = env(s);
    EXPECT_NEAR(c.dkappa, (env(s + h).kappa - env(s - h).kappa) / (2 * h), 1e-5 * (1 + std::abs(c.dkappa))) << s;
    EXPECT_NEAR(c.d2kappa, (env(s + h).dkappa - env(s - h).dkappa) / (2 * h), 1e-4 * (1 + std::abs(c.d2kappa))) << s;
  }
  // C1 and C2 across a node (values of both sides agree).
  const double node = 12.0 * env.step_m() * 2.0;
  EXPECT_NEAR(env(node - 1e-9).dkappa, env(node + 1e-9).dkappa, 1e-6);
  EXPECT_NEAR(env(node - 1e-9).d2kappa, env(node + 1e-9).d2kappa, 1e-5);
}

TEST(CurvatureEnvelopeTest, RejectsBadOptions) {
  CurvatureEnvelopeOptions bad;
  bad.window_m = 0.2;  // below the step: nodes would miss what lies between them
  EXPECT_THROW(CurvatureEnvelope(guide_wave, 10.0, {}, bad), std::invalid_argument);
  EXPECT_THROW(CurvatureEnvelope(guide_wave, 0.0, {}), std::invalid_argument);
  EXPECT_THROW(CurvatureEnvelope(guide_wave, 10.0, {{1.0, NAN, 0.1}}), std::invalid_argument);
}

}  // namespace
}  // namespace inlane
