// A trial plan that the caller discards (sim/control/keep_clear.hpp plans, and may plan
// again with a stop line): restoring the warm memory makes the next replan exactly what
// it would have been without the trial.
#include <gtest/gtest.h>

#include "planner/speed/speed_planner.hpp"
#include "tests/fixtures/smoothed_uturn.hpp"

namespace inlane {
namespace {

SpeedPlannerInput cruise(MotionState start, double s_max) {
  SpeedPlannerInput in;
  in.start = start;
  in.v_ref_mps = 15.0;
  in.horizon_s = 8.0;
  in.dt_s = 0.1;
  in.weights = preset_weights(SpeedPreset::Comfort);
  in.s_max.assign(in.num_points(), s_max);
  in.s_min.assign(in.num_points(), -kNlpInfinity);
  return in;
}

TEST(SpeedWarmMemory, ARestoredMemoryUndoesATrialReplan) {
  for (const bool stagewise : {false, true}) {
    SpeedPlanner planner(fixtures::smoothed_uturn());
    planner.settings().use_stagewise = stagewise;
    const PlanResult first = planner.plan(cruise({0.0, 8.0, 0.0}, kNlpInfinity));
    ASSERT_EQ(first.status, PlanStatus::Optimal);
    const TrajectoryPoint& p = first.trajectory[1];
    const SpeedPlannerInput next = cruise({p.s, p.v, p.a}, kNlpInfinity);

    SpeedPlanner reference = planner;  // the same memory, no trial
    const PlanResult expected = reference.replan(next, 0.1);

    const SpeedPlanner::WarmMemory before = planner.warm_memory();
    const PlanResult trial = planner.replan(cruise({p.s, p.v, p.a}, p.s + 20.0), 0.1);  // a stop line ahead
    ASSERT_TRUE(trial.ok());
    EXPECT_LT(trial.trajectory.back().s, expected.trajectory.back().s - 1.0) << "the trial must differ";
    planner.restore_warm_memory(before);
    const PlanResult again = planner.replan(next, 0.1);

    ASSERT_EQ(again.trajectory.size(), expected.trajectory.size());
    EXPECT_EQ(again.rung, expected.rung);
    EXPECT_EQ(again.iterations, expected.iterations) << "stagewise " << stagewise;
    for (size_t i = 0; i < again.trajectory.size(); ++i) {
      EXPECT_DOUBLE_EQ(again.trajectory[i].s, expected.trajectory[i].s) << i;
      EXPECT_DOUBLE_EQ(again.trajectory[i].v, expected.trajectory[i].v) << i;
    }
  }
}

}  // namespace
}  // namespace inlane
