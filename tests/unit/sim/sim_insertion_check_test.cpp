// Whether a car can still keep the lateral limit by braking (sim/control/insertion_check.hpp).
#include "sim/control/insertion_check.hpp"

#include <gtest/gtest.h>

namespace inlane::sim {
namespace {

// A straight to s = 60 m, then a bend of radius 50 m (kappa 0.02: 10 m/s keeps 2 m/s^2).
CurvatureJet bend_at_60(double s) { return {s >= 60.0 ? 0.02 : 0.0, 0.0, 0.0}; }

TEST(InsertionCheck, FarEnoughBeforeTheBendBrakingKeepsTheLimit) {
  // 20 m/s at s = 0 with 4 m/s^2 (jerk 4): about 47 m to reach 10 m/s, the bend is at 60.
  EXPECT_LE(lateral_excess_when_braking({0.0, 20.0, 0.0}, SpeedLimits{}, bend_at_60, 8.0, 0.1), 0.0);
}

TEST(InsertionCheck, InsertedTooCloseToTheBendEvenBrakingBreaksIt) {
  const double excess = lateral_excess_when_braking({30.0, 20.0, 0.0}, SpeedLimits{}, bend_at_60, 8.0, 0.1);
  EXPECT_GT(excess, 1.0);
  // Inside the bend at 20 m/s: 8 m/s^2 now, 6 over the limit.
  EXPECT_NEAR(lateral_excess_when_braking({70.0, 20.0, 0.0}, SpeedLimits{}, bend_at_60, 8.0, 0.1), 6.0, 1e-9);
}

TEST(InsertionCheck, AStandingCarKeepsAnyLimit) {
  EXPECT_LE(lateral_excess_when_braking({70.0, 0.0, 0.0}, SpeedLimits{}, bend_at_60, 8.0, 0.1), 0.0);
}

}  // namespace
}  // namespace inlane::sim
