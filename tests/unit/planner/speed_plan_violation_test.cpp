// The violation measure of Phase II plans (planner/speed/speed_plan_violation.hpp) and
// what the planner reports with it (issue 15, the randomised batch): the limits apart
// from the continuity residuals, the start point's own excess, and path-time bounds
// measured as given where they cross; a start beyond a limit is reported, and a braking
// fallback reports the path-time bounds it breaks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planner/speed/braking_profile.hpp"
#include "planner/speed/speed_plan_violation.hpp"
#include "planner/speed/speed_planner.hpp"
#include "planner/speed/speed_problem_guess.hpp"
#include "planner/solvers/solve_result.hpp"

namespace inlane {
namespace {

constexpr int kPoints = 41;
constexpr double kDt = 0.1;

CurvatureFunction constant_curvature(double kappa) {
  return [kappa](double) { return CurvatureJet{kappa, 0.0, 0.0}; };
}

SpeedProblemDefinition definition(const MotionState& start, double kappa) {
  SpeedProblemDefinition def;
  def.num_points = kPoints;
  def.dt_s = kDt;
  def.start = start;
  def.curvature = constant_curvature(kappa);
  return def;
}

// Constant speed from the start: every limit kept (a = 0, jerk = 0).
std::vector<TrajectoryPoint> steady(const MotionState& start) {
  std::vector<TrajectoryPoint> out(kPoints);
  for (int i = 0; i < kPoints; ++i) out[i] = {i * kDt, start.s + start.v * i * kDt, start.v, 0.0, 0.0};
  return out;
}

TEST(PlanViolation, ContinuityResidualsAreNotLimits) {
  const MotionState start{0.0, 10.0, 0.0};
  const SpeedProblem problem(definition(start, 0.0));
  std::vector<TrajectoryPoint> plan = steady(start);
  EXPECT_EQ(plan_violation(problem, states_of(plan)).worst(), 0.0);
  plan[7].s += 1e-5;  // a solver's equality tolerance
  const PlanViolation v = plan_violation(problem, states_of(plan));
  EXPECT_EQ(v.limits, 0.0);
  EXPECT_EQ(v.start, 0.0);
  EXPECT_NEAR(v.equalities, 1e-5, 1e-9);
  // What the solvers' max_violation reported: the two mixed.
  EXPECT_NEAR(max_violation(problem, states_of(plan)), 1e-5, 1e-9);
}

TEST(PlanViolation, ACentripetalRowOverBySolverToleranceIsALimit) {
  // kappa 0.02, v 10: a_c = 2 exactly; 1e-5 over at point 5 (seed 1937's replan: 9.7e-5).
  const MotionState start{0.0, 10.0, 0.0};
  const SpeedProblem problem(definition(start, 0.02));
  std::vector<TrajectoryPoint> plan = steady(start);
  EXPECT_LE(plan_violation(problem, states_of(plan)).limits, 1e-12);
  plan[5].v = std::sqrt((2.0 + 1e-5) / 0.02);
  const PlanViolation v = plan_violation(problem, states_of(plan));
  EXPECT_NEAR(v.limits, 1e-5, 1e-8);
  EXPECT_EQ(v.start, 0.0);
}

TEST(PlanViolation, TheStartsOwnExcessIsMeasured) {
  // v0^2 kappa = 2.5 > 2 at the (fixed) start point; s0 1 m past s_max(0).
  const MotionState start{0.0, 10.0, 0.0};
  SpeedProblemDefinition def = definition(start, 0.025);
  def.limits.ac_max_mps2 = 2.0;
  def.s_max.assign(kPoints, kNlpInfinity);
  def.s_max[0] = -1.0;
  const SpeedProblem problem(def);
  const PlanViolation v = plan_violation(problem, states_of(steady(start)));
  EXPECT_NEAR(v.start, 1.0, 1e-12);  // the larger of 1 m and 0.5 m/s^2
  // The rows after the start see the same a_c (constant speed): over by 0.5.
  EXPECT_NEAR(v.limits, 0.5, 1e-12);
}

TEST(PlanViolation, CrossingPathTimeBoundsAreMeasuredAsGiven) {
  // s_min above s_max (a pass-ahead bound beyond a stop line): the problem's bounds meet
  // in the middle, which halved the figure.
  const MotionState start{0.0, 10.0, 0.0};
  SpeedProblemDefinition def = definition(start, 0.0);
  def.s_min.assign(kPoints, -kNlpInfinity);
  def.s_max.assign(kPoints, kNlpInfinity);
  def.s_min[20] = 40.0;
  def.s_max[20] = 10.0;
  const SpeedProblem problem(def);
  const std::vector<TrajectoryPoint> plan = steady(start);  // s = 20 at point 20
  EXPECT_NEAR(plan_violation(problem, states_of(plan)).limits, 20.0, 1e-9);
  EXPECT_NEAR(max_violation(problem, states_of(plan)), 5.0, 1e-9);  // the midpoint's
}

TEST(PlanViolation, NaNIsFarAndASoftProblemIsRefused) {
  const MotionState start{0.0, 10.0, 0.0};
  const SpeedProblem problem(definition(start, 0.0));
  std::vector<TrajectoryPoint> plan = steady(start);
  plan[3].v = std::nan("");
  EXPECT_TRUE(std::isinf(plan_violation(problem, states_of(plan)).limits));
  SpeedProblemDefinition soft = definition(start, 0.0);
  soft.soft = true;
  EXPECT_THROW(plan_violation(SpeedProblem(soft), states_of(plan)), std::invalid_argument);
  EXPECT_THROW(plan_violation(problem, {1.0, 2.0}), std::invalid_argument);
}

SpeedPlannerInput cruise(const MotionState& start) {
  SpeedPlannerInput in;
  in.start = start;
  in.v_ref_mps = 10.0;
  in.horizon_s = 4.0;
  in.dt_s = kDt;
  return in;
}

TEST(PlanViolationReport, AStartBeyondTheLateralLimitIsNotOptimal) {
  // kappa 0.02 (r = 50 m), v0 = 10.12: a_c = 2.05 at the start; braking at -3 m/s^2
  // brings it under the limit by the next point, so the plan keeps every limit after
  // its start, which the planner used to call optimal.
  SpeedPlanner planner(constant_curvature(0.02), 2000.0);
  const SpeedPlannerInput in = cruise({100.0, 10.12, -3.0});
  const PlanResult r = planner.plan(in);
  ASSERT_FALSE(r.trajectory.empty()) << r.message;
  const double start_ac = in.start.v * in.start.v * 0.02;
  ASSERT_GT(start_ac, 2.04);
  for (size_t i = 1; i < r.trajectory.size(); ++i)
    EXPECT_LE(r.trajectory[i].v * r.trajectory[i].v * 0.02, 2.0 + 1e-6) << i;
  EXPECT_EQ(r.status, PlanStatus::LeastViolation) << to_string(r.status) << ": " << r.message;
  EXPECT_GE(r.max_violation, start_ac - 2.0 - 1e-9);
}

TEST(PlanViolationReport, AStartPastItsPathTimeBoundIsNotOptimal) {
  // s0 is 2 m past s_max(0) (a replan after a flagged plan); the bound is free after it.
  SpeedPlanner planner(constant_curvature(0.0), 2000.0);
  SpeedPlannerInput in = cruise({100.0, 8.0, 0.0});
  in.s_max.assign(in.num_points(), kNlpInfinity);
  in.s_max[0] = 98.0;
  const PlanResult r = planner.plan(in);
  ASSERT_FALSE(r.trajectory.empty()) << r.message;
  EXPECT_EQ(r.status, PlanStatus::LeastViolation) << to_string(r.status) << ": " << r.message;
  EXPECT_GE(r.max_violation, 2.0 - 1e-9);
}

TEST(PlanViolationReport, AWellInsideStartIsStillOptimal) {
  SpeedPlanner planner(constant_curvature(0.01), 2000.0);
  const PlanResult r = planner.plan(cruise({100.0, 8.0, 0.0}));
  EXPECT_EQ(r.status, PlanStatus::Optimal) << r.message;
  EXPECT_LE(r.max_violation, 1e-4);
}

// The checker's path-time violation: the largest excess over s_min / s_max as given,
// the stop line included.
double path_time_excess(const SpeedPlannerInput& in, const std::vector<TrajectoryPoint>& plan) {
  double worst = 0.0;
  for (size_t i = 1; i < plan.size(); ++i) {
    if (!in.s_min.empty()) worst = std::max(worst, in.s_min[i] - plan[i].s);
    if (!in.s_max.empty()) worst = std::max(worst, plan[i].s - in.s_max[i]);
    if (in.task == SpeedTask::Stop) worst = std::max(worst, plan[i].s - in.stop_s);
  }
  return worst;
}

SpeedPlannerSettings braking_only() {
  SpeedPlannerSettings settings;
  settings.use_stagewise = settings.use_ipopt = settings.use_slsqp = false;
  return settings;
}

TEST(PlanViolationReport, BrakingReportsAPassAheadBoundBeyondTheStopLine) {
  // Stop 10 m ahead, and a lower bound 30 m ahead from t = 2 s (a car to pass ahead of):
  // the bounds cross, braking keeps the stop line and falls short of s_min.
  SpeedPlanner planner(constant_curvature(0.0), 2000.0, braking_only());
  SpeedPlannerInput in = cruise({100.0, 8.0, 0.0});
  in.task = SpeedTask::Stop;
  in.stop_s = 110.0;
  in.s_min.assign(in.num_points(), -kNlpInfinity);
  for (int i = 20; i < in.num_points(); ++i) in.s_min[i] = 130.0;
  ASSERT_EQ(planner.validate_input(in), "");
  const PlanResult r = planner.plan(in);
  ASSERT_EQ(r.rung, Rung::Braking) << r.message;
  EXPECT_EQ(r.status, PlanStatus::Fallback);
  const double broken = path_time_excess(in, r.trajectory);
  ASSERT_GT(broken, 15.0);
  EXPECT_GE(r.max_violation, broken - 1e-9);
}

TEST(PlanViolationReport, BrakingReportsALeadItCannotStopBehind) {
  // A lead bound 5 m ahead at rest: braking from 15 m/s runs past it.
  SpeedPlanner planner(constant_curvature(0.0), 2000.0, braking_only());
  SpeedPlannerInput in = cruise({100.0, 15.0, 0.0});
  in.s_max.assign(in.num_points(), 105.0);
  const PlanResult r = planner.plan(in);
  ASSERT_EQ(r.rung, Rung::Braking) << r.message;
  const double broken = path_time_excess(in, r.trajectory);
  ASSERT_GT(broken, 10.0);
  EXPECT_GE(r.max_violation, broken - 1e-9);
}

}  // namespace
}  // namespace inlane
