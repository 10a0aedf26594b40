// The last rung: a jerk-limited stop that holds every bound by construction.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/speed/braking_profile.hpp"
#include "tests/unit/speed_plan_checks.hpp"

namespace inlane {
namespace {

constexpr double kDt = 0.1;
constexpr int kPoints = 201;  // 20 s: long enough to stop from 30 m/s
constexpr std::uint32_t kSeed = 42;
constexpr int kRandomStarts = 500;
constexpr double kTol = 1e-9;

CurvatureJet straight(double) { return {}; }

TEST(BrakingProfile, KnownAnswerStopTimeFromTenMetresPerSecond) {
  // Continuous time-optimal stop from (10 m/s, 0): 1 s ramp to -4 (2 m/s lost), hold,
  // 1 s ramp back (2 m/s lost): 3.5 s. The grid version may need one step more.
  const SpeedLimits lim;
  const auto traj = braking_profile({0.0, 10.0, 0.0}, lim, kDt, kPoints);
  double stop_t = -1.0;
  for (const auto& p : traj)
    if (p.v == 0.0 && p.a == 0.0) {
      stop_t = p.t;
      break;
    }
  EXPECT_GE(stop_t, 3.5 - kTol);
  EXPECT_LE(stop_t, 3.5 + 2 * kDt);
  EXPECT_NEAR(traj.front().a, 0.0, kTol);
}

// A state braking so hard at so low a speed that even the fastest jerk-limited release
// would roll backwards: v < a^2 / (2 jerk_max). No motion holds every bound from there.
bool stoppable(const MotionState& x, const SpeedLimits& lim) {
  return x.a >= 0.0 || x.v >= x.a * x.a / (2.0 * lim.jerk_max_mps3);
}

TEST(BrakingProfile, RandomStartsStayInBoundsAndComeToRest) {
  std::mt19937 rng(kSeed);
  const SpeedLimits lim;
  std::uniform_real_distribution<double> v0(0.0, lim.v_max_mps), a0(lim.a_min_mps2, lim.a_max_mps2);
  for (int trial = 0; trial < kRandomStarts; ++trial) {
    const MotionState start{5.0, v0(rng), a0(rng)};
    if (!stoppable(start, lim)) continue;
    const auto traj = braking_profile(start, lim, kDt, kPoints);
    ASSERT_EQ(traj.size(), static_cast<size_t>(kPoints));
    const auto w = testing::check_plan(traj, lim, straight);
    ASSERT_LE(w.v_below_zero, kTol) << "v0 " << start.v << " a0 " << start.a << ": " << w.describe();
    ASSERT_LE(w.a_outside, kTol) << w.describe();
    ASSERT_LE(w.jerk_outside, kTol) << w.describe();
    ASSERT_LE(w.continuity, 1e-9) << w.describe();
    ASSERT_LE(w.s_backwards, kTol) << w.describe();
    EXPECT_EQ(traj.back().v, 0.0) << "v0 " << start.v << " a0 " << start.a;
    EXPECT_EQ(traj.back().a, 0.0);
  }
}

TEST(BrakingProfile, UnstoppableStartStandsStillInsteadOfRollingBack) {
  const SpeedLimits lim;
  const MotionState start{0.0, 0.48, -2.6};
  ASSERT_FALSE(stoppable(start, lim));
  const auto traj = braking_profile(start, lim, kDt, 21);
  for (const auto& p : traj) EXPECT_GE(p.v, 0.0) << p.t;
  EXPECT_EQ(traj.back().v, 0.0);
  EXPECT_EQ(traj.back().a, 0.0);
}

// Releasing a = -4 at jerk 4 on a 0.1 s grid takes 1 s and sheds exactly 2 m/s.
TEST(BrakingProfile, BrakeReleaseInTimeKnownAnswer) {
  const SpeedLimits lim;
  EXPECT_FALSE(can_release_brake_in_time({0.0, 1.85, -4.0}, lim, kDt));
  EXPECT_FALSE(can_release_brake_in_time({0.0, 1.99, -4.0}, lim, kDt));
  EXPECT_TRUE(can_release_brake_in_time({0.0, 2.0, -4.0}, lim, kDt));
  EXPECT_TRUE(can_release_brake_in_time({0.0, 2.1, -4.0}, lim, kDt));
  EXPECT_TRUE(can_release_brake_in_time({0.0, 0.0, 0.0}, lim, kDt));
  EXPECT_TRUE(can_release_brake_in_time({0.0, 0.0, 1.0}, lim, kDt));
  // On the grid: a = -0.1 released in one step ends at +0.3 with v = +0.01; -0.5 cannot.
  EXPECT_TRUE(can_release_brake_in_time({0.0, 0.0, -0.1}, lim, kDt));
  EXPECT_FALSE(can_release_brake_in_time({0.0, 0.0, -0.5}, lim, kDt));
  // It agrees with the braking profile: a start it accepts brakes to rest without the
  // profile having to hold the car (which would break continuity).
  for (double v0 = 0.0; v0 <= 3.0; v0 += 0.25) {
    const MotionState start{0.0, v0, -3.0};
    if (!can_release_brake_in_time(start, lim, kDt)) continue;
    const auto traj = braking_profile(start, lim, kDt, 41);
    for (size_t i = 0; i + 1 < traj.size(); ++i) {
      const MotionState next = step_constant_jerk({traj[i].s, traj[i].v, traj[i].a}, traj[i].jerk, kDt);
      EXPECT_NEAR(next.v, traj[i + 1].v, 1e-6) << "v0 " << v0 << " step " << i;
    }
  }
}

TEST(BrakingProfile, ShortHorizonStillBrakesAsHardAsAllowed) {
  const SpeedLimits lim;
  const auto traj = braking_profile({0.0, 25.0, 1.0}, lim, kDt, 31);
  EXPECT_NEAR(traj.back().a, lim.a_min_mps2, kTol);
  EXPECT_LT(traj.back().v, 25.0 - 6.0);
}

}  // namespace
}  // namespace inlane
