// Replans saved from the closed loop (sim/io/replan_snapshot.hpp) and replayed offline:
// the file keeps every number, and the replay repeats the replan.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <memory>
#include <vector>

#include "planner/geometry/curvature_envelope.hpp"
#include "planner/solvers/ipopt_solver.hpp"
#include "sim/io/replan_snapshot.hpp"
#include "tests/fixtures/smoothed_uturn.hpp"
#include "tests/support/temp_files.hpp"

namespace inlane::sim {
namespace {

std::string fixture(const std::string& name) {
  return (std::filesystem::path(INLANE_SOURCE_DIR) / "tests" / "fixtures" / "replans" / name).string();
}

SpeedPlannerInput uturn_input(double s, double v) {
  SpeedPlannerInput in;
  in.start = {s, v, 0.0};
  in.v_ref_mps = 20.0;
  in.horizon_s = 8.0;
  in.weights = preset_weights(SpeedPreset::Comfort);
  return in;
}

TEST(ReplanSnapshot, ReadsBackWhatItWroteAndReplaysTheSameReplan) {
  SpeedPlannerSettings settings;
  settings.use_stagewise = true;
  settings.replan_budget_iterations = 15;
  // The closed loop plans on a lane-curvature envelope (here of the guide line alone),
  // which the snapshot keeps exactly by its nodes.
  const GuideLine& line = fixtures::smoothed_uturn();
  const auto envelope = std::make_shared<const CurvatureEnvelope>(curvature_of(line), line.length(),
                                                                  std::vector<CurvatureSpan>{});
  SpeedPlanner planner(curvature_function(envelope), line.length(), settings, {{50.0, 80.0, 12.0}});
  const PlanResult first = planner.plan(uturn_input(0.0, 15.0));
  ASSERT_EQ(first.status, PlanStatus::Optimal) << first.message;
  SpeedPlannerInput next = uturn_input(first.trajectory[1].s, first.trajectory[1].v);
  next.s_max.assign(next.num_points(), kNlpInfinity);
  next.s_max.back() = 150.0;  // a finite bound and free ones (+inf in the file)
  const ReplanSnapshot snap = take_replan_snapshot(planner, next, 0.1);
  test_files::TempFiles files("replan_snapshot_");
  const std::string path = files.write("uturn.json", "");
  write_replan_snapshot(path, snap);
  const ReplanSnapshot back = read_replan_snapshot(path);
  EXPECT_EQ(back.input.s_max, snap.input.s_max);
  EXPECT_EQ(back.input.start.a, snap.input.start.a);
  EXPECT_EQ(back.curvature_nodes, snap.curvature_nodes);
  ASSERT_EQ(back.zones.size(), 1u);
  EXPECT_EQ(back.zones[0].v_max_mps, 12.0);
  ASSERT_TRUE(back.warm.multipliers);
  EXPECT_EQ(back.warm.multipliers->lambda, snap.warm.multipliers->lambda);
  EXPECT_EQ(back.warm.trajectory.back().s, snap.warm.trajectory.back().s);
  // Two planners rebuilt from the snapshot (the curvature from the envelope's nodes)
  // replan alike: the replay depends on the file alone.
  SpeedPlanner a = planner_from_snapshot(snap), b = planner_from_snapshot(back);
  const PlanResult ra = a.replan(snap.input, snap.elapsed_s), rb = b.replan(back.input, back.elapsed_s);
  EXPECT_EQ(ra.status, PlanStatus::Optimal) << ra.message;
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_EQ(ra.trajectory.back().v, rb.trajectory.back().v);
}

TEST(ReplanSnapshot, ABadFileNamesItself) {
  test_files::TempFiles files("replan_snapshot_");
  const std::string path = files.write("bad.json", "{\"input\": {}}");
  const std::string error = test_files::error_of([&] { read_replan_snapshot(path); });
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("not a replan snapshot"), std::string::npos) << error;
}

// a10kw town37 at t = 119.8 s (s = 109.6, v = 6.9 m/s), 32 m before a 180-degree
// turnaround whose envelope curvature rises from 0.04 to 1.04 1/m over 3.5 m; the plan's
// end lies on that rise. With the end envelope linear between its samples, the
// stagewise solver stopped at the budget, Ipopt's warm (monotone, mu = 1e-5) solve on
// past it cycled 150 iterations at an end-envelope violation of 0.1-0.3, and the plan
// was the braking profile (231 ms CPU). `inlane sim --config routes/a10kw.sumocfg --ego
// town37 --solver stagewise --end 119.9 --out DIR -- --seed 42` with
// INLANE_REPLAN_SNAPSHOT=FILE INLANE_REPLAN_SNAPSHOT_AT=119.8 wrote the fixture.
TEST(ReplanSnapshot, Town37sApproachToTheTurnaroundSolvesWithinTheBudget) {
  const ReplanSnapshot snap = read_replan_snapshot(fixture("town37_t119.8.json"));
  ASSERT_TRUE(snap.use_stagewise);
  ASSERT_EQ(snap.replan_budget_iterations, 15);
  SpeedPlanner planner = planner_from_snapshot(snap);
  const PlanResult plan = planner.replan(snap.input, snap.elapsed_s);
  EXPECT_EQ(plan.status, PlanStatus::Optimal) << plan.message;
  EXPECT_EQ(plan.rung, Rung::Stagewise) << plan.message;
  EXPECT_FALSE(plan.past_budget) << plan.message;
  EXPECT_LE(plan.iterations, 4 * snap.replan_budget_iterations) << plan.message;
  // The hard problem itself, from the shifted previous plan with Ipopt's warm settings
  // (the late solve's; no multipliers): it converged nowhere before.
  ASSERT_TRUE(planner.last_definition());
  SpeedProblemDefinition def = *planner.last_definition();
  def.soft = false;
  IpoptSettings warm = SpeedPlannerSettings::default_ipopt_warm();
  warm.string_options = {{"mu_strategy", "monotone"}};  // mu_init 1e-5 as warm, no multipliers to start from
  const SolveResult late = solve_ipopt(SpeedProblem(def), warm);
  EXPECT_TRUE(late.success) << late.status << " after " << late.iterations;
  EXPECT_LE(late.max_violation, 1e-6);
}

}  // namespace
}  // namespace inlane::sim
