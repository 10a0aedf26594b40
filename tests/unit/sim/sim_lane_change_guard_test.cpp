// Which neighbour lanes a SUMO lane change into would break the lateral limit
// (sim/control/lane_change_guard.hpp): a two-lane road, 200 m straight, then a left bend
// whose inner lane 1 (R 25 m) is tighter than the outer lane 0 (R 30 m). No SUMO.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "sim/control/lane_change_guard.hpp"
#include "tests/support/lane_shapes.hpp"

namespace inlane::sim {
namespace {

class BendRoad {
 public:
  BendRoad() {
    for (int lane = 0; lane < 2; ++lane) {
      const double radius = lane == 0 ? 30.0 : 25.0;
      const double y = 30.0 - radius;  // both bends turn about (200, 30)
      const std::string r = "r_" + std::to_string(lane), b = "b_" + std::to_string(lane);
      add(r, "r", {{0, y}, {200, y}}, {{b, ""}});
      std::vector<Point2> bend;
      for (int k = 0; k <= 60; ++k) {
        const double phi = -M_PI / 2 + k * M_PI / 60;  // half a turn, drawn every 3 degrees
        bend.push_back({200 + radius * std::cos(phi), 30 + radius * std::sin(phi)});
      }
      add(b, "b", bend, {});
    }
  }
  LaneLookup lookup() const {
    return [this](const std::string& id) -> const LaneInfo& { return lanes_.at(id); };
  }

 private:
  void add(const std::string& id, const std::string& edge, std::vector<Point2> shape, std::vector<LaneLink> links) {
    lanes_[id] = test_lanes::lane_from_shape(id, edge, std::move(shape), std::move(links));
  }
  std::map<std::string, LaneInfo> lanes_;
};

EgoState car(const std::string& lane, double pos, double v) {
  EgoState e;
  e.lane_id = lane;
  e.lane_pos_m = pos;
  e.speed_mps = v;
  e.route_edges_ahead = lane[0] == 'r' ? std::vector<std::string>{"b"} : std::vector<std::string>{};
  return e;
}

LaneChangeGuardOptions options() {
  LaneChangeGuardOptions o;
  o.limits.ac_max_mps2 = 2.0;
  return o;
}

TEST(LaneChangeGuard, TheInnerLaneOfABendIsAHazardAtTheOuterLanesLimit) {
  BendRoad road;
  LaneChangeGuard guard(options(), road.lookup());
  // 7.5 m/s: 1.88 m/s^2 on the outer lane, 2.25 on the inner one.
  const LaneChangeHazard outer = guard.assess(car("b_0", 20.0, 7.5));
  EXPECT_TRUE(outer.left);
  EXPECT_FALSE(outer.right) << "there is no lane right of lane 0";
  // From the inner lane, the outer one is no hazard at the inner lane's limit.
  EXPECT_FALSE(guard.assess(car("b_1", 20.0, 6.9)).any());
}

TEST(LaneChangeGuard, NoHazardWhenSlowEnoughForTheInnerLane) {
  BendRoad road;
  LaneChangeGuard guard(options(), road.lookup());
  EXPECT_FALSE(guard.assess(car("b_0", 20.0, 6.5)).any());  // 1.69 m/s^2 on the inner lane
  EXPECT_FALSE(guard.assess(car("b_0", 20.0, 0.0)).any());
}

TEST(LaneChangeGuard, TheBendAheadCountsWhenBrakingCannotMakeIt) {
  BendRoad road;
  LaneChangeGuard guard(options(), road.lookup());
  // 15 m/s 10 m before the bend: even braking at the limit reaches it too fast.
  EXPECT_TRUE(guard.assess(car("r_0", 190.0, 15.0)).left);
  // 150 m before it there is room to brake: a change now is no hazard.
  EXPECT_FALSE(guard.assess(car("r_0", 50.0, 15.0)).any());
}

TEST(LaneChangeGuard, InternalAndUnknownLanesAreNoHazard) {
  BendRoad road;
  LaneChangeGuard guard(options(), road.lookup());
  EXPECT_FALSE(guard.assess(car(":j_0_0", 1.0, 20.0)).any());
  EXPECT_FALSE(guard.assess(car("b_1", 20.0, 20.0)).left) << "no lane 2";
}

TEST(LaneChangeGuard, HeldModeClearsOnlyTheNonStrategicBits) {
  EXPECT_EQ(LaneChangeGuard::held_mode(1621), 1537);  // SUMO's default 0b011001010101
  EXPECT_EQ(LaneChangeGuard::held_mode(1621) & 0x3, 1621 & 0x3);  // strategic kept
  EXPECT_EQ(LaneChangeGuard::held_mode(1621) & 0xF00, 1621 & 0xF00);  // TraCI, sublane kept
  EXPECT_EQ(LaneChangeGuard::held_mode(0), 0);
}

}  // namespace
}  // namespace inlane::sim
