// Online replans with a time budget: when Ipopt stops early, the plan is its current
// iterate if it keeps every limit, else the previous plan replayed from the current state
// if that does, else Ipopt solves on past the budget (a softened problem takes whichever
// of the iterate, the replay and braking breaks the limits least); every such plan says
// so. Ipopt's iteration limit stands in for the clock here (the same stop, but
// deterministic).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "planner/smoothing/guide_line_smoother.hpp"
#include "planner/speed/speed_planner.hpp"
#include "planner/speed/speed_previous_plan.hpp"
#include "tests/fixtures/smoothed_uturn.hpp"
#include "tests/support/speed_plan_checks.hpp"

namespace inlane {
namespace {

constexpr double kDt = 0.1;
constexpr double kHorizon = 8.0;
constexpr double kTol = 1e-5;

SpeedPlannerInput sport_cruise(MotionState start) {
  SpeedPlannerInput in;
  in.start = start;
  in.v_ref_mps = 20.0;
  in.horizon_s = kHorizon;
  in.dt_s = kDt;
  in.weights = preset_weights(SpeedPreset::Sport);
  return in;
}

MotionState after_one_step(const PlanResult& plan) {
  const TrajectoryPoint& p = plan.trajectory[1];
  return {p.s, p.v, p.a};
}

// A planner whose first (offline) plan is solved fully, then every replan is budgeted
// and allowed only `iterations` Ipopt iterations.
SpeedPlanner budgeted_planner(int iterations, PlanResult& first, const SpeedPlannerInput& in) {
  SpeedPlanner planner(fixtures::smoothed_uturn());
  first = planner.plan(in);
  planner.settings().replan_budget_ms = 1000.0;
  planner.settings().ipopt.max_iterations = iterations;
  planner.settings().ipopt_warm.max_iterations = iterations;
  return planner;
}

void expect_within_limits(const PlanResult& r, const SpeedLimits& lim, const std::string& where) {
  const auto w = testing::check_plan(r.trajectory, lim, curvature_of(fixtures::smoothed_uturn()));
  EXPECT_LE(w.v_below_zero, kTol) << where << ": " << w.describe();
  EXPECT_LE(w.a_outside, kTol) << where << ": " << w.describe();
  EXPECT_LE(w.jerk_outside, kTol) << where << ": " << w.describe();
  EXPECT_LE(w.ac_excess, kTol) << where << ": " << w.describe();
  EXPECT_LE(w.continuity, kTol) << where << ": " << w.describe();
}

TEST(SpeedReplanBudget, ReplayFollowsThePreviousJerksFromTheNewStart) {
  const SpeedLimits lim;
  std::vector<TrajectoryPoint> previous(5);
  for (int i = 0; i < 5; ++i) previous[i] = {i * kDt, 0.0, 10.0, 0.0, i < 2 ? 1.0 : -2.0};
  const auto replay = replay_previous_plan(previous, kDt, {3.0, 9.0, 0.5}, lim, kDt, 6);
  ASSERT_EQ(replay.size(), 6u);
  EXPECT_EQ(replay[0].s, 3.0);
  EXPECT_EQ(replay[0].v, 9.0);
  EXPECT_EQ(replay[0].a, 0.5);
  EXPECT_DOUBLE_EQ(replay[0].jerk, 1.0);   // previous piece 1
  EXPECT_DOUBLE_EQ(replay[1].jerk, -2.0);  // previous piece 2
  // Beyond its end (a = 0.2 by then): a released to 0 in one step, then held.
  EXPECT_NEAR(replay[3].jerk, -2.0, 1e-9);
  EXPECT_NEAR(replay[4].jerk, 0.0, 1e-9);
  EXPECT_EQ(replay.back().jerk, 0.0);
  // A larger acceleration is released within the jerk bound.
  const auto steep = replay_previous_plan(previous, 0.5, {0.0, 9.0, 1.5}, lim, kDt, 3);
  EXPECT_DOUBLE_EQ(steep[0].jerk, lim.jerk_min_mps3);
  const auto w = testing::check_plan(replay, lim, [](double) { return CurvatureJet{}; });
  EXPECT_LE(w.continuity, 1e-12) << w.describe();
}

// Four iterations per replan along the U-turn in sport: every replan is optimal, or
// flagged feasible (Ipopt's current iterate or the previous plan) and keeps every limit, or
// was solved on past the budget (optimal, and says so).
TEST(SpeedReplanBudget, IterationLimitedReplansKeepEveryLimitAndSaySo) {
  auto in = sport_cruise({0.0, 15.0, 0.0});
  PlanResult plan;
  SpeedPlanner planner = budgeted_planner(4, plan, in);
  ASSERT_EQ(plan.status, PlanStatus::Optimal) << plan.message;
  int feasible_iterate = 0, previous_plan = 0, optimal = 0, past_budget = 0;
  for (int step = 0; step < 120; ++step) {
    in.start = after_one_step(plan);
    plan = planner.replan(in, kDt);
    const std::string where = "step " + std::to_string(step) + ": " + plan.message;
    expect_within_limits(plan, in.limits, where);
    if (plan.past_budget) {
      ++past_budget;
      EXPECT_EQ(plan.status, PlanStatus::Optimal) << where;
      EXPECT_NE(plan.message.find("past the budget"), std::string::npos) << where;
      continue;
    }
    if (plan.status == PlanStatus::Optimal) {
      ++optimal;
      continue;
    }
    EXPECT_NE(plan.message.find("budget"), std::string::npos) << where;
    ASSERT_EQ(plan.status, PlanStatus::Feasible) << where;
    EXPECT_TRUE(plan.rung == Rung::Ipopt || plan.rung == Rung::PreviousPlan) << where;
    (plan.rung == Rung::Ipopt ? feasible_iterate : previous_plan) += 1;
    EXPECT_LE(plan.max_violation, kTol) << where;
  }
  std::printf("[ report ] 4-iteration replans: %d optimal, %d feasible iterates, %d previous plans, %d past the budget\n",
              optimal, feasible_iterate, previous_plan, past_budget);
  EXPECT_GT(feasible_iterate + previous_plan, 0);  // the limit did bite
  EXPECT_GT(in.start.s, fixtures::uturn_line().arc_end_s() - 40.0);  // and the car kept going
}

// No Ipopt iteration at all, from a start 0.01 m/s slower than planned: there is no
// iterate to take, the previous plan replayed from the start keeps every limit.
TEST(SpeedReplanBudget, PreviousPlanWhenTheIterateIsInfeasible) {
  auto in = sport_cruise({0.0, 15.0, 0.0});
  PlanResult first;
  SpeedPlanner planner = budgeted_planner(0, first, in);
  ASSERT_EQ(first.status, PlanStatus::Optimal) << first.message;
  in.start = after_one_step(first);
  in.start.v -= 0.01;
  const PlanResult r = planner.replan(in, kDt);
  EXPECT_EQ(r.rung, Rung::PreviousPlan) << r.message;
  EXPECT_EQ(r.status, PlanStatus::Feasible) << r.message;
  EXPECT_EQ(r.iterations, 0);
  EXPECT_NE(r.message.find("previous plan"), std::string::npos) << r.message;
  ASSERT_EQ(static_cast<int>(r.trajectory.size()), in.num_points());
  EXPECT_EQ(r.trajectory[0].v, in.start.v);
  expect_within_limits(r, in.limits, r.message);
  for (int i = 0; i + 2 < in.num_points(); ++i)
    EXPECT_NEAR(r.trajectory[i].jerk, first.trajectory[i + 1].jerk, 1e-6) << i;  // clamped into the bounds
}

// Out of time with nothing that keeps the limits (no iteration yet, and a car now
// standing ahead cuts the previous plan): a late plan beats the braking profile, so Ipopt
// goes on past the budget, and the plan says so.
TEST(SpeedReplanBudget, SolvesOnPastTheBudgetWhenNoCandidateKeepsTheLimits) {
  auto in = sport_cruise({0.0, 15.0, 0.0});
  SpeedPlanner planner(fixtures::smoothed_uturn());
  const PlanResult first = planner.plan(in);
  ASSERT_EQ(first.status, PlanStatus::Optimal) << first.message;
  planner.settings().replan_budget_ms = 1000.0;
  planner.settings().ipopt.max_iterations = 0;  // the budgeted (cold: off the plan) solve
  in.start = after_one_step(first);
  in.start.v += 0.3;  // off the previous plan: its multipliers are not reused
  constexpr double kStandingCar_m = 45.0;
  ASSERT_GT(first.trajectory.back().s, kStandingCar_m);
  in.s_max.assign(in.num_points(), kStandingCar_m);
  const PlanResult r = planner.replan(in, kDt);
  EXPECT_EQ(r.rung, Rung::Ipopt) << r.message;
  EXPECT_EQ(r.status, PlanStatus::Optimal) << r.message;
  EXPECT_NE(r.message.find("past the budget"), std::string::npos) << r.message;
  EXPECT_TRUE(r.past_budget);
  expect_within_limits(r, in.limits, r.message);
  for (const auto& p : r.trajectory) EXPECT_LE(p.s, kStandingCar_m + kTol) << p.t;
}

// The late solve past the budget fails too (here: one iteration): the least-violation
// form then keeps the replan's budget, and SLSQP is not tried. Unbounded, the two took
// 2.4-4.5 s CPU a step on a10kw (town37 at t = 119.9 s, stagewise first).
TEST(SpeedReplanBudget, AFailedLateSolveLeavesTheRestWithinTheBudgetAndSkipsSlsqp) {
  auto in = sport_cruise({0.0, 15.0, 0.0});
  SpeedPlanner planner(fixtures::smoothed_uturn());
  const PlanResult first = planner.plan(in);
  ASSERT_EQ(first.status, PlanStatus::Optimal) << first.message;
  planner.settings().replan_budget_ms = 1000.0;
  planner.settings().ipopt.max_iterations = 0;       // the budgeted solves
  planner.settings().ipopt_warm.max_iterations = 1;  // the late one
  in.start = after_one_step(first);
  in.start.v += 0.3;  // off the previous plan
  in.s_max.assign(in.num_points(), 45.0);  // a standing car: the previous plan is cut
  const PlanResult r = planner.replan(in, kDt);
  EXPECT_TRUE(r.past_budget) << r.message;
  EXPECT_NE(r.message.find("after 1 iterations (hard)"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("slsqp: "), std::string::npos) << r.message;
  // The softened form stopped at the budget and chose among the candidates.
  EXPECT_NE(r.message.find("(hard); ipopt: Maximum_Iterations_Exceeded after 0 iterations (budget"), std::string::npos)
      << r.message;
  EXPECT_NE(r.rung, Rung::Slsqp) << r.message;
  ASSERT_EQ(static_cast<int>(r.trajectory.size()), in.num_points());
}

// A softened replan (a car already 1 m behind the ego's front: no plan keeps s_max) out
// of time: braking breaks the limit least here (the choice among the candidates is
// tested in speed_deadline_test); never SLSQP, which cannot keep a deadline.
TEST(SpeedReplanBudget, SoftenedReplanOutOfTimeBrakesWhenThatBreaksTheLimitsLeast) {
  auto in = sport_cruise({0.0, 15.0, 0.0});
  PlanResult first;
  SpeedPlanner planner = budgeted_planner(2, first, in);
  ASSERT_EQ(first.status, PlanStatus::Optimal) << first.message;
  in.start = after_one_step(first);
  in.s_max.assign(in.num_points(), in.start.s - 1.0);
  const PlanResult r = planner.replan(in, kDt);
  EXPECT_NE(r.message.find("budget"), std::string::npos) << r.message;
  EXPECT_EQ(r.rung, Rung::Braking) << r.message;
  EXPECT_EQ(r.status, PlanStatus::Fallback) << r.message;
  EXPECT_NE(r.message.find("braking breaks the limits least"), std::string::npos) << r.message;
  EXPECT_FALSE(r.past_budget);
  ASSERT_EQ(static_cast<int>(r.trajectory.size()), in.num_points());
  EXPECT_EQ(r.trajectory[0].v, in.start.v);
  const auto w = testing::check_plan(r.trajectory, in.limits, curvature_of(fixtures::smoothed_uturn()));
  EXPECT_LE(w.jerk_outside, kTol) << w.describe();
  EXPECT_LE(w.continuity, kTol) << w.describe();
  EXPECT_LE(w.v_below_zero, kTol) << w.describe();
}

// SLSQP, the rung behind the interior points, keeps the iteration budget too (one
// evaluation per Ipopt iteration): out of it the replan brakes, and says why; without a
// budget the same replan is SLSQP's plan, which needs more evaluations than that.
TEST(SpeedReplanBudget, SlsqpKeepsTheIterationBudget) {
  constexpr int kBudget = 4;
  const auto replan_with_budget = [](int budget) {
    auto in = sport_cruise({0.0, 15.0, 0.0});
    SpeedPlanner planner(fixtures::smoothed_uturn());
    const PlanResult first = planner.plan(in);
    EXPECT_EQ(first.status, PlanStatus::Optimal) << first.message;
    planner.settings().use_ipopt = false;  // SLSQP is the only solver
    planner.settings().replan_budget_iterations = budget;
    in.start = after_one_step(first);
    in.start.v += 0.3;  // off the previous plan
    return planner.replan(in, kDt);
  };
  const PlanResult free_run = replan_with_budget(0);
  ASSERT_EQ(free_run.rung, Rung::Slsqp) << free_run.message;
  ASSERT_GT(free_run.iterations, kBudget);
  const PlanResult r = replan_with_budget(kBudget);
  EXPECT_EQ(r.rung, Rung::Braking) << r.message;
  EXPECT_NE(r.message.find("slsqp: "), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("after " + std::to_string(kBudget) + " iterations"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace inlane
