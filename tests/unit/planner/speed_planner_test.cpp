// SpeedPlanner's surface: input validation, the fallback chain's rungs, warm-started
// replans, and recursive feasibility in a receding-horizon loop on the U-turn.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "planner/geometry/curvature_envelope.hpp"
#include "planner/smoothing/guide_line_smoother.hpp"
#include "planner/solvers/nlp.hpp"
#include "planner/speed/speed_planner.hpp"
#include "tests/fixtures/smoothed_uturn.hpp"
#include "tests/support/speed_plan_checks.hpp"

namespace inlane {
namespace {

constexpr double kDt = 0.1;
constexpr double kClosedLoopHorizon = 8.0;
constexpr double kTol = 1e-5;

GuideLine straight_line_for_speed_tests() { return GuideLine({{0, 0, 0, 0, 0}, {2000.0, 0, 0, 0, 0}}, {2000.0}); }

SpeedPlannerInput cruise(double horizon_s, MotionState start = {0.0, 15.0, 0.0}) {
  SpeedPlannerInput in;
  in.start = start;
  in.v_ref_mps = 20.0;
  in.horizon_s = horizon_s;
  in.dt_s = kDt;
  return in;
}

TEST(SpeedPlanner, ValidateInputNamesTheField) {
  SpeedPlanner planner(fixtures::smoothed_uturn());
  EXPECT_EQ(planner.validate_input(cruise(8.0)), "");
  auto in = cruise(8.0);
  in.dt_s = 0.0;
  EXPECT_NE(planner.validate_input(in).find("dt_s"), std::string::npos);
  in = cruise(8.0);
  in.start.v = std::nan("");
  EXPECT_NE(planner.validate_input(in).find("start"), std::string::npos);
  in = cruise(8.0);
  in.s_max.assign(3, 10.0);
  EXPECT_NE(planner.validate_input(in).find("s_max needs one entry per grid point (81)"), std::string::npos);
  in = cruise(8.0);
  in.task = SpeedTask::Stop;
  in.stop_s = -1.0;
  EXPECT_NE(planner.validate_input(in).find("stop_s"), std::string::npos);
  in = cruise(8.0);
  in.limits.a_min_mps2 = 1.0;
  EXPECT_NE(planner.validate_input(in).find("limits.a_min_mps2"), std::string::npos);
  in = cruise(8.0);
  in.s_min.assign(81, 50.0);
  in.s_max.assign(81, 40.0);
  EXPECT_NE(planner.validate_input(in).find("s_min[0]"), std::string::npos);
  // plan() reports it rather than throwing.
  const PlanResult r = planner.plan(in);
  EXPECT_EQ(r.status, PlanStatus::InvalidInput);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.trajectory.empty());
  EXPECT_NE(r.message.find("s_min[0]"), std::string::npos);
}

// fuzz_phase_two: dt = horizon = 1e-310 (a denormal) with every other input at 1e-310
// made Ipopt's initial multipliers hand MUMPS a NaN matrix, and MUMPS read out of bounds
// (SEGV). Grid steps under 1 ms are refused; the shortest accepted grid with the same
// denormal limits, start and weights plans a finite trajectory.
TEST(SpeedPlanner, DenormalGridStepIsRefusedAndTheShortestAcceptedOnePlans) {
  SpeedPlanner planner(fixtures::smoothed_uturn());
  SpeedPlannerInput in = cruise(1e-310, {1e-310, 1e-310, 1e-310});
  in.dt_s = 1e-310;
  in.limits.ac_max_mps2 = 1e-310;
  in.v_ref_mps = 1e-310;
  in.weights.jerk = in.weights.ref_speed = 1e-310;
  in.task = SpeedTask::Stop;
  in.stop_s = 2e-310;
  EXPECT_NE(planner.validate_input(in).find("dt_s must be finite and >= 0.001"), std::string::npos);
  EXPECT_EQ(planner.plan(in).status, PlanStatus::InvalidInput);
  in.dt_s = in.horizon_s = 1e-3;
  ASSERT_EQ(planner.validate_input(in), "");
  const PlanResult r = planner.plan(in);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.trajectory.size(), 2u);
  for (const TrajectoryPoint& p : r.trajectory)
    EXPECT_TRUE(std::isfinite(p.s) && std::isfinite(p.v) && std::isfinite(p.a) && std::isfinite(p.jerk));
}

TEST(SpeedPlanner, PlanningOnTheLaneEnvelopeKeepsTheLimitOnTheLanes) {
  // The lane (as SUMO draws it) turns at 0.12 1/m from s = 55 m to 70 m, sharper and
  // earlier than the smoothed line: planned on the envelope, |v^2 kappa_lane| <= ac_max
  // on the lane as well; planned on the line alone, it is not.
  const GuideLine& line = fixtures::smoothed_uturn();
  const std::vector<CurvatureSpan> lane = {{55.0, 70.0, 0.12}};
  const auto envelope = std::make_shared<const CurvatureEnvelope>(curvature_of(line), line.length(), lane);
  const CurvatureFunction lane_kappa = [&lane](double s) { return CurvatureJet{curvature_at(lane, s), 0.0, 0.0}; };
  const auto in = cruise(8.0, {20.0, 12.0, 0.0});
  SpeedPlanner on_envelope(curvature_function(envelope), line.length());
  const PlanResult r = on_envelope.plan(in);
  ASSERT_TRUE(r.ok()) << r.message;
  const auto w = testing::check_plan(r.trajectory, in.limits, lane_kappa);
  EXPECT_LE(w.ac_excess, kTol) << w.describe();
  EXPECT_LE(testing::check_plan(r.trajectory, in.limits, curvature_of(line)).ac_excess, kTol);
  SpeedPlanner on_line(line);
  const PlanResult plain = on_line.plan(in);
  ASSERT_TRUE(plain.ok()) << plain.message;
  EXPECT_GT(testing::check_plan(plain.trajectory, in.limits, lane_kappa).ac_excess, 0.1);
}

TEST(SpeedPlanner, SlsqpTakesOverWhenIpoptFails) {
  SpeedPlannerSettings settings;
  settings.ipopt.max_iterations = 1;  // Ipopt cannot converge in one iteration
  SpeedPlanner planner(fixtures::smoothed_uturn(), settings);
  const auto in = cruise(4.0);
  const PlanResult r = planner.plan(in);
  EXPECT_EQ(r.rung, Rung::Slsqp) << r.message;
  EXPECT_EQ(r.status, PlanStatus::Optimal) << r.message;
  EXPECT_NE(r.message.find("ipopt: Maximum_Iterations_Exceeded"), std::string::npos) << r.message;
  const auto w = testing::check_plan(r.trajectory, in.limits, curvature_of(fixtures::smoothed_uturn()));
  EXPECT_LE(w.ac_excess, kTol) << w.describe();
  EXPECT_LE(w.continuity, kTol) << w.describe();
}

TEST(SpeedPlanner, SpeedLimitZoneHoldsBetweenGridPointsToo) {
  constexpr double kZoneBegin = 30.0, kZoneEnd = 45.0, kZoneLimit = 12.0;
  SpeedPlanner planner(fixtures::smoothed_uturn(), {}, {{kZoneBegin, kZoneEnd, kZoneLimit}});
  auto in = cruise(kClosedLoopHorizon);
  in.weights = preset_weights(SpeedPreset::Sport);
  const PlanResult r = planner.plan(in);
  ASSERT_EQ(r.status, PlanStatus::Optimal) << r.message;
  int inside = 0;
  double fastest = 0.0;
  for (size_t i = 0; i + 1 < r.trajectory.size(); ++i) {
    const TrajectoryPoint& p = r.trajectory[i];
    for (int k = 0; k <= 20; ++k) {
      const MotionState x = step_constant_jerk({p.s, p.v, p.a}, p.jerk, kDt * k / 20.0);
      if (x.s < kZoneBegin || x.s >= kZoneEnd) continue;
      ++inside;
      fastest = std::max(fastest, x.v);
    }
  }
  EXPECT_GT(inside, 20);
  EXPECT_LE(fastest, kZoneLimit + kTol);
  EXPECT_GT(fastest, kZoneLimit - 0.5);  // it does use the zone's limit
}

// s_min from a pass-ahead decision: be past kAheadS by kAheadT, which the comfort plan
// alone would not be.
TEST(SpeedPlanner, PassAheadLowerBoundIsKept) {
  constexpr double kAheadT = 3.0;
  SpeedPlanner planner(fixtures::smoothed_uturn());
  auto in = cruise(kClosedLoopHorizon);
  const PlanResult free_plan = planner.plan(in);
  ASSERT_EQ(free_plan.status, PlanStatus::Optimal) << free_plan.message;
  const int k = static_cast<int>(std::lround(kAheadT / kDt));
  const double ahead_s = free_plan.trajectory[k].s + 2.0;
  in.s_min.assign(in.num_points(), -kNlpInfinity);
  for (int i = k; i < in.num_points(); ++i) in.s_min[i] = ahead_s;
  const PlanResult r = planner.plan(in);
  ASSERT_EQ(r.status, PlanStatus::Optimal) << r.message;
  for (int i = k; i < in.num_points(); ++i) EXPECT_GE(r.trajectory[i].s, ahead_s - kTol) << i;
  const auto w = testing::check_plan(r.trajectory, in.limits, curvature_of(fixtures::smoothed_uturn()));
  EXPECT_LE(w.ac_excess, kTol) << w.describe();
}

// A batch of random starts along the U-turn (fixed seed): every plan is either
// optimal and within every bound (between grid points too) or flagged least-violation
// because even braking at once breaks a limit.
TEST(SpeedPlanner, RandomStartsGiveFeasibleOrFlaggedPlans) {
  constexpr int kCases = 40;
  std::mt19937 rng(2019);
  std::uniform_real_distribution<double> s0(0.0, 120.0), v0(0.0, 25.0), a0(-3.0, 1.5), horizon(2.0, 10.0),
      vref(5.0, 25.0);
  SpeedPlanner planner(fixtures::smoothed_uturn());
  int optimal = 0, flagged = 0;
  for (int k = 0; k < kCases; ++k) {
    SpeedPlannerInput in = cruise(std::round(horizon(rng) * 10.0) / 10.0, {s0(rng), v0(rng), a0(rng)});
    in.v_ref_mps = vref(rng);
    in.weights = preset_weights(k % 2 ? SpeedPreset::Sport : SpeedPreset::Comfort);
    const PlanResult r = planner.plan(in);
    ASSERT_EQ(static_cast<int>(r.trajectory.size()), in.num_points()) << r.message;
    const auto w = testing::check_plan(r.trajectory, in.limits, curvature_of(fixtures::smoothed_uturn()));
    EXPECT_LE(w.a_outside, kTol) << "case " << k << ": " << w.describe();
    EXPECT_LE(w.jerk_outside, kTol) << "case " << k << ": " << w.describe();
    EXPECT_LE(w.continuity, kTol) << "case " << k << ": " << w.describe();
    if (r.status == PlanStatus::Optimal) {
      ++optimal;
      EXPECT_LE(w.ac_excess, kTol) << "case " << k << ": " << w.describe();
      EXPECT_LE(w.v_below_zero, kTol) << "case " << k << ": " << w.describe();
      EXPECT_LE(r.max_violation, kTol) << "case " << k;
    } else {
      ++flagged;
      EXPECT_EQ(r.status, PlanStatus::LeastViolation) << "case " << k << ": " << r.message;
      // Only a start that even braking at once cannot save is flagged: braking breaks the
      // centripetal limit, or ends the horizon above the envelope (the bends beyond).
      const auto brake = braking_profile(in.start, in.limits, kDt, in.num_points());
      const auto wb = testing::check_plan(brake, in.limits, curvature_of(fixtures::smoothed_uturn()));
      const double end_excess = brake.back().v * brake.back().v - planner.envelope(in.limits).speed_sq(brake.back().s);
      EXPECT_TRUE(wb.ac_excess > 0.0 || end_excess > 0.0)
          << "case " << k << " s0 " << in.start.s << " v0 " << in.start.v << " a0 " << in.start.a << " H "
          << in.horizon_s << " slack " << r.slack_used << " viol " << r.max_violation << " " << r.message;
    }
  }
  std::printf("[ report ] random starts: %d optimal, %d least-violation\n", optimal, flagged);
  EXPECT_GT(optimal, kCases / 2);
}

// SUMO braked harder than planned just before standstill: v = 1.85 with a = -4 cannot
// release the brake (1 s at jerk 4, 2 m/s) before v < 0, a hard bound. No solver can
// succeed, so none is run: the braking profile at once, flagged and explained.
TEST(SpeedPlanner, StartThatCannotReleaseItsBrakeGoesStraightToBraking) {
  SpeedPlanner planner(fixtures::smoothed_uturn());
  for (const SpeedPreset preset : {SpeedPreset::Comfort, SpeedPreset::Sport}) {
    auto in = cruise(kClosedLoopHorizon, {40.0, 1.85, -4.0});
    in.weights = preset_weights(preset);
    const PlanResult r = planner.plan(in);
    EXPECT_EQ(r.rung, Rung::Braking) << r.message;
    EXPECT_EQ(r.status, PlanStatus::Fallback) << r.message;
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ(r.solve_ms, 0.0);  // no solver ran
    EXPECT_NE(r.message.find("cannot release its braking"), std::string::npos) << r.message;
    ASSERT_EQ(static_cast<int>(r.trajectory.size()), in.num_points());
    for (const auto& p : r.trajectory) EXPECT_GE(p.v, 0.0) << p.t;
    EXPECT_EQ(r.trajectory.back().v, 0.0);
    // A replan from a start that can release in time is solved again.
    in.start = {40.0, 2.5, -4.0};
    const PlanResult next = planner.replan(in, kDt);
    EXPECT_EQ(next.rung, Rung::Ipopt) << next.message;
    EXPECT_EQ(next.status, PlanStatus::Optimal) << next.message;
  }
}

// v <= v_max is never softened either: SUMO inserts a10kw's motorway cars at up to 34
// m/s (v_max 30), and every solver failed on them before the braking fallback, at
// 40-330 ms CPU per step (the 250 s penetration study's slowest vehicles).
TEST(SpeedPlanner, AStartAboveVMaxThatBrakingCannotShedGoesStraightToBraking) {
  const GuideLine line = straight_line_for_speed_tests();  // the planner keeps a reference to it
  SpeedPlanner planner(line);
  auto in = cruise(kClosedLoopHorizon, {10.0, 31.0, 0.0});
  in.v_ref_mps = 30.0;
  const PlanResult r = planner.plan(in);
  EXPECT_EQ(r.rung, Rung::Braking) << r.message;
  EXPECT_EQ(r.status, PlanStatus::Fallback) << r.message;
  EXPECT_EQ(r.solve_ms, 0.0) << r.message;  // no solver ran
  EXPECT_NE(r.message.find("exceeds v_max"), std::string::npos) << r.message;
  // Just above, where braking is under v_max from the next point on, it is planned (and
  // flagged for the start's own excess).
  in.start = {10.0, 30.01, 0.0};
  const PlanResult next = planner.plan(in);
  EXPECT_NE(next.rung, Rung::Braking) << next.message;
  EXPECT_EQ(next.status, PlanStatus::LeastViolation) << next.message;
  for (size_t i = 1; i < next.trajectory.size(); ++i) EXPECT_LE(next.trajectory[i].v, 30.0) << i;
}

// The plan executed for one step, as the car would (constant jerk).
MotionState after_one_step(const PlanResult& plan) {
  const TrajectoryPoint& p = plan.trajectory[1];
  return {p.s, p.v, p.a};
}

TEST(SpeedPlanner, WarmReplanAfterOneStepNeedsFewerIterationsAndFindsTheSamePlan) {
  SpeedPlanner planner(fixtures::smoothed_uturn());
  const PlanResult first = planner.plan(cruise(kClosedLoopHorizon));
  ASSERT_EQ(first.status, PlanStatus::Optimal) << first.message;
  const auto next_in = cruise(kClosedLoopHorizon, after_one_step(first));
  const PlanResult warm = planner.replan(next_in, kDt);
  ASSERT_EQ(warm.status, PlanStatus::Optimal) << warm.message;
  SpeedPlanner cold_planner(fixtures::smoothed_uturn());
  const PlanResult cold = cold_planner.plan(next_in);
  ASSERT_EQ(cold.status, PlanStatus::Optimal) << cold.message;
  std::printf("[ report ] replan after 0.1 s: warm %d iterations, cold %d\n", warm.iterations, cold.iterations);
  EXPECT_LE(warm.iterations, cold.iterations);
  EXPECT_NEAR(warm.objective, cold.objective, 1e-4 * std::abs(cold.objective));
  // The shifted warm plan agrees with the first plan where they overlap.
  for (int i = 0; i + 1 < static_cast<int>(warm.trajectory.size()) / 2; ++i)
    EXPECT_NEAR(warm.trajectory[i].v, first.trajectory[i + 1].v, 0.05) << i;
}

// The closed loop shrinks the stop task's horizon by a step every step: the previous
// solve's multipliers are moved onto the shorter problem, so the replan stays warm.
TEST(SpeedPlanner, ShrinkingStopHorizonReplanStaysWarm) {
  SpeedPlanner planner(fixtures::smoothed_uturn());
  auto in = cruise(6.0, {100.0, 8.0, 0.0});
  in.task = SpeedTask::Stop;
  in.stop_s = 130.0;
  const PlanResult first = planner.plan(in);
  ASSERT_EQ(first.status, PlanStatus::Optimal) << first.message;
  in.start = after_one_step(first);
  in.horizon_s = 5.9;
  const PlanResult warm = planner.replan(in, kDt);
  ASSERT_EQ(warm.status, PlanStatus::Optimal) << warm.message;
  SpeedPlanner cold_planner(fixtures::smoothed_uturn());
  const PlanResult cold = cold_planner.plan(in);
  ASSERT_EQ(cold.status, PlanStatus::Optimal) << cold.message;
  // The same replan with the shifted states only (no start counts as on the plan).
  SpeedPlannerSettings states_only;
  states_only.warm_start_tolerance = {-1.0, -1.0, -1.0};
  SpeedPlanner states_planner(fixtures::smoothed_uturn(), states_only);
  auto first_in = in;
  first_in.start = {100.0, 8.0, 0.0};
  first_in.horizon_s = 6.0;
  ASSERT_EQ(states_planner.plan(first_in).status, PlanStatus::Optimal);
  const PlanResult states = states_planner.replan(in, kDt);
  ASSERT_EQ(states.status, PlanStatus::Optimal) << states.message;
  std::printf("[ report ] stop replan, horizon 6 -> 5.9 s: warm %d iterations, states only %d, cold %d\n",
              warm.iterations, states.iterations, cold.iterations);
  EXPECT_LT(warm.iterations, states.iterations);
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_NEAR(warm.objective, cold.objective, 1e-3 * std::abs(cold.objective) + 1e-6);
}

// Receding horizon over the whole U-turn: every plan is feasible (no slack) and the
// executed motion keeps |ac| <= ac_max although each horizon sees only part of the road
// ahead: the end envelope keeps the end of every horizon able to make the bend.
void drive_closed_loop(double horizon_s, SpeedPreset preset) {
  SpeedPlanner planner(fixtures::smoothed_uturn());
  auto in = cruise(horizon_s);
  in.weights = preset_weights(preset);
  const PlanResult first = planner.plan(in);
  ASSERT_EQ(first.status, PlanStatus::Optimal) << first.message;
  PlanResult plan = first;
  std::vector<TrajectoryPoint> executed;
  int worst_iterations = 0;
  for (int step = 0; step < 200 && in.start.s < fixtures::smoothed_uturn().length(); ++step) {
    executed.push_back(plan.trajectory[0]);
    executed.back().jerk = plan.trajectory[0].jerk;
    in.start = after_one_step(plan);
    plan = planner.replan(in, kDt);
    ASSERT_EQ(plan.status, PlanStatus::Optimal) << "step " << step << ": " << plan.message;
    ASSERT_EQ(plan.rung, Rung::Ipopt) << "step " << step << ": " << plan.message;
    worst_iterations = std::max(worst_iterations, plan.iterations);
  }
  for (size_t i = 0; i < executed.size(); ++i) executed[i].t = i * kDt;
  const auto w = testing::check_plan(executed, in.limits, curvature_of(fixtures::smoothed_uturn()));
  std::printf("[ report ] closed loop %s, horizon %.0f s: %zu steps, max |ac| %.3f, worst replan %d iterations\n",
              to_string(preset), horizon_s, executed.size(), w.max_abs_ac, worst_iterations);
  EXPECT_LE(w.ac_excess, kTol) << w.describe();
  EXPECT_LE(w.a_outside, kTol) << w.describe();
  EXPECT_LE(w.jerk_outside, kTol) << w.describe();
  EXPECT_GT(executed.back().s, fixtures::uturn_line().arc_end_s());
}

TEST(SpeedPlanner, StopLineBeyondTheHorizonIsApproachedNotRestedShortOf) {
  constexpr double kStopS = 130.0, kShortHorizon = 5.0, kDecel = 2.0;
  SpeedPlanner planner(fixtures::smoothed_uturn());
  auto in = cruise(kShortHorizon);
  in.task = SpeedTask::Stop;
  in.stop_s = kStopS;
  const PlanResult r = planner.plan(in);
  ASSERT_EQ(r.status, PlanStatus::Optimal) << r.message;
  ASSERT_TRUE(planner.last_definition());
  EXPECT_FALSE(planner.last_definition()->rest_at_end);  // 130 m is out of reach in 5 s
  const auto& end = r.trajectory.back();
  EXPECT_GT(end.v, 1.0);                                   // still driving towards it
  EXPECT_LE(end.v * end.v, 2.0 * kDecel * (kStopS - end.s) + 1e-6);  // and able to stop before it
}

// A stop line far down the road (a red light known kilometres ahead) must cost nothing:
// the reachability bound once walked an s grid all the way to it.
TEST(SpeedPlanner, StopLineFarDownTheRoadIsOutOfReachAndPlansLikeAnApproach) {
  constexpr double kFarStopS = 1e9;
  SpeedPlanner planner(fixtures::smoothed_uturn());
  auto in = cruise(kClosedLoopHorizon);
  in.task = SpeedTask::Stop;
  in.stop_s = kFarStopS;
  const PlanResult r = planner.plan(in);
  ASSERT_EQ(r.status, PlanStatus::Optimal) << r.message;
  ASSERT_TRUE(planner.last_definition());
  EXPECT_FALSE(planner.last_definition()->rest_at_end);
  EXPECT_GT(r.trajectory.back().v, 1.0);
}

// The stop task in a receding horizon: the car comes to rest at the line, never past it.
TEST(SpeedPlanner, ClosedLoopStopRestsAtTheLine) {
  constexpr double kStopS = 130.0;
  SpeedPlanner planner(fixtures::smoothed_uturn());
  auto in = cruise(kClosedLoopHorizon);
  in.task = SpeedTask::Stop;
  in.stop_s = kStopS;
  PlanResult plan = planner.plan(in);
  ASSERT_EQ(plan.status, PlanStatus::Optimal) << plan.message;
  double furthest = 0.0;
  int step = 0;
  for (; step < 400 && !(in.start.v < 1e-3 && std::abs(in.start.a) < 1e-3 && step > 0); ++step) {
    in.start = after_one_step(plan);
    furthest = std::max(furthest, in.start.s);
    plan = planner.replan(in, kDt);
    ASSERT_EQ(plan.status, PlanStatus::Optimal) << "step " << step << ": " << plan.message;
  }
  std::printf("[ report ] closed-loop stop: at rest after %.1f s at s = %.3f (line %.0f)\n", step * kDt, in.start.s, kStopS);
  EXPECT_LT(step, 400);
  EXPECT_NEAR(in.start.s, kStopS, 0.5);
  EXPECT_LE(furthest, kStopS + kTol);
}

TEST(SpeedPlanner, ClosedLoopComfortEightSecondHorizonStaysFeasible) {
  drive_closed_loop(kClosedLoopHorizon, SpeedPreset::Comfort);
}

TEST(SpeedPlanner, ClosedLoopSportShortHorizonStaysFeasible) {
  // 2 s at 15 m/s sees 30 m: the arc is out of sight at the start.
  drive_closed_loop(2.0, SpeedPreset::Sport);
}

}  // namespace
}  // namespace inlane
