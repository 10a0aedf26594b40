// A controlled neighbour's shared plan as a prediction (sim/control/shared_plans.hpp).
#include "sim/control/shared_plans.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/guide_lines.hpp"

namespace inlane::sim {
namespace {

using test_lines::circle_arc;
using test_lines::straight_line;

// Constant speed v from front s0, every 0.1 s for 8 s.
std::vector<TrajectoryPoint> cruise(double s0, double v) {
  std::vector<TrajectoryPoint> out;
  for (int k = 0; k <= 80; ++k) out.push_back({0.1 * k, s0 + v * 0.1 * k, v, 0.0, 0.0});
  return out;
}

VehicleState measured_front(double x, double y, double heading, double v, double length = 5.0) {
  VehicleState state;
  state.x = x;
  state.y = y;
  state.heading_rad = heading;
  state.speed_mps = v;
  state.length_m = length;
  return state;
}

TEST(SharedPlans, PosesAreTheCentreHalfALengthBehindTheFront) {
  const SharedPlan plan = share_plan(straight_line(200.0), cruise(20.0, 10.0), 5.0, 4.0, 1.8);
  ASSERT_EQ(plan.poses.size(), 81u);
  EXPECT_DOUBLE_EQ(plan.poses.front().t_s, 5.0);
  EXPECT_NEAR(plan.poses.front().x, 18.0, 1e-9);
  EXPECT_NEAR(plan.poses.back().x, 18.0 + 80.0, 1e-9);
  EXPECT_NEAR(plan.poses.back().t_s, 13.0, 1e-9);
}

TEST(SharedPlans, BeyondTheLineTheCentreGoesStraightOn) {
  // The front at s = 1: the centre 1.5 m before the line's start, on its tangent.
  const SharedPlan plan = share_plan(straight_line(50.0), cruise(1.0, 0.0), 0.0, 5.0, 1.8);
  EXPECT_NEAR(plan.poses.front().x, -1.5, 1e-9);
  EXPECT_NEAR(plan.poses.front().y, 0.0, 1e-9);
}

TEST(SharedPlans, APlanMadeAStepAgoPredictsFromNow) {
  const SharedPlan plan = share_plan(straight_line(300.0), cruise(20.0, 10.0), 5.0, 5.0, 1.8);
  // 0.1 s later the front is 1 m on, as planned.
  const auto poses = predict_from_shared_plan(plan, measured_front(21.0, 0.0, 0.0, 10.0), 5.1, 8.0, 0.1);
  ASSERT_TRUE(poses);
  ASSERT_EQ(poses->size(), 81u);
  EXPECT_DOUBLE_EQ(poses->front().t_s, 0.0);
  EXPECT_NEAR(poses->front().x, 18.5, 1e-9);
  EXPECT_NEAR((*poses)[40].x, 18.5 + 40.0, 1e-9);
  // The plan ends 7.9 s from now: its last 0.1 s goes on at its last speed.
  EXPECT_NEAR(poses->back().t_s, 8.0, 1e-9);
  EXPECT_NEAR(poses->back().x, 18.5 + 80.0, 1e-9);
}

TEST(SharedPlans, OnAnArcThePosesFollowTheLine) {
  const GuideLine arc = circle_arc(50.0, M_PI, 8);
  const SharedPlan plan = share_plan(arc, cruise(10.0, 5.0), 0.0, 5.0, 1.8);
  for (const PredictedPose& pose : plan.poses) EXPECT_NEAR(std::hypot(pose.x, pose.y - 50.0), 50.0, 1e-6);
  const PredictedPose& middle = plan.poses[40];  // front at s = 30, centre at 27.5
  EXPECT_NEAR(middle.heading, 27.5 / 50.0, 1e-6);
}

TEST(SharedPlans, ANeighbourSumoDroveOtherwiseIsNotPredictedByItsPlan) {
  const SharedPlan plan = share_plan(straight_line(300.0), cruise(20.0, 10.0), 5.0, 5.0, 1.8);
  EXPECT_FALSE(predict_from_shared_plan(plan, measured_front(19.0, 0.0, 0.0, 10.0), 5.1, 8.0, 0.1));  // 2 m behind
  EXPECT_FALSE(predict_from_shared_plan(plan, measured_front(21.0, 0.0, 0.0, 7.0), 5.1, 8.0, 0.1));   // braked
  EXPECT_FALSE(predict_from_shared_plan(plan, measured_front(21.0, 1.5, 0.0, 10.0), 5.1, 8.0, 0.1));  // beside
  // A plan older than its horizon, or from the future, says nothing about now.
  EXPECT_FALSE(predict_from_shared_plan(plan, measured_front(21.0, 0.0, 0.0, 10.0), 14.0, 8.0, 0.1));
  EXPECT_FALSE(predict_from_shared_plan(plan, measured_front(21.0, 0.0, 0.0, 10.0), 4.0, 8.0, 0.1));
}

TEST(SharedPlans, APlanWithoutPosesOrAnEmptyLineIsNoPrediction) {
  const SharedPlan none = share_plan(GuideLine(), cruise(0.0, 1.0), 0.0, 5.0, 1.8);
  EXPECT_TRUE(none.poses.empty());
  EXPECT_FALSE(predict_from_shared_plan(none, measured_front(0.0, 0.0, 0.0, 1.0), 0.0, 8.0, 0.1));
}

}  // namespace
}  // namespace inlane::sim
