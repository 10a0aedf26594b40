// The path-time obstacle graph on the scenarios of issue 5: a lead at constant speed, a
// braking lead, a cut-in at t = 2 s, a vehicle crossing at a junction, an oncoming car
// in the other lane of a curvy road, a vehicle behind the ego; plus contradictions,
// invariants over a randomised batch, and input validation.
#include "planner/obstacles/path_time_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <functional>
#include <map>
#include <random>
#include "tests/support/guide_lines.hpp"

namespace inlane {
namespace {

using test_lines::circle_arc;
using test_lines::hairpin_line;
using test_lines::straight_line;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt = 0.1;
constexpr int kPoints = 81;  // 8 s horizon, the closed loop's grid
constexpr double kEgoLength = 5.0;
constexpr double kBuffer = 5.0;

TimeGrid grid81() { return TimeGrid{0.0, kDt, kPoints}; }

// A vehicle whose centre follows the line at arc length centre_s(t) and lateral offset
// d(t), heading along the line (reversed when oncoming), sampled every kDt over 8 s.
PredictedVehicle along_line(const GuideLine& line, const std::string& id, const std::function<double(double)>& centre_s,
                            const std::function<double(double)>& d, bool oncoming = false, double t_end = 8.0) {
  PredictedVehicle v{id, 5.0, 1.8, {}, RightOfWay::Unknown, std::nullopt};
  for (int i = 0; static_cast<double>(i) * kDt <= t_end + 1e-9; ++i) {
    const double t = i * kDt;
    const GuidePoint p = line.evaluate(centre_s(t));
    const double h = 1e-4;
    const double d_rate = (d(t + h) - d(t - h)) / (2 * h);
    const double s_rate = (centre_s(t + h) - centre_s(t - h)) / (2 * h);
    const double heading = p.theta + (oncoming ? kPi : 0.0) + std::atan2(d_rate, std::abs(s_rate) > 1e-9 ? std::abs(s_rate) : 1.0) * (oncoming ? -1.0 : 1.0);
    v.poses.push_back({t, p.x - d(t) * std::sin(p.theta), p.y + d(t) * std::cos(p.theta), heading});
  }
  return v;
}

double constant(double value, double) { return value; }

bool free_above(double s_max) { return s_max >= kNlpInfinity; }
bool free_below(double s_min) { return s_min <= -kNlpInfinity; }

void expect_consistent(const PathTimeGraph& g) {
  ASSERT_EQ(static_cast<int>(g.s_min.size()), g.grid.num_points);
  ASSERT_EQ(static_cast<int>(g.s_max.size()), g.grid.num_points);
  for (int i = 0; i < g.grid.num_points; ++i) {
    EXPECT_FALSE(std::isnan(g.s_min[i]));
    EXPECT_FALSE(std::isnan(g.s_max[i]));
    EXPECT_LE(g.s_min[i], g.s_max[i]) << "at t " << g.grid.time(i);
  }
}

TEST(PathTimeGraph, LeadAtConstantSpeedIsFollowedWithTheBuffer) {
  const GuideLine line = straight_line(300.0);
  const double s0 = 10.0;  // ego front bumper
  const double gap0 = 30.0;
  const double lead_speed = 10.0;
  auto lead = along_line(line, "lead", [&](double t) { return s0 + gap0 + 2.5 + lead_speed * t; },
                         [](double t) { return constant(0.0, t); });
  const PathTimeGraph g = build_path_time_graph(line, {}, s0, 15.0, {lead}, grid81());
  expect_consistent(g);
  ASSERT_EQ(g.decisions.size(), 1u);
  EXPECT_EQ(g.decisions[0].id, "lead");
  EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::Follow);
  EXPECT_EQ(g.decisions[0].reason, DecisionReason::AheadInLane);
  EXPECT_EQ(g.decisions[0].first_blocked_index, 0);
  EXPECT_EQ(g.decisions[0].last_blocked_index, kPoints - 1);
  EXPECT_EQ(static_cast<int>(g.blocked.size()), kPoints);
  for (int i = 0; i < kPoints; ++i) {
    const double rear = s0 + gap0 + lead_speed * g.grid.time(i);
    EXPECT_NEAR(g.s_max[i], rear - kBuffer, 1e-6) << i;
    EXPECT_EQ(g.s_max_obstacle[i], 0);
    EXPECT_TRUE(free_below(g.s_min[i]));
    EXPECT_NEAR(g.blocked[i].s_lo, rear, 1e-6);
    EXPECT_NEAR(g.blocked[i].s_hi, rear + 5.0, 1e-6);
  }

  // With a time gap the buffer grows with the lead's speed: d0 + T_gap * v.
  PathTimeOptions options;
  options.time_gap_s = 1.5;
  const PathTimeGraph gapped = build_path_time_graph(line, {}, s0, 15.0, {lead}, grid81(), options);
  for (int i = 0; i < kPoints; ++i)
    EXPECT_NEAR(gapped.s_max[i], s0 + gap0 + lead_speed * g.grid.time(i) - (kBuffer + 1.5 * lead_speed), 1e-6);
}

TEST(PathTimeGraph, LeadOnABendIsFollowedAlongTheArc) {
  const GuideLine line = circle_arc(40.0, kPi, 8);
  auto lead = along_line(line, "lead", [](double t) { return 32.5 + 8.0 * t; }, [](double t) { return constant(0.0, t); });
  const PathTimeGraph g = build_path_time_graph(line, {}, 0.0, 12.0, {lead}, grid81());
  expect_consistent(g);
  EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::Follow);
  for (int i = 0; i < kPoints; ++i) {
    const double rear = 30.0 + 8.0 * g.grid.time(i);
    // The rear corners sit 0.9 m off the line; on a 40 m radius their arc length differs
    // from the centre line's by 0.9 / 40 * 2.5 m at most.
    EXPECT_NEAR(g.s_max[i], rear - kBuffer, 0.06) << i;
  }
}

TEST(PathTimeGraph, BrakingLeadPullsTheUpperBoundToItsStop) {
  const GuideLine line = straight_line(300.0);
  const double v_lead = 15.0;
  const double decel = 3.0;
  const double t_brake = 1.0;
  const double rear0 = 25.0;
  auto rear = [&](double t) {
    if (t <= t_brake) return rear0 + v_lead * t;
    const double tb = std::min(t - t_brake, v_lead / decel);
    return rear0 + v_lead * t_brake + v_lead * tb - 0.5 * decel * tb * tb;
  };
  auto lead = along_line(line, "braking", [&](double t) { return rear(t) + 2.5; }, [](double t) { return constant(0.0, t); });
  const PathTimeGraph g = build_path_time_graph(line, {}, 0.0, 15.0, {lead}, grid81());
  expect_consistent(g);
  EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::Follow);
  const double stop_rear = rear0 + v_lead * t_brake + v_lead * v_lead / (2 * decel);
  for (int i = 0; i < kPoints; ++i) {
    EXPECT_NEAR(g.s_max[i], rear(g.grid.time(i)) - kBuffer, 1e-6);
    if (i > 0) {
      EXPECT_GE(g.s_max[i], g.s_max[i - 1] - 1e-9);
    }
  }
  EXPECT_NEAR(g.s_max.back(), stop_rear - kBuffer, 1e-6);
}

TEST(PathTimeGraph, CutInFromTheAdjacentLaneBlocksFromTheMomentItsCornerEntersTheCorridor) {
  const GuideLine line = straight_line(300.0);
  // Left lane (d = 3.5), 20 m ahead, 12 m/s; moves to d = 0 over 3 s from t = 0.7 s,
  // so that its front-right corner crosses d = 0.9 at 1.95 s (its centre at 2.9 s).
  const double lane = 3.5;
  auto d = [&](double t) { return lane * (1.0 - std::clamp((t - 0.7) / 3.0, 0.0, 1.0)); };
  const PredictedVehicle cutter = along_line(line, "cutter", [](double t) { return 25.0 + 12.0 * t; }, d);
  const PathTimeGraph g = build_path_time_graph(line, {}, 0.0, 15.0, {cutter}, grid81());
  expect_consistent(g);

  // Independent expectations from the poses: first grid time at which a corner is inside
  // |y| < 0.9, and the (later) time at which the centre alone would say so.
  int first_corner = -1;
  int first_centre = -1;
  for (int i = 0; i < kPoints; ++i) {
    const PredictedPose& p = cutter.poses[i];
    const OrientedBox box{p.x, p.y, p.heading, cutter.length, cutter.width};
    double min_y = 1e9;
    for (const auto& c : box.corners()) min_y = std::min(min_y, std::abs(c[1]));
    if (first_corner < 0 && min_y < 0.9) first_corner = i;
    if (first_centre < 0 && std::abs(p.y) < 0.9 + 0.9) first_centre = i;
  }
  ASSERT_GT(first_corner, 0);
  EXPECT_NEAR(g.grid.time(first_corner), 2.0, 0.05);
  EXPECT_GT(first_centre, first_corner + 1);

  EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::Follow);
  EXPECT_EQ(g.decisions[0].reason, DecisionReason::EntersAhead);
  EXPECT_EQ(g.decisions[0].first_blocked_index, first_corner);
  for (int i = 0; i < kPoints; ++i) {
    if (i < first_corner) {
      EXPECT_TRUE(free_above(g.s_max[i])) << i;
      continue;
    }
    ASSERT_FALSE(free_above(g.s_max[i])) << i;
    // The lowest s it blocks lies within its length; while only its front is in the
    // corridor, ahead of its centre.
    const double centre_x = cutter.poses[i].x;
    EXPECT_GE(g.s_max[i] + kBuffer, centre_x - 2.5 - 0.2) << i;
    EXPECT_LE(g.s_max[i] + kBuffer, centre_x + 2.5) << i;
    if (i == first_corner) {
      EXPECT_GT(g.s_max[i] + kBuffer, centre_x + 1.0);
    }
  }
  // Once in the lane it is an ordinary lead: the bound is its rear minus the buffer.
  EXPECT_NEAR(g.s_max.back(), cutter.poses.back().x - 2.5 - kBuffer, 1e-6);
}

// Straight road along +x, a crossing road along +y at x = 60.
PredictedVehicle crossing_car(const std::string& id, double arrival_s, double speed) {
  // Its front reaches the ego's corridor (y = -0.9) at arrival_s.
  PredictedVehicle v{id, 5.0, 1.8, {}, RightOfWay::Unknown, std::nullopt};
  for (int i = 0; i < kPoints; ++i) {
    const double t = i * kDt;
    v.poses.push_back({t, 60.0, -0.9 - 2.5 + speed * (t - arrival_s), kPi / 2});
  }
  return v;
}

TEST(PathTimeGraph, CrossingVehicleAtAJunctionIsYieldedToWhenTheEgoCannotPassAheadGently) {
  const GuideLine line = straight_line(200.0);
  const PredictedVehicle early = crossing_car("early", 2.95, 10.0);  // ego nominally at 44 m then
  const PathTimeGraph g = build_path_time_graph(line, {}, 0.0, 15.0, {early}, grid81());
  expect_consistent(g);
  EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::Yield);
  EXPECT_EQ(g.decisions[0].reason, DecisionReason::CannotPassAhead);
  // It is in the corridor while its 5 m length sweeps 1.8 m: from 2.95 s to 3.63 s.
  EXPECT_NEAR(g.grid.time(g.decisions[0].first_blocked_index), 3.0, 1e-9);
  EXPECT_NEAR(g.grid.time(g.decisions[0].last_blocked_index), 3.6, 1e-9);
  for (int i = 0; i < kPoints; ++i) {
    const bool crossing = i >= g.decisions[0].first_blocked_index && i <= g.decisions[0].last_blocked_index;
    if (crossing) {
      EXPECT_NEAR(g.s_max[i], 60.0 - 0.9 - kBuffer, 1e-6) << i;  // its side at x = 59.1
    } else {
      EXPECT_TRUE(free_above(g.s_max[i])) << i;
    }
    EXPECT_TRUE(free_below(g.s_min[i]));
  }
}

TEST(PathTimeGraph, CrossingVehicleArrivingAfterTheEgoHasPassedGivesALowerBound) {
  const GuideLine line = straight_line(200.0);
  const PredictedVehicle late = crossing_car("late", 6.5, 10.0);  // ego nominally at 97.5 m
  const PathTimeGraph g = build_path_time_graph(line, {}, 0.0, 15.0, {late}, grid81());
  expect_consistent(g);
  EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::PassAhead);
  EXPECT_EQ(g.decisions[0].reason, DecisionReason::CanPassAhead);
  int bounded = 0;
  for (int i = 0; i < kPoints; ++i) {
    EXPECT_TRUE(free_above(g.s_max[i]));
    if (free_below(g.s_min[i])) continue;
    ++bounded;
    EXPECT_NEAR(g.s_min[i], 60.9 + kBuffer + kEgoLength, 1e-6);  // rear past its far side
    EXPECT_LE(g.s_min[i], 15.0 * g.grid.time(i));                // and the ego's cruise satisfies it
    EXPECT_EQ(g.s_min_obstacle[i], 0);
  }
  EXPECT_GT(bounded, 3);
}

TEST(PathTimeGraph, CrossingVehicleTheEgoCannotStopForIsPassedAheadIfFullAccelerationClearsIt) {
  const GuideLine line = straight_line(200.0);
  // Ego at 20 m/s, 31.6 m before the crossing (it needs 50 m to stop). A car in the
  // corridor from t = 2.0 s is cleared only with full acceleration: at constant speed the
  // ego's rear is then 2.5 m short of the 5 m buffer, which 1 m/s^2 does not make up
  // (+1.8 m) and 2 m/s^2 does (+3.1 m). One entering at 1.0 s 20 m ahead cannot be
  // cleared at all.
  const PredictedVehicle tight = crossing_car("tight", 1.95, 10.0);
  const PathTimeGraph g = build_path_time_graph(line, {}, 28.4, 20.0, {tight}, grid81());
  expect_consistent(g);
  EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::PassAhead);
  EXPECT_EQ(g.decisions[0].reason, DecisionReason::CannotStopBehind);

  const PredictedVehicle hopeless = crossing_car("hopeless", 1.0, 10.0);
  const PathTimeGraph h = build_path_time_graph(line, {}, 40.0, 20.0, {hopeless}, grid81());
  expect_consistent(h);
  EXPECT_EQ(h.decisions[0].decision, ObstacleDecision::Yield);  // safety first
  EXPECT_EQ(h.decisions[0].reason, DecisionReason::Unavoidable);
}

// The junction's rules, when known, take precedence over the dynamics: the ego gives
// way to a car with the right of way even where it could pass ahead gently...
TEST(PathTimeGraph, RightOfWayMakesTheEgoYieldWhereItCouldPassAhead) {
  const GuideLine line = straight_line(200.0);
  PredictedVehicle late = crossing_car("late", 6.5, 10.0);  // dynamics alone: pass ahead
  late.right_of_way = RightOfWay::Obstacle;
  const PathTimeGraph g = build_path_time_graph(line, {}, 0.0, 15.0, {late}, grid81());
  expect_consistent(g);
  EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::Yield);
  EXPECT_EQ(g.decisions[0].reason, DecisionReason::HasRightOfWay);
  int bounded = 0;
  for (int i = 0; i < kPoints; ++i) {
    EXPECT_TRUE(free_below(g.s_min[i])) << i;
    if (free_above(g.s_max[i])) continue;
    ++bounded;
    EXPECT_NEAR(g.s_max[i], 60.0 - 0.9 - kBuffer, 1e-6) << i;
  }
  EXPECT_GT(bounded, 3);
}

// ...and does not brake for one that gives way to it, unless that one is already across
// the ego's lane.
TEST(PathTimeGraph, ACrossingCarThatGivesWayIsIgnoredUnlessAlreadyAcross) {
  const GuideLine line = straight_line(200.0);
  PredictedVehicle early = crossing_car("early", 2.95, 10.0);  // dynamics alone: yield
  early.right_of_way = RightOfWay::Ego;
  const PathTimeGraph h = build_path_time_graph(line, {}, 0.0, 15.0, {early}, grid81());
  expect_consistent(h);
  EXPECT_EQ(h.decisions[0].decision, ObstacleDecision::Ignore);
  EXPECT_EQ(h.decisions[0].reason, DecisionReason::GivesWay);
  for (int i = 0; i < kPoints; ++i) EXPECT_TRUE(free_above(h.s_max[i]) && free_below(h.s_min[i])) << i;

  PredictedVehicle inside = crossing_car("inside", 0.0, 1.0);
  inside.right_of_way = RightOfWay::Ego;
  const PathTimeGraph k = build_path_time_graph(line, {}, 20.0, 10.0, {inside}, grid81());
  EXPECT_NE(k.decisions[0].reason, DecisionReason::GivesWay);
  EXPECT_FALSE(free_above(k.s_max[0]));
}

// Mutual wait: a car standing at its stop line that gives way to the ego (SUMO's link
// priorities) while its front corner pokes into the ego's corridor at a tight junction.
// Bounding the ego by it would have both wait for each other; waits_at_link lets the ego
// go, as SUMO's junction model does (the major link goes first).
TEST(PathTimeGraph, ACarWaitingAtItsLinkForTheEgoDoesNotHoldTheEgo) {
  const GuideLine line = straight_line(200.0);
  PredictedVehicle waiting{"waiting", 5.0, 1.8, {}, RightOfWay::Ego, std::nullopt};
  for (int i = 0; i < kPoints; ++i) waiting.poses.push_back({i * kDt, 30.0, -0.5 - 2.5, kPi / 2});  // front at d = -0.5
  const PathTimeGraph held = build_path_time_graph(line, {}, 0.0, 0.0, {waiting}, grid81());
  EXPECT_NE(held.decisions[0].reason, DecisionReason::GivesWay);
  EXPECT_FALSE(free_above(held.s_max[0]));  // both would wait
  waiting.waits_at_link = true;
  const PathTimeGraph goes = build_path_time_graph(line, {}, 0.0, 0.0, {waiting}, grid81());
  EXPECT_EQ(goes.decisions[0].reason, DecisionReason::GivesWay);
  for (int i = 0; i < kPoints; ++i) EXPECT_TRUE(free_above(goes.s_max[i])) << i;
  // Without the right of way (equal or the other's priority) the flag does not apply.
  waiting.right_of_way = RightOfWay::Unknown;
  EXPECT_FALSE(free_above(build_path_time_graph(line, {}, 0.0, 0.0, {waiting}, grid81()).s_max[0]));
}

// The lanes say where a vehicle can meet the path (a crossing only in the conflict zone):
// a footprint outside [block_from_s, block_to_s] never bounds s.
TEST(PathTimeGraph, AFootprintOutsideItsBlockWindowNeverBlocks) {
  const GuideLine line = straight_line(200.0);
  PredictedVehicle standing = along_line(line, "standing", [](double) { return 40.0; }, [](double) { return 0.0; });
  standing.block_from_s = 100.0;
  const PathTimeGraph outside = build_path_time_graph(line, {}, 0.0, 5.0, {standing}, grid81());
  EXPECT_EQ(outside.decisions[0].reason, DecisionReason::NeverInCorridor);
  for (int i = 0; i < kPoints; ++i) EXPECT_TRUE(free_above(outside.s_max[i])) << i;
  standing.block_from_s = 30.0;
  standing.block_to_s = 50.0;
  const PathTimeGraph inside = build_path_time_graph(line, {}, 0.0, 5.0, {standing}, grid81());
  EXPECT_EQ(inside.decisions[0].decision, ObstacleDecision::Follow);
  EXPECT_NEAR(inside.s_max[0], 40.0 - 2.5 - kBuffer, 0.2);
  standing.block_to_s = 10.0;  // from > to: rejected, naming the fields
  EXPECT_THROW(build_path_time_graph(line, {}, 0.0, 5.0, {standing}, grid81()), std::invalid_argument);
}

// A yield line (a stop line, a wait point inside the junction) replaces the buffer when
// it lies before the car and the ego has not passed it; otherwise the buffer holds.
TEST(PathTimeGraph, ARightOfWayYieldWaitsAtItsYieldLine) {
  const GuideLine line = straight_line(200.0);
  PredictedVehicle late = crossing_car("late", 6.5, 10.0);
  late.right_of_way = RightOfWay::Obstacle;
  const auto bounds = [&](double ego_s, double ego_v, std::optional<double> yield_line) {
    late.yield_line_s = yield_line;
    const PathTimeGraph g = build_path_time_graph(line, {}, ego_s, ego_v, {late}, grid81());
    EXPECT_EQ(g.decisions[0].reason, DecisionReason::HasRightOfWay);
    std::vector<double> bounded;
    for (int i = 0; i < kPoints; ++i)
      if (!free_above(g.s_max[i])) bounded.push_back(g.s_max[i]);
    EXPECT_GT(bounded.size(), 3u);
    return bounded;
  };
  for (double b : bounds(0.0, 15.0, 50.0)) EXPECT_DOUBLE_EQ(b, 50.0);  // 10 m before the car
  for (double b : bounds(0.0, 15.0, 62.0)) EXPECT_NEAR(b, 60.0 - 0.9 - kBuffer, 1e-6);  // beyond its side
  for (double b : bounds(51.0, 3.0, 50.0)) EXPECT_NEAR(b, 60.0 - 0.9 - kBuffer, 1e-6);  // already passed
}

// The rule's own test is full braking, without the jerk ramp: at 10 m/s the ego stops in
// 12.5 m that way (17.3 m ramping at 4 m/s^3); a line 14 m ahead is still yielded at, and
// so is one 12 m ahead (within the 1 m tolerance), but not one 11 m ahead. Physics
// overrides the rule: a car the ego can no longer stop for is passed ahead.
TEST(PathTimeGraph, ARightOfWayYieldNeedsFullBrakingToStopInTime) {
  const GuideLine line = straight_line(200.0);
  for (const auto& [line_m, yields] : {std::pair{14.0, true}, {12.0, true}, {11.0, false}}) {
    PredictedVehicle near = crossing_car("near", 3.0, 10.0);
    near.right_of_way = RightOfWay::Obstacle;
    near.yield_line_s = 40.0 + line_m;
    const PathTimeGraph y = build_path_time_graph(line, {}, 40.0, 10.0, {near}, grid81());
    EXPECT_EQ(y.decisions[0].reason == DecisionReason::HasRightOfWay, yields) << line_m;
    if (!yields) continue;
    EXPECT_DOUBLE_EQ(y.s_max[y.decisions[0].first_blocked_index], 40.0 + line_m) << line_m;
  }
  PredictedVehicle tight = crossing_car("tight", 1.95, 10.0);
  tight.right_of_way = RightOfWay::Obstacle;
  const PathTimeGraph m = build_path_time_graph(line, {}, 28.4, 20.0, {tight}, grid81());
  EXPECT_EQ(m.decisions[0].decision, ObstacleDecision::PassAhead);
  EXPECT_EQ(m.decisions[0].reason, DecisionReason::CannotStopBehind);
}

TEST(PathTimeGraph, OncomingCarInTheOtherLaneOfACurvyRoadNeverBlocks) {
  for (const double radius : {15.0, 50.0}) {
    const GuideLine line = circle_arc(radius, kPi, 8);
    const double length = line.length();
    // Oncoming in the left lane (d = 3.5 m): from the far end towards the ego at 15 m/s.
    auto oncoming = along_line(line, "oncoming", [&](double t) { return length - 2.0 - 15.0 * t; },
                               [](double t) { return constant(3.5, t); }, true);
    // Its twin drifting half into the ego's lane does block: the test can fail.
    auto drifting = along_line(line, "drifting", [&](double t) { return length - 2.0 - 15.0 * t; },
                               [](double t) { return constant(1.5, t); }, true);
    const PathTimeGraph g = build_path_time_graph(line, {}, 0.0, 10.0, {oncoming, drifting}, grid81());
    expect_consistent(g);
    EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::Ignore) << radius;
    EXPECT_EQ(g.decisions[0].reason, DecisionReason::NeverInCorridor) << radius;
    EXPECT_EQ(g.decisions[0].first_blocked_index, -1);
    for (const BlockedRegion& b : g.blocked) EXPECT_NE(b.obstacle, 0);
    EXPECT_EQ(g.decisions[1].decision, ObstacleDecision::Yield) << radius;
    EXPECT_EQ(g.decisions[1].reason, DecisionReason::AheadInLane) << radius;
    for (int i = 0; i < kPoints; ++i) EXPECT_NE(g.s_max_obstacle[i], 0);
  }
}

TEST(PathTimeGraph, VehicleCrossingBothLegsOfAHairpinBlocksBoth) {
  // Straight 40 m, a 180-degree turn over 30 m (kappa 0 at both ends), straight 40 m
  // back. A car crossing both legs at x = 20 must block each in turn, although its
  // projection is tracked from the first leg.
  const GuideLine line = hairpin_line(40.0, 30.0);
  const double gap = line.knots()[3].y;  // between the legs
  ASSERT_GT(gap, 10.0);
  PredictedVehicle car{"across", 4.0, 1.8, {}, RightOfWay::Unknown, std::nullopt};
  for (int i = 0; i < kPoints; ++i) car.poses.push_back({i * kDt, 20.0, -6.0 + 4.0 * i * kDt, kPi / 2});
  const PathTimeGraph g = build_path_time_graph(line, {}, 0.0, 5.0, {car}, grid81());
  expect_consistent(g);
  const double s_first = 20.0;
  const double s_second = line.project(20.0, gap, 100.0).s;  // on the return leg
  ASSERT_NEAR(s_second, 40.0 + 30.0 + (line.knots()[2].x - 20.0), 1e-6);
  int first_leg = 0;
  int second_leg = 0;
  for (const BlockedRegion& b : g.blocked) {
    const double centre = 0.5 * (b.s_lo + b.s_hi);
    if (std::abs(centre - s_first) < 0.05) ++first_leg;
    if (std::abs(centre - s_second) < 0.05) ++second_leg;
    EXPECT_NEAR(b.s_hi - b.s_lo, 1.8, 1e-6);
  }
  // In the corridor while its 4 m length sweeps 1.8 m at 4 m/s: 1.45 s, 14 or 15 grid times.
  EXPECT_GE(first_leg, 14);
  EXPECT_GE(second_leg, 14);
  EXPECT_EQ(first_leg + second_leg, static_cast<int>(g.blocked.size()));
}

TEST(PathTimeGraph, TrafficAlongsideInTheNextLaneNeverBlocksUnlessTheMarginReachesIt) {
  const GuideLine line = circle_arc(60.0, kPi / 2, 4);
  // A 2.6 m wide truck in the right lane (3.2 m off), alongside the ego at its speed.
  auto truck = along_line(line, "truck", [](double t) { return 4.0 + 12.0 * t; }, [](double t) { return constant(-3.2, t); });
  truck.width = 2.6;
  truck.length = 12.0;
  const PathTimeGraph g = build_path_time_graph(line, {}, 5.0, 12.0, {truck}, grid81());
  EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::Ignore);
  EXPECT_EQ(g.decisions[0].reason, DecisionReason::NeverInCorridor);
  EXPECT_TRUE(g.blocked.empty());
  // Its edge is 1.9 m off the line: a 1.1 m lateral margin (corridor half-width 2.0 m)
  // reaches it, and then it overlaps the ego: the ego lets it go ahead.
  PathTimeOptions wide;
  wide.lateral_margin_m = 1.1;
  const PathTimeGraph h = build_path_time_graph(line, {}, 5.0, 12.0, {truck}, grid81(), wide);
  EXPECT_EQ(static_cast<int>(h.blocked.size()), kPoints);
  EXPECT_EQ(h.decisions[0].decision, ObstacleDecision::Yield);
}

TEST(PathTimeGraph, VehicleBehindTheEgoIsIgnored) {
  const GuideLine line = straight_line(300.0);
  const double s0 = 50.0;
  // Same lane, its front 8 m behind the ego's rear, faster than the ego.
  auto follower = along_line(line, "behind", [&](double t) { return s0 - kEgoLength - 8.0 - 2.5 + 17.0 * t; },
                             [](double t) { return constant(0.0, t); });
  const PathTimeGraph g = build_path_time_graph(line, {}, s0, 15.0, {follower}, grid81());
  expect_consistent(g);
  EXPECT_FALSE(g.blocked.empty());  // it is in the corridor...
  EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::Ignore);  // ...but not the ego's to avoid
  EXPECT_EQ(g.decisions[0].reason, DecisionReason::BehindEgo);
  for (int i = 0; i < kPoints; ++i) {
    EXPECT_TRUE(free_above(g.s_max[i]));
    EXPECT_TRUE(free_below(g.s_min[i]));
  }
}

// A car standing crosswise (heading +y) with its centre on the line at s = 60 m: its
// footprint covers s in [59.1, 60.9] of the corridor.
PredictedVehicle standing_crosswise(const std::string& id) {
  PredictedVehicle v{id, 5.0, 1.8, {}, RightOfWay::Unknown, std::nullopt};
  for (int i = 0; i < kPoints; ++i) v.poses.push_back({i * kDt, 60.0, 0.0, kPi / 2});
  return v;
}

TEST(PathTimeGraph, ACarStandingCrosswiseBehindTheEgoNeverBoundsIt) {
  // Braunschweig (study at c349dc9): a queued car's corner reached the guide line behind
  // the standing ego; decided as an unavoidable crossing it set s_max 23 m behind the
  // ego's front, and the ego stood for the rest of the run.
  const GuideLine line = straight_line(200.0);
  const double s0 = 70.0;  // rear at 65 m
  const PathTimeGraph g = build_path_time_graph(line, {}, s0, 0.0, {standing_crosswise("queued")}, grid81());
  expect_consistent(g);
  EXPECT_FALSE(g.blocked.empty());  // its footprint is in the corridor...
  EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::Ignore);  // ...behind the ego
  EXPECT_EQ(g.decisions[0].reason, DecisionReason::BehindEgo);
  for (int i = 0; i < kPoints; ++i) EXPECT_TRUE(free_above(g.s_max[i])) << i;
}

TEST(PathTimeGraph, AConflictUnderTheEgosBodyGivesNoBoundBehindItsFront) {
  // The ego stands across a crossing lane (its body covers s in [57, 62]) and a car comes
  // along that lane: standing cannot get the ego out of its way, only driving on can.
  const GuideLine line = straight_line(200.0);
  const double s0 = 62.0;
  const PathTimeGraph g = build_path_time_graph(line, {}, s0, 0.0, {crossing_car("towards", 2.0, 5.0)}, grid81());
  expect_consistent(g);
  EXPECT_FALSE(g.blocked.empty());
  EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::Ignore);
  for (int i = 0; i < kPoints; ++i) EXPECT_TRUE(free_above(g.s_max[i])) << i;
}

TEST(PathTimeGraph, ACarMergingInBesideTheEgosFrontStillHoldsIt) {
  // Its footprint reaches past the ego's front (rear 2 m behind it, front 3 m ahead),
  // half in the corridor, pulling ahead at 3 m/s: the ego waits for it to clear (the
  // first version of the rule above dropped this bound too: 11 collisions in Braunschweig).
  const GuideLine line = straight_line(200.0);
  const double s0 = 60.0;
  auto merging = along_line(line, "merging", [&](double t) { return s0 + 0.5 + 3.0 * t; },
                            [](double t) { return constant(1.5, t); });
  const PathTimeGraph g = build_path_time_graph(line, {}, s0, 0.0, {merging}, grid81());
  expect_consistent(g);
  EXPECT_NE(g.decisions[0].decision, ObstacleDecision::Ignore);
  EXPECT_LT(g.s_max[0], s0);
  EXPECT_NEAR(g.s_max[0], s0 - 2.0 - kBuffer, 0.05);
}

TEST(PathTimeGraph, ACrossingCarThatWillDriveThroughTheEgoMustBeCleared) {
  // The ego stands with its front in the middle of a crossing lane (s in [59.1, 60.9]),
  // a car with the right of way comes along it: a yield would keep the ego where the car
  // will be (Braunschweig: an unavoidable yield stopped the ego in a junction and the
  // crossing car hit it, 11 collision steps). It must clear, and the bound says so.
  const GuideLine line = straight_line(200.0);
  PredictedVehicle car = crossing_car("priority", 2.0, 5.0);
  car.right_of_way = RightOfWay::Obstacle;
  const PathTimeGraph g = build_path_time_graph(line, {}, 60.0, 0.0, {car}, grid81());
  expect_consistent(g);
  EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::PassAhead);
  EXPECT_EQ(g.decisions[0].reason, DecisionReason::OverEgo);
  EXPECT_TRUE(g.decisions[0].must_clear);
  const int k = g.decisions[0].first_blocked_index;
  EXPECT_NEAR(g.s_min[k], 60.9 + kEgoLength, 0.05);  // out of its way, no buffer
  for (int i = 0; i < kPoints; ++i) EXPECT_TRUE(free_above(g.s_max[i])) << i;
  // 20 m before it at 10 m/s the ego can still stop: it yields, as before.
  const PathTimeGraph before = build_path_time_graph(line, {}, 40.0, 10.0, {car}, grid81());
  EXPECT_EQ(before.decisions[0].decision, ObstacleDecision::Yield);
  EXPECT_FALSE(before.decisions[0].must_clear);
}

TEST(PathTimeGraph, ACarJustAheadOfTheEgoStillHoldsItWithinTheBuffer) {
  // The rule above is about the ego's own position: a car whose near end is ahead of the
  // ego's front bounds it even where the buffer puts the bound behind that front.
  const GuideLine line = straight_line(200.0);
  const double s0 = 57.0;  // 2.1 m before the crosswise car
  const PathTimeGraph g = build_path_time_graph(line, {}, s0, 0.0, {standing_crosswise("ahead")}, grid81());
  expect_consistent(g);
  EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::Yield);
  for (int i = 0; i < kPoints; ++i) EXPECT_NEAR(g.s_max[i], 59.1 - kBuffer, 1e-6) << i;
}

TEST(PathTimeGraph, VehicleBehindThatOvertakesAndCutsInAheadIsFollowedFromItsCutIn) {
  const GuideLine line = straight_line(400.0);
  const double s0 = 50.0;
  // Starts 10 m behind the ego in its lane at 25 m/s, pulls out to the left lane over
  // 0.5-1.5 s, passes, and pulls back in over 4-5 s, well ahead of the ego (15 m/s).
  auto d = [](double t) { return 3.5 * (std::clamp((t - 0.5) / 1.0, 0.0, 1.0) - std::clamp((t - 4.0) / 1.0, 0.0, 1.0)); };
  auto overtaker = along_line(line, "overtaker", [&](double t) { return s0 - kEgoLength - 10.0 - 2.5 + 25.0 * t; }, d);
  const PathTimeGraph g = build_path_time_graph(line, {}, s0, 15.0, {overtaker}, grid81());
  expect_consistent(g);
  const ObstacleDecisionRecord& r = g.decisions[0];
  EXPECT_EQ(r.first_blocked_index, 0);  // behind the ego in its lane at first
  EXPECT_EQ(r.decision, ObstacleDecision::Follow);
  EXPECT_EQ(r.reason, DecisionReason::EntersAhead);
  EXPECT_GT(g.grid.time(r.decision_index), 4.0);
  EXPECT_LT(g.grid.time(r.decision_index), 5.0);
  for (int i = 0; i < kPoints; ++i) {
    EXPECT_TRUE(free_below(g.s_min[i]));
    EXPECT_EQ(free_above(g.s_max[i]), i < r.decision_index) << i;
  }
}

TEST(PathTimeGraph, OnlyTimesRelativeToTheGridStartMatter) {
  const GuideLine line = straight_line(200.0);
  const PredictedVehicle car = crossing_car("car", 2.95, 10.0);
  PredictedVehicle shifted = car;
  for (PredictedPose& p : shifted.poses) p.t_s += 100.0;
  const PathTimeGraph a = build_path_time_graph(line, {}, 0.0, 15.0, {car}, grid81());
  const PathTimeGraph b = build_path_time_graph(line, {}, 0.0, 15.0, {shifted}, TimeGrid{100.0, kDt, kPoints});
  EXPECT_EQ(a.decisions[0].decision, b.decisions[0].decision);
  ASSERT_EQ(a.blocked.size(), b.blocked.size());
  for (int i = 0; i < kPoints; ++i) EXPECT_NEAR(a.s_max[i], b.s_max[i], 1e-6);
  EXPECT_NEAR(b.blocked.front().t_s, 100.0 + a.blocked.front().t_s, 1e-9);
}

TEST(PathTimeGraph, VehicleLeavingTheSceneStopsBounding) {
  const GuideLine line = straight_line(300.0);
  auto lead = along_line(line, "leaves", [](double t) { return 32.5 + 3.0 * t; }, [](double t) { return constant(0.0, t); },
                         false, 4.0);
  const PathTimeGraph g = build_path_time_graph(line, {}, 0.0, 10.0, {lead}, grid81());
  for (int i = 0; i < kPoints; ++i) EXPECT_EQ(free_above(g.s_max[i]), g.grid.time(i) > 4.0 + 1e-9) << i;
}

TEST(PathTimeGraph, PassingAheadThatWouldCrossAFollowBoundGivesWayToSafety) {
  const GuideLine line = straight_line(200.0);
  // A stopped car at 40 m (ego must stay <= 35 m) and a crossing car at x = 60 that the
  // ego alone would pass ahead of.
  PredictedVehicle stopped{"stopped", 5.0, 1.8, {{0.0, 42.5, 0.0, 0.0}, {8.0, 42.5, 0.0, 0.0}}, RightOfWay::Unknown, std::nullopt};
  const PredictedVehicle late = crossing_car("late", 6.5, 10.0);
  const PathTimeGraph g = build_path_time_graph(line, {}, 0.0, 15.0, {stopped, late}, grid81());
  expect_consistent(g);
  EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::Follow);
  EXPECT_EQ(g.decisions[1].decision, ObstacleDecision::Yield);
  EXPECT_EQ(g.decisions[1].reason, DecisionReason::Contradictory);
  EXPECT_EQ(g.contradictions_resolved, 1);
  for (int i = 0; i < kPoints; ++i) {
    EXPECT_TRUE(free_below(g.s_min[i]));
    EXPECT_NEAR(g.s_max[i], 35.0, 1e-6);
  }
}

TEST(PathTimeGraph, RandomTrafficKeepsEveryBoundConsistentWithItsDecisions) {
  const GuideLine line = circle_arc(30.0, 1.5 * kPi, 12);
  const LineProjector projector(line);
  std::mt19937 rng(2019);
  std::uniform_real_distribution<double> s_start(0.0, line.length());
  std::uniform_real_distribution<double> lateral(-6.0, 6.0);
  std::uniform_real_distribution<double> speed(-15.0, 20.0);
  std::uniform_real_distribution<double> turn(-kPi, kPi);
  PathTimeOptions options;
  options.time_gap_s = 1.0;
  int compared = 0;
  int oracle_blocked = 0;
  for (int batch = 0; batch < 20; ++batch) {
    std::vector<PredictedVehicle> traffic;
    for (int j = 0; j < 30; ++j) {
      const double s = s_start(rng), d = lateral(rng), v = speed(rng), yaw = turn(rng);
      const bool aligned = j % 3 != 0;  // two thirds follow the road, the rest go anywhere
      PredictedVehicle p{"v" + std::to_string(j), 4.0 + j % 4, 1.7 + 0.1 * (j % 3), {}, RightOfWay::Unknown, std::nullopt};
      for (int i = 0; i < kPoints; ++i) {
        const double t = i * kDt;
        if (aligned) {
          const GuidePoint g = line.evaluate(std::clamp(s + v * t, 0.0, line.length()));
          p.poses.push_back({t, g.x - d * std::sin(g.theta), g.y + d * std::cos(g.theta), g.theta + (v < 0 ? kPi : 0.0)});
        } else {
          const GuidePoint g = line.evaluate(s);
          p.poses.push_back({t, g.x + v * t * std::cos(yaw), g.y + v * t * std::sin(yaw), yaw + (v < 0 ? kPi : 0.0)});
        }
      }
      traffic.push_back(std::move(p));
    }
    const EgoGeometry ego{4.5, 1.9};
    const double s0 = 20.0;
    const PathTimeGraph g = build_path_time_graph(projector, ego, s0, 12.0, traffic, grid81(), options);
    expect_consistent(g);
    ASSERT_EQ(g.decisions.size(), traffic.size());
    // Against an exact oracle: interior points of every footprint projected with
    // GuideLine::project (global nearest, no hints); the graph's tracking, its global
    // re-anchoring and its skipping of distant vehicles must find the same regions.
    if (batch < 2) {
      std::map<std::pair<int, int>, const BlockedRegion*> found;
      for (const BlockedRegion& b : g.blocked) found[{b.obstacle, b.time_index}] = &b;
      const double h = 0.5 * ego.width_m;
      for (std::size_t j = 0; j < traffic.size(); ++j) {
        for (int i = 0; i < kPoints; ++i) {
          const auto snapshot = snapshot_at(traffic[j], i * kDt);
          if (!snapshot) continue;
          const OrientedBox& box = snapshot->box;
          const auto it = found.find({static_cast<int>(j), i});
          const FrenetPoint c = line.project(box.cx, box.cy);
          if (std::abs(c.d) > h + 0.5 * std::hypot(box.length, box.width) + 0.5) {
            EXPECT_TRUE(it == found.end()) << "vehicle " << j << " at " << i << " is " << c.d << " m off";
            continue;
          }
          double min_abs_d = 1e9;
          double lo = 1e9;
          double hi = -1e9;
          const int nl = 16;
          const int nw = 6;
          for (int a = 0; a <= nl; ++a) {
            for (int w = 0; w <= nw; ++w) {
              const double u = box.length * (static_cast<double>(a) / nl - 0.5);
              const double v = box.width * (static_cast<double>(w) / nw - 0.5);
              const FrenetPoint f = line.project(box.cx + u * std::cos(box.heading) - v * std::sin(box.heading),
                                                 box.cy + u * std::sin(box.heading) + v * std::cos(box.heading));
              if (f.s <= 0.0 || f.s >= line.length()) continue;
              min_abs_d = std::min(min_abs_d, std::abs(f.d));
              if (std::abs(f.d) < h) {
                lo = std::min(lo, f.s);
                hi = std::max(hi, f.s);
              }
            }
          }
          if (std::abs(min_abs_d - h) < 0.05) continue;  // grazing: either answer is fine
          ++compared;
          if (min_abs_d < h) {
            ++oracle_blocked;
            ASSERT_TRUE(it != found.end()) << "missed vehicle " << j << " at " << i;
            // The region covers every interior point the oracle sees in the corridor, and
            // not much more (the oracle's grid underestimates slanted edges' crossings).
            EXPECT_LE(it->second->s_lo, lo + 0.05) << "vehicle " << j << " at " << i;
            EXPECT_GE(it->second->s_hi, hi - 0.05) << "vehicle " << j << " at " << i;
            EXPECT_GE(it->second->s_lo, lo - 0.5) << "vehicle " << j << " at " << i;
            EXPECT_LE(it->second->s_hi, hi + 0.5) << "vehicle " << j << " at " << i;
          } else {
            EXPECT_TRUE(it == found.end()) << "spurious vehicle " << j << " at " << i;
          }
        }
      }
    }
    std::vector<int> blocked_count(traffic.size(), 0);
    for (const BlockedRegion& b : g.blocked) {
      ASSERT_LE(b.s_lo, b.s_hi);
      ASSERT_GE(b.s_lo, 0.0);
      ASSERT_LE(b.s_hi, line.length());
      ++blocked_count[b.obstacle];
      const ObstacleDecision d = g.decisions[b.obstacle].decision;
      // Every upper-bounding obstacle is respected with at least the standstill buffer
      // where it is ahead of the ego's front (the ego cannot get behind one that is not).
      if ((d == ObstacleDecision::Follow || d == ObstacleDecision::Yield) &&
          b.time_index >= g.decisions[b.obstacle].decision_index && b.s_hi > s0) {
        EXPECT_LE(g.s_max[b.time_index], b.s_lo - options.standstill_buffer_m + 1e-9);
      }
    }
    for (std::size_t j = 0; j < traffic.size(); ++j) {
      const auto& r = g.decisions[j];
      EXPECT_EQ(r.reason == DecisionReason::NeverInCorridor, blocked_count[j] == 0) << j;
      if (blocked_count[j] > 0) {
        EXPECT_LE(r.first_blocked_index, r.last_blocked_index);
        EXPECT_LE(r.first_blocked_index, r.decision_index);
        EXPECT_LE(r.decision_index, r.last_blocked_index);
      }
    }
    for (const BlockedRegion& b : g.blocked)  // no upper bound from behind the ego's front
      EXPECT_FALSE(g.s_max_obstacle[b.time_index] == b.obstacle && b.s_hi <= s0)
          << "vehicle " << b.obstacle << " at " << b.time_index;
    for (int i = 0; i < kPoints; ++i) {
      if (g.s_min_obstacle[i] >= 0) {
        EXPECT_EQ(g.decisions[g.s_min_obstacle[i]].decision, ObstacleDecision::PassAhead);
      }
      if (g.s_max_obstacle[i] >= 0) {
        EXPECT_NE(g.decisions[g.s_max_obstacle[i]].decision, ObstacleDecision::PassAhead);
      }
    }
  }
  EXPECT_GT(oracle_blocked, 100);            // the batch does exercise blocking...
  EXPECT_GT(compared - oracle_blocked, 100);  // ...and footprints near the line that do not
}

TEST(PathTimeGraph, AVehiclesOwnLateralMarginWidensTheCorridorForItAlone) {
  // osm-town's wait point: a car standing oncoming, its near edge 0.95 m off the guide
  // line (the ego's corridor reaches 0.9 m), where SUMO drives the ego 0.2 m off the
  // line towards it. Outside the line's corridor; with its own 0.2 m margin it holds the
  // ego, and a second car beside it, without one, still never blocks.
  const GuideLine line = straight_line(200.0);
  auto waiting = along_line(line, "waiting", [](double t) { return constant(60.0, t); },
                            [](double t) { return constant(-1.85, t); }, true);
  auto other = along_line(line, "other", [](double t) { return constant(80.0, t); },
                          [](double t) { return constant(-1.85, t); }, true);
  const PathTimeGraph plain = build_path_time_graph(line, {}, 5.0, 10.0, {waiting, other}, grid81());
  EXPECT_EQ(plain.decisions[0].reason, DecisionReason::NeverInCorridor);
  waiting.lateral_margin_m = 0.2;
  const PathTimeGraph g = build_path_time_graph(line, {}, 5.0, 10.0, {waiting, other}, grid81());
  EXPECT_EQ(g.decisions[0].decision, ObstacleDecision::Yield);
  EXPECT_EQ(g.decisions[1].reason, DecisionReason::NeverInCorridor);
  EXPECT_LE(g.s_max[0], 60.0 - 2.5 - kBuffer + 1e-9);
  expect_consistent(g);
}

TEST(PathTimeGraph, RejectsBadInputNamingTheField) {
  const GuideLine line = straight_line(100.0);
  auto message = [&](const EgoGeometry& ego, double v0, const std::vector<PredictedVehicle>& p, const TimeGrid& grid,
                     const PathTimeOptions& options) {
    try {
      build_path_time_graph(line, ego, 0.0, v0, p, grid, options);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const PredictedVehicle ok{"ok", 5.0, 1.8, {{0.0, 20.0, 0.0, 0.0}}, RightOfWay::Unknown, std::nullopt};
  EXPECT_NE(message({5.0, -1.0}, 10.0, {}, grid81(), {}).find("ego.width_m"), std::string::npos);
  EXPECT_NE(message({}, -1.0, {}, grid81(), {}).find("ego_v0"), std::string::npos);
  EXPECT_NE(message({}, 10.0, {}, {0.0, 0.0, 81}, {}).find("grid.dt_s"), std::string::npos);
  EXPECT_NE(message({}, 10.0, {}, {0.0, 0.1, 0}, {}).find("grid.num_points"), std::string::npos);
  PathTimeOptions bad;
  bad.standstill_buffer_m = std::nan("");
  EXPECT_NE(message({}, 10.0, {}, grid81(), bad).find("options.standstill_buffer_m"), std::string::npos);
  PredictedVehicle unordered{"u7", 5.0, 1.8, {{0.0, 0, 0, 0}, {1.0, 1, 0, 0}, {0.5, 2, 0, 0}}, RightOfWay::Unknown, std::nullopt};
  EXPECT_NE(message({}, 10.0, {ok, unordered}, grid81(), {}).find("predictions[1] ('u7').poses[2].t_s"), std::string::npos);
  PredictedVehicle thin{"thin", 5.0, 0.0, {{0.0, 0, 0, 0}}, RightOfWay::Unknown, std::nullopt};
  EXPECT_NE(message({}, 10.0, {thin}, grid81(), {}).find("predictions[0] ('thin').width"), std::string::npos);
  PredictedVehicle empty{"empty", 5.0, 1.8, {}, RightOfWay::Unknown, std::nullopt};
  EXPECT_NE(message({}, 10.0, {empty}, grid81(), {}).find("poses"), std::string::npos);
  PredictedVehicle wide = ok;
  wide.lateral_margin_m = -0.1;
  EXPECT_NE(message({}, 10.0, {wide}, grid81(), {}).find("predictions[0] ('ok').lateral_margin_m"), std::string::npos);
  wide.lateral_margin_m = 5.2;  // with the ego's 0.9 m, past max_lateral_m (6 m)
  EXPECT_NE(message({}, 10.0, {wide}, grid81(), {}).find("lateral_margin_m"), std::string::npos);
  EXPECT_THROW(build_path_time_graph(GuideLine{}, {}, 0.0, 10.0, {}, grid81()), std::invalid_argument);
  EXPECT_EQ(validate_input({}, 0.0, 10.0, {ok}, grid81(), {}), "");
}

TEST(PathTimeGraph, DecisionNamesAreStable) {
  EXPECT_STREQ(to_string(ObstacleDecision::Follow), "follow");
  EXPECT_STREQ(to_string(ObstacleDecision::PassAhead), "pass_ahead");
  EXPECT_STREQ(to_string(DecisionReason::BehindEgo), "behind_ego");
  EXPECT_STREQ(to_string(DecisionReason::Contradictory), "contradictory");
  EXPECT_STREQ(to_string(DecisionReason::HasRightOfWay), "has_right_of_way");
  EXPECT_STREQ(to_string(DecisionReason::GivesWay), "gives_way");
  EXPECT_STREQ(to_string(DecisionReason::OverEgo), "over_ego");
}

}  // namespace
}  // namespace inlane
