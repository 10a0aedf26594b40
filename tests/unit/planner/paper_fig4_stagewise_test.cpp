// The paper's Fig. 4 rows (tests/unit/planner/paper_fig4_test.cpp checks them with Ipopt) with
// the stagewise interior-point solver as the first rung: comfort and sport cruise, stop
// at 130 m, a slow lead, an infeasible start. Each row: the stagewise solver produced
// the plan, with Ipopt's status and objective (both solved to 1e-9), within the bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "planner/speed/speed_planner.hpp"
#include "tests/fixtures/smoothed_uturn.hpp"
#include "tests/support/speed_plan_checks.hpp"

namespace inlane {
namespace {

constexpr double kBoundTol = 1e-5;
constexpr double kObjectiveRel = 1e-6;

SpeedPlannerInput paper_input(SpeedPreset preset, double horizon_s) {
  SpeedPlannerInput in;
  in.start = {0.0, 15.0, 0.0};
  in.v_ref_mps = 20.0;
  in.horizon_s = horizon_s;
  in.dt_s = 0.1;
  in.weights = preset_weights(preset);
  return in;
}

SpeedPlannerSettings tight(bool stagewise) {
  SpeedPlannerSettings s;
  s.use_stagewise = stagewise;
  s.ipopt.tolerance = 1e-9;
  s.stagewise.tolerance = 1e-9;
  return s;
}

// Plans `in` with both first rungs; returns the stagewise plan after the common checks.
PlanResult plan_both(const SpeedPlannerInput& in, PlanStatus expected, const char* row, bool check_limits = true,
                     Rung expected_rung = Rung::Stagewise) {
  SpeedPlanner by_ipopt(fixtures::smoothed_uturn(), tight(false));
  SpeedPlanner by_stagewise(fixtures::smoothed_uturn(), tight(true));
  const PlanResult ref = by_ipopt.plan(in);
  const PlanResult mine = by_stagewise.plan(in);
  EXPECT_EQ(ref.rung, Rung::Ipopt) << ref.message;
  EXPECT_EQ(mine.rung, expected_rung) << mine.message;
  EXPECT_EQ(mine.status, expected) << mine.message;
  EXPECT_EQ(ref.status, expected) << ref.message;
  std::printf("[ report ] %s: ipopt f %.9g (%d it), stagewise f %.9g (%d it)\n", row, ref.objective, ref.iterations,
              mine.objective, mine.iterations);
  EXPECT_LE(std::abs(mine.objective - ref.objective), kObjectiveRel * std::max(1.0, std::abs(ref.objective))) << row;
  if (check_limits) {
    const auto w = testing::check_plan(mine.trajectory, in.limits, curvature_of(fixtures::smoothed_uturn()));
    for (double excess : {w.v_below_zero, w.v_above_max, w.a_outside, w.jerk_outside, w.ac_excess, w.continuity,
                          w.s_backwards})
      EXPECT_LE(excess, kBoundTol) << row << ": " << w.describe();
  }
  return mine;
}

TEST(PaperFig4Stagewise, ComfortAndSportCruise) {
  const PlanResult comfort = plan_both(paper_input(SpeedPreset::Comfort, 18.0), PlanStatus::Optimal, "comfort 18 s");
  const PlanResult sport = plan_both(paper_input(SpeedPreset::Sport, 15.0), PlanStatus::Optimal, "sport 15 s");
  const double comfort_m = comfort.trajectory.back().s, sport_m = sport.trajectory.back().s;
  std::printf("[ report ] stagewise: comfort %.2f m in 18 s (paper 121.83), sport %.2f m in 15 s (paper 128.04)\n",
              comfort_m, sport_m);
  EXPECT_GT(sport_m / 15.0, comfort_m / 18.0);
}

TEST(PaperFig4Stagewise, StopAt130m) {
  auto in = paper_input(SpeedPreset::Comfort, 18.0);
  in.task = SpeedTask::Stop;
  in.stop_s = 130.0;
  const PlanResult plan = plan_both(in, PlanStatus::Optimal, "stop at 130 m");
  EXPECT_NEAR(plan.trajectory.back().s, 130.0, 0.5);
  EXPECT_NEAR(plan.trajectory.back().v, 0.0, 1e-6);
  for (const auto& p : plan.trajectory) EXPECT_LE(p.s, 130.0 + kBoundTol) << "t " << p.t;
}

TEST(PaperFig4Stagewise, SlowLead) {
  auto in = paper_input(SpeedPreset::Comfort, 18.0);
  in.s_max.assign(in.num_points(), kNlpInfinity);
  for (int i = 0; i < in.num_points(); ++i)
    if (i * 0.1 <= 10.0 + 1e-9) in.s_max[i] = 40.0 + 3.0 * i * 0.1 - 5.0;
  const PlanResult plan = plan_both(in, PlanStatus::Optimal, "slow lead");
  EXPECT_LE(testing::worst_gap_excess(plan.trajectory, in.s_max), kBoundTol);
}

TEST(PaperFig4Stagewise, InfeasibleStart) {
  auto in = paper_input(SpeedPreset::Comfort, 18.0);
  in.start = {fixtures::uturn_line().arc_start_s() - 20.0, 25.0, 0.0};
  // Softened: solved with the monotone barrier and the filter line search.
  const PlanResult plan = plan_both(in, PlanStatus::LeastViolation, "infeasible start", false);
  EXPECT_GT(plan.slack_used, 0.0);
  EXPECT_GT(plan.max_violation, 0.1);
}

}  // namespace
}  // namespace inlane
