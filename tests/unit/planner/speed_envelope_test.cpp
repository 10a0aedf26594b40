// The speed envelope over the whole road: centripetal limit, zones, braking pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planner/speed/speed_envelope.hpp"
#include "planner/speed/speed_presets.hpp"

namespace inlane {
namespace {

constexpr double kArcBegin = 100.0, kArcEnd = 130.0, kArcKappa = 0.1, kRoadLength = 300.0;
constexpr double kDecel = 2.0;

// A straight, a constant arc (with a 10 m linear ramp in and out), a straight.
CurvatureJet bend(double s) {
  const double ramp = 10.0;
  if (s < kArcBegin - ramp || s > kArcEnd + ramp) return {};
  if (s < kArcBegin) return {kArcKappa * (s - kArcBegin + ramp) / ramp, kArcKappa / ramp, 0.0};
  if (s > kArcEnd) return {kArcKappa * (kArcEnd + ramp - s) / ramp, -kArcKappa / ramp, 0.0};
  return {kArcKappa, 0.0, 0.0};
}

TEST(SpeedEnvelope, CentripetalLimitBrakingPassAndZones) {
  SpeedLimits lim;
  SpeedEnvelopeOptions options;
  options.decel_mps2 = kDecel;
  const SpeedEnvelope env(bend, kRoadLength, lim, {{200.0, 250.0, 10.0}}, options);
  const double v_arc = std::sqrt(lim.ac_max_mps2 / kArcKappa);
  for (double s = kArcBegin; s <= kArcEnd; s += 0.37) EXPECT_LE(env.speed(s), v_arc + 1e-9) << s;
  EXPECT_NEAR(env.speed(115.0), v_arc, 1e-9);
  // Past every bend and zone: the speed limit; before the bend, the braking pass is
  // already felt 200 m back (30 -> 4.5 m/s at 2 m/s^2 takes 220 m).
  EXPECT_NEAR(env.speed(kRoadLength - 0.1), lim.v_max_mps, 1e-9);
  EXPECT_LT(env.speed(2.0), lim.v_max_mps);
  EXPECT_NEAR(env.speed(kRoadLength + 50.0), lim.v_max_mps, 1e-9);
  // In the zone, and braking into it at no more than kDecel.
  EXPECT_LE(env.speed(225.0), 10.0 + 1e-9);
  for (double s = 0.0; s < kRoadLength; s += 0.5) {
    double slope = 0.0;
    env.speed_sq(s + 0.1, &slope);
    EXPECT_GE(slope, -2.0 * kDecel - 1e-9) << s;
    const double h = 1e-4;
    EXPECT_NEAR(slope, (env.speed_sq(s + 0.1 + h) - env.speed_sq(s + 0.1 - h)) / (2 * h), 1e-6 * (1.0 + std::abs(slope)))
        << s;
  }
  // Before the bend the braking pass is what limits: v^2 grows by 2 b per metre back.
  const double s_before = kArcBegin - 30.0;
  EXPECT_LT(env.speed(s_before), lim.v_max_mps);
  EXPECT_NEAR(env.speed_sq(s_before) - env.speed_sq(s_before + 1.0), 2.0 * kDecel, 1e-9);
}

// The envelope is linear between samples with each kink rounded (speed_envelope.hpp):
// C1 at the samples (Newton's method cycled on the sharp kinks at a turnaround's steep
// approach), below the linear interpolant where the slope falls and above it by at most
// |slope change| r / 4 where it rises, a braking line stays a line, and the first and
// second derivatives are exact.
TEST(SpeedEnvelope, KinksAreRoundedC1AndStayNextToTheSamples) {
  // A sharp bend: kappa 0.02 -> 1.0 over 3 m, like a10kw's turnaround, and a zone.
  const auto sharp = [](double s) -> CurvatureJet {
    if (s < 100.0) return {0.02, 0.0, 0.0};
    if (s < 103.0) return {0.02 + 0.98 * (s - 100.0) / 3.0, 0.98 / 3.0, 0.0};
    return {1.0, 0.0, 0.0};
  };
  SpeedLimits lim;
  const SpeedEnvelope env(sharp, 200.0, lim, {{150.0, 160.0, 5.0}});
  const double ds = 0.5, r = SpeedEnvelope::kKinkRadius_m, h = 1e-7;
  int rounded = 0;
  for (int k = 1; k < 398; ++k) {
    const double s = k * ds;
    double left = 0.0, right = 0.0;
    env.speed_sq(s - h, &left);
    env.speed_sq(s + h, &right);
    EXPECT_NEAR(left, right, 1e-4 * (1.0 + std::abs(left))) << "kink at " << s;
    // The two pieces at sample s, read where they are not rounded (0.2 m either side).
    double m0 = 0.0, m1 = 0.0;
    const double y1 = env.speed_sq(s - 0.2, &m0) + 0.2 * m0;
    env.speed_sq(s + 0.2, &m1);
    if (std::abs(m1 - m0) > 1e-9) ++rounded;
    for (double x = -0.9 * r; x < r; x += 0.3 * r) {
      const double linear = y1 + (x < 0 ? m0 : m1) * x;
      double d1 = 0.0, d2 = 0.0;
      const double e = env.speed_sq(s + x, &d1, &d2);
      EXPECT_LE(e, linear + std::max(0.0, m1 - m0) * r / 4.0 + 1e-9) << s + x;
      EXPECT_GE(e, linear - std::max(0.0, m0 - m1) * r / 4.0 - 1e-9) << s + x;
      EXPECT_GE(d1, std::min(m0, m1) - 1e-9) << s + x;
      EXPECT_LE(d1, std::max(m0, m1) + 1e-9) << s + x;
      const double fd = 1e-6;
      EXPECT_NEAR(d1, (env.speed_sq(s + x + fd) - env.speed_sq(s + x - fd)) / (2 * fd), 1e-5 * (1.0 + std::abs(d1)))
          << s + x;
      double up = 0.0, down = 0.0;
      env.speed_sq(s + x + fd, &up);
      env.speed_sq(s + x - fd, &down);
      EXPECT_NEAR(d2, (up - down) / (2 * fd), 1e-4 * (1.0 + std::abs(d2))) << s + x;
    }
  }
  EXPECT_GT(rounded, 5);  // the bend's approach and the zone have kinks
  // On the braking line before the bend (v^2 linear in s) there is nothing to round.
  double a = 0.0, b = 0.0, second = 1.0;
  env.speed_sq(90.0 - 0.3, &a);
  env.speed_sq(90.0, &b, &second);
  EXPECT_NEAR(a, b, 1e-9);
  EXPECT_NEAR(b, -2.0 * 2.0, 1e-9);  // the default braking pass, 2 m/s^2
  EXPECT_EQ(second, 0.0);
}

TEST(SpeedEnvelope, SpeedLimitOnlyEnvelopeIgnoresCurvature) {
  SpeedLimits lim;
  SpeedEnvelopeOptions options;
  options.include_curvature = false;
  const SpeedEnvelope env(bend, kRoadLength, lim, {}, options);
  EXPECT_NEAR(env.speed(115.0), lim.v_max_mps, 1e-9);
}

TEST(SpeedPresets, NamesOverridesAndValidation) {
  ASSERT_TRUE(parse_speed_preset("sport"));
  EXPECT_FALSE(parse_speed_preset("fast"));
  SpeedWeights w = preset_weights(SpeedPreset::Comfort);
  const SpeedWeights sport = preset_weights(SpeedPreset::Sport);
  EXPECT_GT(w.jerk / w.ref_speed, sport.jerk / sport.ref_speed);
  EXPECT_EQ(apply_weight_overrides("jerk=3.5,ref_speed=0.2", w), "");
  EXPECT_DOUBLE_EQ(w.jerk, 3.5);
  EXPECT_DOUBLE_EQ(w.ref_speed, 0.2);
  EXPECT_NE(apply_weight_overrides("speed=1", w).find("unknown weight 'speed'"), std::string::npos);
  EXPECT_NE(apply_weight_overrides("jerk=-1", w).find("jerk"), std::string::npos);
  w.accel = std::nan("");
  EXPECT_NE(validate_weights(w).find("weights.accel"), std::string::npos);
}

}  // namespace
}  // namespace inlane
