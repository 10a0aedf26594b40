// The randomised batch in ctest: the generator's roads are what it says (finite, radii
// within 5-1000 m, deterministic per seed), and 1 000 seeded cases (2 000 plans, cold and
// warm) give no NaN, no wrong-sized trajectory and no unflagged violation of any limit.
// The >= 100 000-case run: tests/bench/random_batch_bench.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "tests/reliability/random_batch.hpp"

namespace inlane::reliability {
namespace {

TEST(RandomRoads, AreFiniteContinuousAndWithinTheirRadii) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    std::mt19937_64 rng(seed);
    const RandomRoad road = random_road(rng);
    ASSERT_GT(road.line.length(), 1000.0) << road.describe;
    EXPECT_GE(road.min_radius_m, 5.0) << road.describe;
    EXPECT_LE(road.line.max_joint_gap(), 1e-6) << road.describe;
    double max_kappa = 0.0;
    for (const GuidePoint& p : road.line.sample(0.5)) {
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.kappa)) << road.describe;
      max_kappa = std::max(max_kappa, std::abs(p.kappa));
    }
    // A quintic spiral overshoots a linear ramp a little; never towards a radius below 3 m.
    EXPECT_LE(max_kappa, 1.0 / 3.0) << road.describe;
  }
}

TEST(RandomRoads, HaveEveryKindOfPiece) {
  int hairpins = 0, s_bends = 0, tight = 0, wide = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const BatchCase c = random_batch_case(seed);
    hairpins += c.road.describe.find("hairpin") != std::string::npos;
    s_bends += c.road.describe.find("S-bend") != std::string::npos;
    tight += c.road.min_radius_m < 10.0;
    wide += c.road.describe.find("arc r 9") != std::string::npos || c.road.describe.find("arc r 8") != std::string::npos;
  }
  EXPECT_GT(hairpins, 50);
  EXPECT_GT(s_bends, 30);
  EXPECT_GT(tight, 20);
  EXPECT_GT(wide, 5);
}

TEST(RandomBatch, SameSeedSameCase) {
  const BatchCase a = random_batch_case(77), b = random_batch_case(77);
  EXPECT_EQ(a.describe, b.describe);
  EXPECT_EQ(a.road.line.length(), b.road.line.length());
  EXPECT_NE(random_batch_case(78).describe, a.describe);
}

void expect_clean(const BatchTally& tally) {
  std::cout << tally.summary() << '\n';
  for (const std::string& f : tally.failures) ADD_FAILURE() << f;
  for (const std::string& f : tally.under_reported_examples) std::cout << "under-reported: " << f << '\n';
  EXPECT_EQ(tally.non_finite, 0);
  EXPECT_EQ(tally.wrong_size, 0);
  EXPECT_EQ(tally.unflagged_violations, 0) << "worst " << tally.worst_unflagged << ": " << tally.worst_unflagged_case;
  EXPECT_EQ(tally.invalid, 0);
  EXPECT_GT(tally.plans, tally.cases);  // the replans ran too
  EXPECT_GT(tally.kept_limits, tally.plans / 2);
}

// INLANE_BATCH_SEEDS=6991,7331 [INLANE_BATCH_RUNG=ipopt]: those cases alone, for a look at
// what the large run (tests/bench/random_batch_bench) reported.
TEST(RandomBatch, SeedsFromTheEnvironment) {
  const char* seeds = std::getenv("INLANE_BATCH_SEEDS");
  if (seeds == nullptr) GTEST_SKIP() << "INLANE_BATCH_SEEDS not set";
  const char* rung = std::getenv("INLANE_BATCH_RUNG");
  const FirstRung first = rung != nullptr && std::string(rung) == "ipopt" ? FirstRung::Ipopt : FirstRung::Stagewise;
  BatchTally tally;
  std::stringstream in(seeds);
  for (std::string seed; std::getline(in, seed, ',');) run_batch_case(std::stoull(seed), first, tally);
  std::cout << tally.summary() << '\n';
  for (const std::string& f : tally.failures) std::cout << "failure: " << f << '\n';
}

// Seed 1937 (stagewise first, the 100 000-case run's one unflagged violation): the
// softened replan's slack ate the a_c margin and 9.7e-5 m/s^2 of the limit itself, below
// the old flag's 1e-4 slack tolerance. Flagged now by the limit rows alone (1e-6), apart
// from the continuity residuals (planner/speed/speed_plan_violation.hpp).
TEST(RandomBatch, Seed1937ReplanOverTheLateralLimitIsFlagged) {
  BatchTally tally;
  run_batch_case(1937, FirstRung::Stagewise, tally);
  std::cout << tally.summary() << '\n';
  EXPECT_EQ(tally.plans, 2);
  EXPECT_EQ(tally.unflagged_violations, 0) << "worst " << tally.worst_unflagged << ": " << tally.worst_unflagged_case;
  EXPECT_EQ(tally.unflagged_only_at_start, 0);  // its cold plan's start is over a_c,max too
  EXPECT_EQ(tally.under_reported, 0);
}

TEST(RandomBatch, ThousandCasesIpoptFirst) { expect_clean(run_batch(1, 500, FirstRung::Ipopt)); }
TEST(RandomBatch, ThousandCasesStagewiseFirst) { expect_clean(run_batch(100001, 500, FirstRung::Stagewise)); }

}  // namespace
}  // namespace inlane::reliability
