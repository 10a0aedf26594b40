// The paper's Fig. 4 on the Phase I U-turn (17 perturbed knots, R = 10 m): comfort and
// sport cruise, stop at 130 m, a slow lead, an infeasible start; v0 = 15 m/s,
// v_ref = 20 m/s, the paper's limits, dt = 0.1 s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "planner/smoothing/guide_line_smoother.hpp"
#include "planner/solvers/nlp.hpp"
#include "planner/speed/speed_planner.hpp"
#include "tests/fixtures/smoothed_uturn.hpp"
#include "tests/support/speed_plan_checks.hpp"

namespace inlane {
namespace {

constexpr double kV0 = 15.0;
constexpr double kVRef = 20.0;
constexpr double kDt = 0.1;
constexpr double kComfortHorizon = 18.0;
constexpr double kSportHorizon = 15.0;
constexpr double kPaperComfortDistance = 121.83;  // m in 18 s (paper, Fig. 4)
constexpr double kPaperSportDistance = 128.04;    // m in 15 s
constexpr double kStopS = 130.0;
constexpr double kLeadGap0 = 40.0;   // rear of the lead ahead of the ego's front at t = 0
constexpr double kLeadSpeed = 3.0;
constexpr double kLeadUntil = 10.0;
constexpr double kBuffer = 5.0;
constexpr double kFastV0 = 25.0;            // handed over too fast for the bend ...
constexpr double kFastBeforeArcM = 20.0;    // ... this far before the arc
constexpr double kSlsqpObjectiveTol = 0.01; // SLSQP within 1 % of Ipopt's objective
// Tolerances: solver feasibility (Ipopt's constr_viol_tol is 1e-6).
constexpr double kBoundTol = 1e-5;

SpeedPlannerInput paper_input(SpeedPreset preset, double horizon_s) {
  SpeedPlannerInput in;
  in.start = {0.0, kV0, 0.0};
  in.v_ref_mps = kVRef;
  in.horizon_s = horizon_s;
  in.dt_s = kDt;
  in.weights = preset_weights(preset);
  return in;
}

void expect_within_bounds(const PlanResult& plan, const SpeedLimits& lim) {
  const auto w = testing::check_plan(plan.trajectory, lim, curvature_of(fixtures::smoothed_uturn()));
  EXPECT_LE(w.v_below_zero, kBoundTol) << w.describe();
  EXPECT_LE(w.v_above_max, kBoundTol) << w.describe();
  EXPECT_LE(w.a_outside, kBoundTol) << w.describe();
  EXPECT_LE(w.jerk_outside, kBoundTol) << w.describe();
  EXPECT_LE(w.ac_excess, kBoundTol) << w.describe();
  EXPECT_LE(w.continuity, kBoundTol) << w.describe();
  EXPECT_LE(w.s_backwards, kBoundTol) << w.describe();
}

// v <= sqrt(ac_max / |kappa|) at every grid point on the arc.
void expect_under_curve_limit(const PlanResult& plan, const SpeedLimits& lim) {
  const auto bend = fixtures::uturn_line();
  const auto kappa = curvature_of(fixtures::smoothed_uturn());
  int on_arc = 0;
  for (const auto& p : plan.trajectory) {
    if (p.s < bend.arc_start_s() || p.s > bend.arc_end_s()) continue;
    ++on_arc;
    EXPECT_LE(p.v, std::sqrt(lim.ac_max_mps2 / std::abs(kappa(p.s).kappa)) + kBoundTol) << "t " << p.t;
  }
  EXPECT_GT(on_arc, 10);
}

TEST(PaperFig4, ComfortAndSportCruiseKeepEveryBoundAndSportGoesFarther) {
  SpeedPlanner planner(fixtures::smoothed_uturn());
  const auto comfort_in = paper_input(SpeedPreset::Comfort, kComfortHorizon);
  const PlanResult comfort = planner.plan(comfort_in);
  ASSERT_EQ(comfort.rung, Rung::Ipopt) << comfort.message;
  ASSERT_EQ(comfort.status, PlanStatus::Optimal) << comfort.message;
  expect_within_bounds(comfort, comfort_in.limits);
  expect_under_curve_limit(comfort, comfort_in.limits);

  const auto sport_in = paper_input(SpeedPreset::Sport, kSportHorizon);
  const PlanResult sport = planner.plan(sport_in);
  ASSERT_EQ(sport.rung, Rung::Ipopt) << sport.message;
  ASSERT_EQ(sport.status, PlanStatus::Optimal) << sport.message;
  expect_within_bounds(sport, sport_in.limits);
  expect_under_curve_limit(sport, sport_in.limits);

  const double comfort_m = comfort.trajectory.back().s - comfort.trajectory.front().s;
  const double sport_m = sport.trajectory.back().s - sport.trajectory.front().s;
  std::printf("[ report ] comfort %.2f m in %.0f s (paper %.2f), sport %.2f m in %.0f s (paper %.2f)\n", comfort_m,
              kComfortHorizon, kPaperComfortDistance, sport_m, kSportHorizon, kPaperSportDistance);
  EXPECT_GT(sport_m / kSportHorizon, comfort_m / kComfortHorizon);
  // Sport uses the acceleration bounds (the paper's Fig. 4, second row).
  double a_min = 0.0, a_max = 0.0;
  for (const auto& p : sport.trajectory) {
    a_min = std::min(a_min, p.a);
    a_max = std::max(a_max, p.a);
  }
  EXPECT_LT(a_min, 0.9 * sport_in.limits.a_min_mps2);
  EXPECT_GT(a_max, 0.9 * sport_in.limits.a_max_mps2);
}

TEST(PaperFig4, StopTaskRestsAtTheStopLineNeverPastIt) {
  SpeedPlanner planner(fixtures::smoothed_uturn());
  auto in = paper_input(SpeedPreset::Comfort, kComfortHorizon);
  in.task = SpeedTask::Stop;
  in.stop_s = kStopS;
  const PlanResult plan = planner.plan(in);
  ASSERT_EQ(plan.status, PlanStatus::Optimal) << plan.message;
  expect_within_bounds(plan, in.limits);
  const auto& end = plan.trajectory.back();
  EXPECT_NEAR(end.s, kStopS, 0.5);
  EXPECT_NEAR(end.v, 0.0, 1e-6);
  EXPECT_NEAR(end.a, 0.0, 1e-6);
  for (const auto& p : plan.trajectory) EXPECT_LE(p.s, kStopS + kBoundTol) << "t " << p.t;
}

TEST(PaperFig4, SlowLeadVehicleKeepsTheBuffer) {
  SpeedPlanner planner(fixtures::smoothed_uturn());
  auto in = paper_input(SpeedPreset::Comfort, kComfortHorizon);
  const int n = in.num_points();
  in.s_max.assign(n, kNlpInfinity);
  for (int i = 0; i < n; ++i) {
    const double t = i * kDt;
    if (t <= kLeadUntil + 1e-9) in.s_max[i] = kLeadGap0 + kLeadSpeed * t - kBuffer;
  }
  const PlanResult plan = planner.plan(in);
  ASSERT_EQ(plan.status, PlanStatus::Optimal) << plan.message;
  expect_within_bounds(plan, in.limits);
  double min_gap = 1e300;
  for (const auto& p : plan.trajectory)
    if (p.t <= kLeadUntil + 1e-9) min_gap = std::min(min_gap, kLeadGap0 + kLeadSpeed * p.t - p.s);
  std::printf("[ report ] lead 3 m/s for 10 s: smallest gap %.3f m (buffer %.1f)\n", min_gap, kBuffer);
  EXPECT_GE(min_gap, kBuffer - kBoundTol);
  EXPECT_LE(testing::worst_gap_excess(plan.trajectory, in.s_max), kBoundTol);
}

TEST(PaperFig4, InfeasibleStartGivesAFlaggedLeastViolationPlan) {
  SpeedPlanner planner(fixtures::smoothed_uturn());
  auto in = paper_input(SpeedPreset::Comfort, kComfortHorizon);
  in.start = {fixtures::uturn_line().arc_start_s() - kFastBeforeArcM, kFastV0, 0.0};
  PlanResult plan;
  ASSERT_NO_THROW(plan = planner.plan(in));
  EXPECT_EQ(plan.rung, Rung::Ipopt) << plan.message;
  EXPECT_EQ(plan.status, PlanStatus::LeastViolation) << plan.message;
  EXPECT_GT(plan.slack_used, 0.0);
  EXPECT_GT(plan.max_violation, 0.1);  // ac cannot be kept: the violation is reported
  ASSERT_EQ(plan.trajectory.size(), static_cast<size_t>(in.num_points()));
  // Everything but the centripetal limit still holds, and it brakes as hard as allowed.
  auto relaxed = in.limits;
  relaxed.ac_max_mps2 = 1e9;
  const auto w = testing::check_plan(plan.trajectory, relaxed, curvature_of(fixtures::smoothed_uturn()));
  EXPECT_LE(w.a_outside, kBoundTol) << w.describe();
  EXPECT_LE(w.jerk_outside, kBoundTol) << w.describe();
  EXPECT_LE(w.continuity, kBoundTol) << w.describe();
  double a_min = 0.0;
  for (const auto& p : plan.trajectory) a_min = std::min(a_min, p.a);
  EXPECT_LT(a_min, 0.99 * in.limits.a_min_mps2);
  std::printf("[ report ] infeasible start: max violation %.3f, slack %.3f, worst |ac| %.2f m/s^2\n",
              plan.max_violation, plan.slack_used, w.max_abs_ac);
}

TEST(PaperFig4, BothSolversDisabledGivesTheBrakingProfile) {
  SpeedPlannerSettings settings;
  settings.use_ipopt = false;
  settings.use_slsqp = false;
  SpeedPlanner planner(fixtures::smoothed_uturn(), settings);
  const auto in = paper_input(SpeedPreset::Comfort, kComfortHorizon);
  const PlanResult plan = planner.plan(in);
  EXPECT_EQ(plan.rung, Rung::Braking);
  EXPECT_EQ(plan.status, PlanStatus::Fallback);
  EXPECT_NE(plan.message.find("ipopt disabled"), std::string::npos) << plan.message;
  expect_within_bounds(plan, in.limits);
  EXPECT_EQ(plan.trajectory.back().v, 0.0);
  EXPECT_LE(plan.max_violation, kBoundTol);
}

TEST(PaperFig4, SlsqpReachesIpoptsObjectiveOnComfortCruise) {
  const auto in = paper_input(SpeedPreset::Comfort, kComfortHorizon);
  SpeedPlanner ipopt_planner(fixtures::smoothed_uturn());
  const PlanResult by_ipopt = ipopt_planner.plan(in);
  ASSERT_EQ(by_ipopt.rung, Rung::Ipopt) << by_ipopt.message;
  SpeedPlannerSettings settings;
  settings.use_ipopt = false;
  // SLSQP's wall-clock limit (5 s, for closed-loop use) is not what this test is about:
  // on a loaded machine it stopped a solve that its evaluation budget would finish.
  settings.slsqp.max_cpu_s = 600.0;
  SpeedPlanner slsqp_planner(fixtures::smoothed_uturn(), settings);
  const PlanResult by_slsqp = slsqp_planner.plan(in);
  ASSERT_EQ(by_slsqp.rung, Rung::Slsqp) << by_slsqp.message;
  EXPECT_EQ(by_slsqp.status, PlanStatus::Optimal) << by_slsqp.message;
  std::printf("[ report ] comfort cruise objective: ipopt %.6f (%d it), slsqp %.6f (%d it)\n", by_ipopt.objective,
              by_ipopt.iterations, by_slsqp.objective, by_slsqp.iterations);
  EXPECT_LE(std::abs(by_slsqp.objective - by_ipopt.objective), kSlsqpObjectiveTol * std::abs(by_ipopt.objective));
  expect_within_bounds(by_slsqp, in.limits);
}

}  // namespace
}  // namespace inlane
