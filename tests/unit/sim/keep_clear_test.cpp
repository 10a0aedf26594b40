// Keeping the junction clear (sim/control/keep_clear.hpp): which plans stand inside the
// next junction, when the ego can still wait before it, the bound that makes it wait, and
// when Phase II plans with more weight on lost speed.
#include <gtest/gtest.h>

#include "sim/control/keep_clear.hpp"

namespace inlane::sim {
namespace {

// A junction from s = 100 (stop line) to s = 120 (where the ego's lanes leave it).
const JunctionSpan kSpan{"J", 100.0, 120.0, true};
constexpr double kLength = 5.0;

std::vector<TrajectoryPoint> resting_at(double s) {
  return {{0.0, s - 4.0, 2.0, -0.5, 0.0}, {1.0, s - 1.0, 1.0, -0.5, 0.0}, {2.0, s, 0.0, 0.0, 0.0}};
}

TEST(KeepClear, APlanStandsInsideWhenItRestsWithItsRearInTheJunction) {
  EXPECT_TRUE(stands_inside(resting_at(110.0), kSpan, kLength, 0.5));  // in the middle (a left-turn wait point)
  EXPECT_TRUE(stands_inside(resting_at(124.0), kSpan, kLength, 0.5));  // front out, rear 1 m inside (a queue)
  EXPECT_FALSE(stands_inside(resting_at(99.8), kSpan, kLength, 0.5));  // at the stop line
  EXPECT_FALSE(stands_inside(resting_at(125.5), kSpan, kLength, 0.5)); // rear out of the junction
}

TEST(KeepClear, DrivingThroughSlowlyIsNotStanding) {
  const std::vector<TrajectoryPoint> through = {{0.0, 98.0, 1.2, 0.0, 0.0}, {5.0, 104.0, 1.2, 0.0, 0.0},
                                                {10.0, 110.0, 1.2, 0.0, 0.0}};
  EXPECT_FALSE(stands_inside(through, kSpan, kLength, 0.5));
  EXPECT_TRUE(stands_inside(through, kSpan, kLength, 1.5));
}

TEST(KeepClear, TheEgoWaitsOnlyWhereItCanStopGentlyBeforeTheLine) {
  const KeepClearOptions options;  // 2 m/s², 0.2 m before the line
  EXPECT_TRUE(can_wait_before(kSpan, 90.0, 6.0, options));     // 9 m needed, 9.8 m left
  EXPECT_FALSE(can_wait_before(kSpan, 92.0, 6.0, options));    // 9 m needed, 7.8 m left: commit
  EXPECT_TRUE(can_wait_before(kSpan, 99.8, 0.0, options));     // at rest at the line
  EXPECT_FALSE(can_wait_before(kSpan, 100.5, 0.0, options));   // already past it
}

TEST(KeepClear, AStandingCarInTheJunctionBlocksItAMovingLeaderDoesNot) {
  // Obstacle 0 stands, obstacle 1 moves; s_max[i] is where the ego's front may go.
  const std::vector<bool> standing = {true, false};
  const auto bounds = [](double s) { return std::vector<double>{kNlpInfinity, s, s}; };
  const std::vector<int> by_standing = {-1, 0, 0};
  const std::vector<int> by_moving = {-1, 1, 1};
  EXPECT_TRUE(blocked_inside(bounds(108.0), by_standing, standing, kSpan, kLength));   // front held mid-junction
  EXPECT_TRUE(blocked_inside(bounds(123.0), by_standing, standing, kSpan, kLength));   // rear would stay inside
  EXPECT_FALSE(blocked_inside(bounds(95.0), by_standing, standing, kSpan, kLength));   // held before the line
  EXPECT_FALSE(blocked_inside(bounds(126.0), by_standing, standing, kSpan, kLength));  // room behind the junction
  EXPECT_FALSE(blocked_inside(bounds(108.0), by_moving, standing, kSpan, kLength));    // a leader through it
  EXPECT_FALSE(blocked_inside(bounds(108.0), {-1, 2, 2}, standing, kSpan, kLength));   // index out of range
}

TEST(KeepClear, APlanEndingShortOfAStillBoundInsideEndsHeldThere) {
  // 0.5 s grid to 8 s; the plan drives on at 3 m/s and ends at 108 (past the line at 100).
  constexpr double kDt = 0.5;
  std::vector<TrajectoryPoint> plan;
  for (int i = 0; i <= 16; ++i) plan.push_back({i * kDt, 84.0 + 1.5 * i, 3.0, 0.0, 0.0});
  const auto bound_from = [](double t_from, double s) {  // free, then s from t_from on
    std::vector<double> s_max(17, kNlpInfinity);
    for (int i = 0; i <= 16; ++i)
      if (i * kDt >= t_from) s_max[i] = s;
    return s_max;
  };
  const auto set_by = [](const std::vector<double>& s_max) {
    std::vector<int> who(s_max.size(), -1);
    for (size_t i = 0; i < s_max.size(); ++i)
      if (s_max[i] < kNlpInfinity) who[i] = 0;
    return who;
  };
  const auto waiting = bound_from(4.0, 110.0);  // a yielder at its wait point from 4 s on
  EXPECT_TRUE(ends_held_inside(plan, waiting, set_by(waiting), kSpan, kLength, kDt));
  EXPECT_FALSE(ends_held_inside(plan, waiting, std::vector<int>(17, -1), kSpan, kLength, kDt));  // no obstacle
  const auto late = bound_from(7.6, 110.0);  // reached only at the last point: moving before
  EXPECT_FALSE(ends_held_inside(plan, late, set_by(late), kSpan, kLength, kDt));
  const auto beyond = bound_from(4.0, 126.0);  // room for the whole car behind the junction
  EXPECT_FALSE(ends_held_inside(plan, beyond, set_by(beyond), kSpan, kLength, kDt));
  const auto rear_inside = bound_from(4.0, 124.0);  // the rear would stay 1 m inside
  EXPECT_TRUE(ends_held_inside(plan, rear_inside, set_by(rear_inside), kSpan, kLength, kDt));
  // A leader driving through: the bound moves 0.5 m a step.
  std::vector<double> moving(17);
  for (int i = 0; i <= 16; ++i) moving[i] = 104.0 + 0.5 * i;
  EXPECT_FALSE(ends_held_inside(plan, moving, std::vector<int>(17, 0), kSpan, kLength, kDt));
  // A plan that ends before the line is the stop line's business, not a hold inside.
  std::vector<TrajectoryPoint> short_of_line = plan;
  for (auto& p : short_of_line) p.s = std::min(p.s, 99.0);
  EXPECT_FALSE(ends_held_inside(short_of_line, waiting, set_by(waiting), kSpan, kLength, kDt));
  EXPECT_FALSE(ends_held_inside({}, waiting, set_by(waiting), kSpan, kLength, kDt));
}

TEST(KeepClear, HoldingCapsTheUpperBoundAtTheLineAndKeepsTheBoundsOrdered) {
  SpeedPlannerInput in;
  in.horizon_s = 1.0;
  in.dt_s = 0.1;
  in.start.s = 95.0;
  const int n = in.num_points();
  in.s_min.assign(n, -kNlpInfinity);
  in.s_max.assign(n, kNlpInfinity);
  in.s_min[n - 1] = 105.0;  // a lower bound beyond the line (pass ahead of someone)
  in.s_max[2] = 97.0;       // a nearer upper bound stays
  hold_before_junction(in, kSpan, KeepClearOptions{});
  EXPECT_DOUBLE_EQ(in.s_max[0], 99.8);
  EXPECT_DOUBLE_EQ(in.s_max[2], 97.0);
  EXPECT_DOUBLE_EQ(in.s_max[n - 1], 99.8);
  EXPECT_LE(in.s_min[n - 1], in.s_max[n - 1]);

  SpeedPlannerInput empty_bounds;
  empty_bounds.start.s = 95.0;
  hold_before_junction(empty_bounds, kSpan, KeepClearOptions{});
  ASSERT_EQ(static_cast<int>(empty_bounds.s_max.size()), empty_bounds.num_points());
  EXPECT_DOUBLE_EQ(empty_bounds.s_max.back(), 99.8);
}

TEST(KeepClear, ANearHoldIsARestAtTheLineOnAShorterHorizon) {
  SpeedPlannerInput in;  // 8 s horizon
  in.start.s = 90.0;
  in.start.v = 4.0;
  const int n = in.num_points();
  in.s_max.assign(n, kNlpInfinity);
  in.s_min.assign(n, -kNlpInfinity);
  hold_before_junction(in, kSpan, KeepClearOptions{});
  rest_at_waiting_line(in, kSpan, KeepClearOptions{}, 3.0);
  EXPECT_EQ(in.task, SpeedTask::Stop);
  EXPECT_DOUBLE_EQ(in.stop_s, 99.8);
  EXPECT_NEAR(in.horizon_s, 2.0 * 9.8 / 4.0 + 1.0, 1e-12);  // 5.9 s
  EXPECT_EQ(static_cast<int>(in.s_max.size()), in.num_points());
  EXPECT_EQ(static_cast<int>(in.s_min.size()), in.num_points());
  EXPECT_DOUBLE_EQ(in.s_max.back(), 99.8);

  SpeedPlannerInput at_line = in;  // standing at it: the shortest horizon
  at_line.start.s = 99.8;
  at_line.start.v = 0.0;
  at_line.horizon_s = 8.0;
  rest_at_waiting_line(at_line, kSpan, KeepClearOptions{}, 3.0);
  EXPECT_DOUBLE_EQ(at_line.horizon_s, 3.0);

  SpeedPlannerInput far;  // 60 m before it at 2 m/s: the bound alone
  far.start.s = 39.8;
  far.start.v = 2.0;
  rest_at_waiting_line(far, kSpan, KeepClearOptions{}, 3.0);
  EXPECT_EQ(far.task, SpeedTask::Cruise);
  EXPECT_DOUBLE_EQ(far.horizon_s, 8.0);
}

TEST(KeepClear, NearAnIntersectionMeansInsideOneOrOneWithinReach) {
  LaneInfo crossing_lane;
  crossing_lane.id = ":J_0_0";
  crossing_lane.internal_foes = {":J_3_0"};
  LaneInfo bend_joint = crossing_lane;
  bend_joint.internal_foes.clear();
  LaneInfo road;
  road.id = "e_0";
  EXPECT_TRUE(near_intersection(std::nullopt, &crossing_lane, 0.0, 10.0));
  EXPECT_FALSE(near_intersection(std::nullopt, &bend_joint, 0.0, 10.0));
  EXPECT_TRUE(near_intersection(kSpan, &road, 60.0, 40.0));
  EXPECT_FALSE(near_intersection(kSpan, &road, 50.0, 40.0));
  JunctionSpan joint = kSpan;
  joint.has_foes = false;  // a junction that only joins two edges of one road
  EXPECT_FALSE(near_intersection(joint, &road, 90.0, 40.0));
}

}  // namespace
}  // namespace inlane::sim
