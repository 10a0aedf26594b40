// sim/sweep/seed_stats: mean, sd, min/max and the Student-t confidence interval.
#include "sim/sweep/seed_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace inlane::sim {
namespace {

// Student t density with `dof` degrees of freedom.
double t_density(double t, int dof) {
  const double n = dof;
  return std::exp(std::lgamma((n + 1) / 2) - std::lgamma(n / 2)) / std::sqrt(n * M_PI) *
         std::pow(1 + t * t / n, -(n + 1) / 2);
}

// P(0 <= T <= x), composite Simpson with many panels (the density is smooth).
double t_mass_from_zero(double x, int dof) {
  constexpr int kPanels = 20000;
  const double h = x / kPanels;
  double sum = t_density(0, dof) + t_density(x, dof);
  for (int i = 1; i < kPanels; ++i) sum += (i % 2 == 1 ? 4 : 2) * t_density(i * h, dof);
  return sum * h / 3;
}

TEST(SeedStats, HandComputedFiveValues) {
  // 2, 4, 4, 5, 10: mean 5, squares 9+1+1+0+25 = 36, sd = sqrt(36/4) = 3,
  // half width t(0.975, 4) * 3 / sqrt(5) = 2.7764 * 1.341641 = 3.72493.
  const SeedStats s = seed_stats({2, 4, 4, 5, 10});
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_DOUBLE_EQ(s.sd, 3.0);
  EXPECT_DOUBLE_EQ(s.min, 2.0);
  EXPECT_DOUBLE_EQ(s.max, 10.0);
  EXPECT_NEAR(s.ci_low, 5.0 - 3.72493, 1e-4);
  EXPECT_NEAR(s.ci_high, 5.0 + 3.72493, 1e-4);
}

TEST(SeedStats, MissingValuesAreLeftOutAndSmallSamplesHaveNoSpread) {
  const SeedStats two = seed_stats({1.0, NAN, 3.0, INFINITY});
  EXPECT_EQ(two.n, 2);
  EXPECT_DOUBLE_EQ(two.mean, 2.0);
  EXPECT_DOUBLE_EQ(two.sd, std::sqrt(2.0));
  EXPECT_NEAR(two.ci_high - two.mean, 12.7062 * std::sqrt(2.0) / std::sqrt(2.0), 1e-9);
  const SeedStats one = seed_stats({7.0});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.sd, 0.0);
  EXPECT_DOUBLE_EQ(one.ci_low, 7.0);
  const SeedStats none = seed_stats({NAN});
  EXPECT_EQ(none.n, 0);
  EXPECT_DOUBLE_EQ(none.mean, 0.0);
}

TEST(SeedStats, IdenticalSeedsGiveAZeroWidthInterval) {
  const SeedStats s = seed_stats({4.25, 4.25, 4.25});
  EXPECT_DOUBLE_EQ(s.sd, 0.0);
  EXPECT_DOUBLE_EQ(s.ci_low, 4.25);
  EXPECT_DOUBLE_EQ(s.ci_high, 4.25);
}

// The table holds 97.5 % quantiles: the t density integrates to 0.475 between 0 and them.
TEST(TQuantile, TableEntriesAreTheQuantilesOfTheDensity) {
  for (const int dof : {1, 2, 3, 4, 5, 7, 9, 10, 15, 19, 20, 25, 29, 30, 40, 60, 120})
    EXPECT_NEAR(t_mass_from_zero(t_quantile_975(dof), dof), 0.475, 2e-5) << "dof " << dof;
}

TEST(TQuantile, InterpolatedOnesAreCloseAndFallTowardTheNormal) {
  for (const int dof : {35, 50, 80, 99, 200, 1000})
    EXPECT_NEAR(t_mass_from_zero(t_quantile_975(dof), dof), 0.475, 5e-5) << "dof " << dof;
  for (int dof = 1; dof < 2000; ++dof) EXPECT_GT(t_quantile_975(dof), t_quantile_975(dof + 1)) << "dof " << dof;
  EXPECT_GT(t_quantile_975(100000), 1.9600);
  EXPECT_NEAR(t_quantile_975(100000), 1.9600, 1e-3);
  EXPECT_THROW(t_quantile_975(0), std::invalid_argument);
}

}  // namespace
}  // namespace inlane::sim
