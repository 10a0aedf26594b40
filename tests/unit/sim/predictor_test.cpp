// Neighbour predictions along their lanes: constant speed, braking to standstill,
// red-light holds, leaving the scene, and centre-vs-front geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/control/predictor.hpp"

namespace inlane::sim {
namespace {

VehicleState car(double v, double a) {
  VehicleState s;
  s.id = "n";
  s.x = 0.0;
  s.y = 0.0;
  s.speed_mps = v;
  s.accel_mps2 = a;
  s.length_m = 4.0;
  s.width_m = 2.0;
  return s;
}

Polyline straight_east(double length) { return Polyline({{0, 0}, {length, 0}}); }

TEST(Predictor, ConstantSpeedMovesTheCentreHalfALengthBehindTheFront) {
  PredictorOptions options;
  options.horizon_s = 2.0;
  options.dt_s = 0.5;
  const auto p = predict_along_path(car(10.0, -3.0), straight_east(100.0), PathEnd::Holds, options);
  ASSERT_EQ(p.poses.size(), 5u);
  EXPECT_EQ(p.id, "n");
  EXPECT_DOUBLE_EQ(p.length, 4.0);
  for (size_t i = 0; i < p.poses.size(); ++i) {
    EXPECT_NEAR(p.poses[i].t_s, 0.5 * i, 1e-12);
    EXPECT_NEAR(p.poses[i].x, 10.0 * 0.5 * i - 2.0, 1e-9);  // acceleration ignored
    EXPECT_NEAR(p.poses[i].y, 0.0, 1e-12);
    EXPECT_NEAR(p.poses[i].heading, 0.0, 1e-12);
  }
}

TEST(Predictor, ConstantAccelerationBrakesToStandstillAndStays) {
  PredictorOptions options;
  options.model = PredictionModel::ConstantAcceleration;
  options.horizon_s = 8.0;
  options.dt_s = 0.1;
  const auto p = predict_along_path(car(10.0, -5.0), straight_east(100.0), PathEnd::Holds, options);
  // Stops after 2 s and 10 m: never backwards.
  const double front_stop = 10.0;
  EXPECT_NEAR(p.poses.back().x + 2.0, front_stop, 1e-9);
  for (size_t i = 1; i < p.poses.size(); ++i) EXPECT_GE(p.poses[i].x, p.poses[i - 1].x - 1e-12);
  EXPECT_NEAR(predicted_travel_m(car(10.0, -5.0), options), front_stop, 1e-9);
}

TEST(Predictor, AcceleratingNeighbourIsCappedAtTheMaximumSpeed) {
  PredictorOptions options;
  options.model = PredictionModel::ConstantAcceleration;
  options.max_speed_mps = 12.0;
  options.horizon_s = 4.0;
  // 10 -> 12 m/s in 1 s (11 m), then 3 s at 12 m/s (36 m).
  EXPECT_NEAR(predicted_travel_m(car(10.0, 2.0), options), 47.0, 1e-9);
}

TEST(Predictor, FollowsBendsOfThePath) {
  PredictorOptions options;
  options.horizon_s = 1.0;
  options.dt_s = 1.0;
  // 10 m east, then north. The body lies on the chord from the back to the front (SUMO's
  // box and angle): after 1 s at 12 m/s the front is 2 m up the second leg, the back
  // 2 m before the corner, and the centre half a length behind the front on that chord.
  const Polyline path({{0, 0}, {10, 0}, {10, 50}});
  const auto p = predict_along_path(car(12.0, 0.0), path, PathEnd::Holds, options);
  ASSERT_EQ(p.poses.size(), 2u);
  EXPECT_NEAR(p.poses[1].x, 10.0 - std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(p.poses[1].y, 2.0 - std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(p.poses[1].heading, M_PI / 4, 1e-9);
  // Front 4 m up the second leg: the back at the corner, the whole body on the leg.
  const auto q = predict_along_path(car(14.0, 0.0), path, PathEnd::Holds, options);
  EXPECT_NEAR(q.poses[1].x, 10.0, 1e-9);
  EXPECT_NEAR(q.poses[1].y, 2.0, 1e-9);
  EXPECT_NEAR(q.poses[1].heading, M_PI / 2, 1e-9);
}

TEST(Predictor, AUTurnerStandsOnItsChordNotAlongItsFrontsHeading) {
  // osm-town 1560223636: a U-turner stands at its wait point, its front 2.24 m into a
  // turn whose lane now heads west; its back is still on the eastbound lane it came
  // from, 3 m to the south. SUMO's angle is that of the chord from back to front (here
  // north-west, 135 deg), and its box lies on that chord: the prediction must too, not
  // straight east of the front along the turn's last heading.
  VehicleState u = car(0.0, 0.0);
  u.length_m = 5.0;
  u.heading_rad = 3.0 * M_PI / 4.0;
  const Polyline turn({{0, 0}, {-0.1, 0}, {-20, 0}});  // from its front on: westwards
  PredictorOptions options;
  options.horizon_s = 2.0;
  options.dt_s = 1.0;
  const auto p = predict_along_path(u, turn, PathEnd::Holds, options);
  ASSERT_EQ(p.poses.size(), 3u);
  for (const auto& pose : p.poses) {  // standing: the same pose throughout
    EXPECT_NEAR(pose.x, 2.5 * std::sqrt(0.5), 1e-9);
    EXPECT_NEAR(pose.y, -2.5 * std::sqrt(0.5), 1e-9);
    EXPECT_NEAR(pose.heading, 3.0 * M_PI / 4.0, 1e-9);
  }
  // Moving off, the back swings from where it is towards the path's start.
  u.speed_mps = 2.5;
  const auto q = predict_along_path(u, turn, PathEnd::Holds, options);
  const Point2 back_now{5.0 * std::sqrt(0.5), -5.0 * std::sqrt(0.5)};
  const Point2 back{0.5 * back_now.x, 0.5 * back_now.y};  // front 2.5 m on: half way
  const Point2 front{-2.5, 0.0};
  EXPECT_NEAR(q.poses[1].heading, std::atan2(front.y - back.y, front.x - back.x), 1e-9);
}

TEST(Predictor, LeavesTheSceneWhereItsRouteEnds) {
  PredictorOptions options;
  options.horizon_s = 8.0;
  options.dt_s = 0.1;
  const auto leaving = predict_along_path(car(10.0, 0.0), straight_east(30.0), PathEnd::Leaves, options);
  // The front passes the end after 3 s: no poses afterwards (absent, blocks nothing).
  EXPECT_NEAR(leaving.poses.back().t_s, 3.0, 1e-9);
  const auto holding = predict_along_path(car(10.0, 0.0), straight_east(30.0), PathEnd::Holds, options);
  EXPECT_NEAR(holding.poses.back().t_s, 8.0, 1e-9);
  EXPECT_NEAR(holding.poses.back().x, 28.0, 1e-9);
}

TEST(Predictor, WaitsAtARedLightAhead) {
  PredictorOptions options;
  options.horizon_s = 8.0;
  const auto p = predict_along_path(car(10.0, 0.0), straight_east(200.0), PathEnd::Holds, options, 25.0);
  EXPECT_NEAR(p.poses.back().x + 2.0, 25.0, 1e-9);
}

TEST(Predictor, ParsesModelNames) {
  EXPECT_EQ(parse_prediction_model("constant-speed"), PredictionModel::ConstantSpeed);
  EXPECT_EQ(parse_prediction_model("constant-acceleration"), PredictionModel::ConstantAcceleration);
  EXPECT_THROW(parse_prediction_model("psychic"), std::invalid_argument);
}

}  // namespace
}  // namespace inlane::sim
