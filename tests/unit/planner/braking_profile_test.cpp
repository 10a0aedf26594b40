// The last rung: a jerk-limited stop that holds every bound by construction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "planner/speed/braking_profile.hpp"
#include "tests/support/speed_plan_checks.hpp"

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

// braking_profile as it was before its terminal-ramp search skipped ahead (k from 1 up
// to 10^5 at every grid point): the reference the skipping must match bit for bit.
std::vector<TrajectoryPoint> scanning_braking_profile(const MotionState& start, const SpeedLimits& limits, double dt,
                                                      int num_points) {
  const auto ramp_loss = [&](double a) {
    return a >= 0.0 ? 0.0 : -a * std::ceil(-a / (limits.jerk_max_mps3 * dt) - 1e-9) * dt / 2.0;
  };
  std::vector<TrajectoryPoint> out;
  const double tiny = 1e-12;
  MotionState x{start.s, std::max(0.0, start.v), std::clamp(start.a, limits.a_min_mps2, limits.a_max_mps2)};
  std::vector<double> ramp;
  out.push_back({0.0, x.s, x.v, x.a, 0.0});
  for (int i = 1; i < num_points; ++i) {
    double a_next = 0.0;
    if (x.v <= tiny && std::abs(x.a) <= tiny) {
      x.v = x.a = 0.0;
    } else if (!ramp.empty()) {
      a_next = ramp.front();
      ramp.erase(ramp.begin());
    } else {
      const double a_lo = std::max(limits.a_min_mps2, x.a + limits.jerk_min_mps3 * dt);
      const double a_hi = std::min(limits.a_max_mps2, x.a + limits.jerk_max_mps3 * dt);
      if (a_lo > 0.0 || x.v + 0.5 * (x.a + a_lo) * dt >= ramp_loss(a_lo)) {
        a_next = a_lo;
      } else {
        bool found = false;
        const double momentum = x.v + 0.5 * x.a * dt;
        for (int k = 1; k <= 100000 && momentum > 0.0; ++k) {
          const double a_k = -2.0 * momentum / ((k + 1) * dt);
          if (a_k < a_lo - tiny) continue;
          if (a_k > a_hi + tiny) break;
          if (-a_k > k * limits.jerk_max_mps3 * dt + tiny) continue;
          a_next = a_k;
          for (int m = 1; m <= k; ++m) ramp.push_back(a_k * (1.0 - static_cast<double>(m) / k));
          found = true;
          break;
        }
        if (!found) a_next = std::min(0.0, a_hi);
      }
    }
    const double jerk = (a_next - x.a) / dt;
    out.back().jerk = jerk;
    x = step_constant_jerk(x, jerk, dt);
    x.a = a_next;
    if (x.v < 0.0) {
      x.v = x.a = 0.0;
      ramp.clear();
    }
    if (ramp.empty() && std::abs(x.v) < 1e-9 && std::abs(x.a) < 1e-9) x.v = x.a = 0.0;
    out.push_back({i * dt, x.s, x.v, x.a, 0.0});
  }
  return out;
}

// fuzz_phase_two found jerk_max = 1e-310 (validate_limits takes any positive limit)
// costing 0.5 s of CPU per plan in the ramp search; tiny a_min and jerk limits, and
// ordinary ones, must give exactly what the full search gave.
TEST(BrakingProfile, RampSearchSkippingAheadMatchesTheFullSearch) {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double tiny_limits[] = {1e-310, 1e-300, 1e-12, 1e-6, 1e-3};
  for (int trial = 0; trial < 120; ++trial) {
    SpeedLimits lim;
    lim.a_min_mps2 = -0.5 - 7.5 * u(rng);
    lim.a_max_mps2 = 0.5 + 3.5 * u(rng);
    lim.jerk_min_mps3 = -0.5 - 9.5 * u(rng);
    lim.jerk_max_mps3 = 0.5 + 9.5 * u(rng);
    if (trial % 4 == 1) lim.jerk_max_mps3 = tiny_limits[trial / 4 % 5];
    if (trial % 4 == 2) lim.a_min_mps2 = -tiny_limits[trial / 4 % 5];
    if (trial % 4 == 3) lim.jerk_min_mps3 = -tiny_limits[trial / 4 % 5];
    const double dt = trial % 3 == 0 ? 0.1 : 0.05 + 0.45 * u(rng);
    const MotionState start{5.0, 35.0 * u(rng), lim.a_min_mps2 + (lim.a_max_mps2 - lim.a_min_mps2) * u(rng)};
    const auto fast = braking_profile(start, lim, dt, 81);
    const auto full = scanning_braking_profile(start, lim, dt, 81);
    ASSERT_EQ(fast.size(), full.size());
    for (size_t i = 0; i < fast.size(); ++i) {
      ASSERT_EQ(fast[i].s, full[i].s) << "trial " << trial << " point " << i;
      ASSERT_EQ(fast[i].v, full[i].v) << "trial " << trial << " point " << i;
      ASSERT_EQ(fast[i].a, full[i].a) << "trial " << trial << " point " << i;
      ASSERT_EQ(fast[i].jerk, full[i].jerk) << "trial " << trial << " point " << i;
    }
  }
}

// With jerk_max 1e-310 and a0 = -1e-300 the release loop would step 10^11 times (a hang
// for fuzz_phase_two); past 10^6 steps the closed form answers. Its answers agree with
// stepping where stepping is still affordable (1.1 to 3 10^6 steps).
TEST(BrakingProfile, BrakeReleaseWithTinyJerkLimitAnswersInClosedForm) {
  SpeedLimits lim;
  lim.a_min_mps2 = -1e-300;
  lim.jerk_max_mps3 = 1e-310;
  EXPECT_TRUE(can_release_brake_in_time({0.0, 30.0, -1e-300}, lim, kDt));  // v hardly changes
  lim = SpeedLimits{};
  lim.jerk_max_mps3 = 1e-9;
  EXPECT_FALSE(can_release_brake_in_time({0.0, 1e-3, -1.0}, lim, kDt));  // v < 0 within a step
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    const double a0 = -0.01 * (1.0 + u(rng)), steps = 1.1e6 + 1.9e6 * u(rng);
    lim.jerk_max_mps3 = -a0 / (kDt * steps);
    const double v_lost = a0 * a0 / (2.0 * lim.jerk_max_mps3);  // about 1 000 m/s
    const MotionState start{0.0, v_lost * (0.5 + u(rng)), a0};
    double v = start.v, a = start.a;
    bool stepped = true;
    while (a < 0.0 && stepped) {
      const double a_next = std::min(lim.a_max_mps2, a + lim.jerk_max_mps3 * kDt);
      v += 0.5 * (a + a_next) * kDt;
      a = a_next;
      stepped = v >= -1e-6;
    }
    EXPECT_EQ(can_release_brake_in_time(start, lim, kDt), stepped) << "trial " << trial;
  }
}

}  // namespace
}  // namespace inlane
