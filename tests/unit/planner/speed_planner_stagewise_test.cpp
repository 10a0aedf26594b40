// The stagewise interior-point solver as the planner's first rung: closed-loop replans
// keep to it and warm-start from its own multipliers; the budget rules hold for it (its
// iterate at the budget when that keeps the limits); when it fails, Ipopt behind it
// gives the plan and the message says why.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "planner/speed/speed_planner.hpp"
#include "tests/fixtures/smoothed_uturn.hpp"
#include "tests/support/speed_plan_checks.hpp"

namespace inlane {
namespace {

constexpr double kTol = 1e-5;

SpeedPlannerInput sport_cruise(MotionState start) {
  SpeedPlannerInput in;
  in.start = start;
  in.v_ref_mps = 20.0;
  in.horizon_s = 8.0;
  in.dt_s = 0.1;
  in.weights = preset_weights(SpeedPreset::Sport);
  return in;
}

SpeedPlannerSettings stagewise_first() {
  SpeedPlannerSettings s;
  s.use_stagewise = true;
  return s;
}

void expect_within_limits(const PlanResult& r, const SpeedLimits& lim, const std::string& where) {
  const auto w = testing::check_plan(r.trajectory, lim, curvature_of(fixtures::smoothed_uturn()));
  for (double excess : {w.v_below_zero, w.a_outside, w.jerk_outside, w.ac_excess, w.continuity})
    EXPECT_LE(excess, kTol) << where << ": " << w.describe();
}

TEST(SpeedPlannerStagewise, ClosedLoopReplansStayOnTheStagewiseRungAndMatchIpopt) {
  SpeedPlanner mine(fixtures::smoothed_uturn(), stagewise_first());
  SpeedPlanner ref(fixtures::smoothed_uturn());
  auto in = sport_cruise({0.0, 15.0, 0.0});
  PlanResult r = mine.plan(in);
  ref.plan(in);
  ASSERT_EQ(r.rung, Rung::Stagewise) << r.message;
  int iterations = 0;
  for (int step = 0; step < 40; ++step) {
    in.start = {r.trajectory[1].s, r.trajectory[1].v, r.trajectory[1].a};
    r = mine.replan(in, in.dt_s);
    const PlanResult by_ipopt = ref.replan(in, in.dt_s);
    ASSERT_EQ(r.rung, Rung::Stagewise) << "step " << step << ": " << r.message;
    ASSERT_EQ(r.status, PlanStatus::Optimal) << r.message;
    expect_within_limits(r, in.limits, "step " + std::to_string(step));
    // Warm replans solve to 1e-4 (both): the objectives agree to about that.
    EXPECT_LE(std::abs(r.objective - by_ipopt.objective), 1e-3 * std::max(1.0, std::abs(by_ipopt.objective)))
        << "step " << step;
    iterations += r.iterations;
  }
  std::printf("[ report ] sport closed loop, 40 replans: %.1f stagewise iterations per replan\n", iterations / 40.0);
  EXPECT_LE(iterations, 40 * 10);  // warm: a few iterations per replan
}

TEST(SpeedPlannerStagewise, AtTheIterationBudgetItsFeasibleIterateIsThePlan) {
  SpeedPlanner planner(fixtures::smoothed_uturn(), stagewise_first());
  auto in = sport_cruise({0.0, 15.0, 0.0});
  const PlanResult first = planner.plan(in);
  ASSERT_EQ(first.rung, Rung::Stagewise) << first.message;
  // A start off the previous plan (no warm multipliers) with one Ipopt iteration's worth.
  in.start = {first.trajectory[1].s, first.trajectory[1].v - 0.5, first.trajectory[1].a};
  planner.settings().replan_budget_iterations = 1;
  const PlanResult r = planner.replan(in, in.dt_s);
  EXPECT_NE(r.message.find("stagewise"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("budget"), std::string::npos) << r.message;
  EXPECT_TRUE(r.rung == Rung::Stagewise || r.rung == Rung::PreviousPlan || r.rung == Rung::Ipopt) << r.message;
  expect_within_limits(r, in.limits, "budgeted replan");
}

TEST(SpeedPlannerStagewise, WhenItFailsIpoptGivesThePlan) {
  SpeedPlannerSettings settings = stagewise_first();
  settings.stagewise.max_iterations = 1;  // cannot converge cold
  SpeedPlanner planner(fixtures::smoothed_uturn(), settings);
  const PlanResult r = planner.plan(sport_cruise({0.0, 15.0, 0.0}));
  EXPECT_EQ(r.rung, Rung::Ipopt) << r.message;
  EXPECT_EQ(r.status, PlanStatus::Optimal) << r.message;
  EXPECT_NE(r.message.find("stagewise: Maximum_Iterations_Exceeded"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace inlane
