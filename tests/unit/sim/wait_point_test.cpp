// A neighbour's wait point inside a junction and whether it waits there for the ego
// (sim/control/wait_point.hpp), on lanes as osm-town's 1560223962 has them: the U-turn
// -314415495#6 -> :1560223962_15_0 (2.34 m) -> :1560223962_20_0 -> 314415495#6, whose
// internal junction at the end of _15_0 lists the left turn's lane _10_0 among its foes.
#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include "sim/control/wait_point.hpp"

namespace inlane::sim {
namespace {

LaneInfo lane(const std::string& id, double length, std::vector<LaneLink> links = {},
              std::vector<std::string> foes = {}) {
  LaneInfo info;
  info.id = id;
  info.length_m = length;
  info.links = std::move(links);
  info.internal_foes = std::move(foes);
  return info;
}

class WaitPointTest : public ::testing::Test {
 protected:
  WaitPointTest() {
    add(lane("-314415495#6_1", 8.58, {{"314415495#6_1", ":1560223962_15_0", false}}));
    add(lane(":1560223962_15_0", 2.34, {{"314415495#6_1", ":1560223962_20_0", false}},
             {":1560223962_0_0", ":1560223962_10_0", ":1560223962_12_0"}));
    add(lane(":1560223962_20_0", 2.34, {{"314415495#6_1", "", true}},
             {":1560223962_0_0", ":1560223962_5_0", ":1560223962_10_0"}));
    add(lane("314415495#6_1", 8.58));
    add(lane("a_0", 50.0, {{"b_0", ":J_0_0", true}}));  // straight through J: no internal junction
    add(lane(":J_0_0", 10.0, {{"b_0", "", true}}, {":J_1_0"}));
    add(lane("b_0", 50.0));
  }
  void add(LaneInfo info) { lanes_[info.id] = std::move(info); }
  LaneLookup lookup() const {
    return [this](const std::string& id) -> const LaneInfo& { return lanes_.at(id); };
  }
  std::map<std::string, LaneInfo> lanes_;
  const LaneChain uturn_{{"-314415495#6_1", ":1560223962_15_0", ":1560223962_20_0", "314415495#6_1"}};
};

TEST_F(WaitPointTest, TheWaitPointIsTheEndOfTheInternalLaneBeforeTheInternalJunction) {
  const auto wait = wait_point_ahead(3.0, uturn_, lookup());
  ASSERT_TRUE(wait.has_value());
  EXPECT_NEAR(wait->distance_m, 8.58 - 3.0 + 2.34, 1e-12);
  EXPECT_FALSE(wait->has_priority);
  EXPECT_EQ(wait->next_lane, ":1560223962_20_0");
  // Standing at it (its front 0.1 m past the lane's end): no negative distance.
  const LaneChain from_inside{{":1560223962_15_0", ":1560223962_20_0", "314415495#6_1"}};
  EXPECT_DOUBLE_EQ(wait_point_ahead(2.44, from_inside, lookup())->distance_m, 0.0);
}

TEST_F(WaitPointTest, NoWaitPointWithoutAnInternalJunctionOrLanes) {
  EXPECT_FALSE(wait_point_ahead(0.0, LaneChain{{"a_0", ":J_0_0", "b_0"}}, lookup()).has_value());
  EXPECT_FALSE(wait_point_ahead(0.0, uturn_, LaneLookup{}).has_value());
}

TEST_F(WaitPointTest, ItWaitsForTheEgoWhenItsInternalJunctionListsTheEgosLane) {
  const WaitPoint wait = *wait_point_ahead(0.0, uturn_, lookup());
  const JunctionEntry left_turn{"1560223962", "-38159999#0_1", ":1560223962_10_0", false};
  EXPECT_TRUE(waits_for_ego_at(wait, left_turn, lookup()));
  JunctionEntry straight = left_turn;  // a lane its internal junction does not check
  straight.via_lane = ":1560223962_1_0";
  EXPECT_FALSE(waits_for_ego_at(wait, straight, lookup()));
  JunctionEntry elsewhere = left_turn;  // the ego's next junction is another one
  elsewhere.junction_id = "J";
  EXPECT_FALSE(waits_for_ego_at(wait, elsewhere, lookup()));
  EXPECT_FALSE(waits_for_ego_at(wait, std::nullopt, lookup()));
  WaitPoint major = wait;  // a link with priority there does not wait
  major.has_priority = true;
  EXPECT_FALSE(waits_for_ego_at(major, left_turn, lookup()));
}

}  // namespace
}  // namespace inlane::sim
