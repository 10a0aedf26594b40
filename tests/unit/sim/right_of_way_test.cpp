// Right of way at the ego's next junction from SUMO's link priorities (a fake table
// stands in for libsumo's Lane::getLinks).
#include <gtest/gtest.h>

#include <map>
#include <utility>

#include "sim/sumo/right_of_way.hpp"

namespace inlane::sim {
namespace {

TEST(RightOfWay, JunctionOfAnInternalLaneKeepsUnderscoresInTheJunctionId) {
  EXPECT_EQ(junction_of_lane(":n2_2_11_0"), "n2_2");
  EXPECT_EQ(junction_of_lane(":J3_0_0"), "J3");
  EXPECT_EQ(junction_of_lane("n2_1to2_2_1"), "");  // a normal lane
  EXPECT_EQ(junction_of_lane(":x"), "");           // malformed
  EXPECT_EQ(junction_of_lane(""), "");
}

// A permissive left turn (green 'g', no priority) against oncoming straight traffic
// (green 'G'), with the left turn's wait point inside the junction (an internal link).
LinkPriority table() {
  static const std::map<std::pair<std::string, std::string>, bool> links = {
      {{"south_in_0", ":c_11_0"}, false},  // ego: left turn, minor
      {{":c_11_0", ":c_18_0"}, false},     // its wait point inside the junction
      {{"north_in_0", ":c_4_0"}, true},    // oncoming straight, major
      {{"east_in_0", ":c_7_0"}, false},    // side road, minor
  };
  return [](const std::string& from, const std::string& via) -> std::optional<bool> {
    const auto it = links.find({from, via});
    if (it == links.end()) return std::nullopt;
    return it->second;
  };
}

TEST(RightOfWay, TheFirstLinkIntoAJunctionAlongTheLanesIsFound) {
  const auto entry = next_junction_entry({"south_mid_0", "south_in_0", ":c_11_0", ":c_18_0", "west_out_0"}, table());
  ASSERT_TRUE(entry);
  EXPECT_EQ(entry->junction_id, "c");
  EXPECT_EQ(entry->from_lane, "south_in_0");
  EXPECT_EQ(entry->via_lane, ":c_11_0");
  EXPECT_FALSE(entry->has_priority);
  // Already in the junction, waiting: the internal link is next.
  const auto inside = next_junction_entry({":c_11_0", ":c_18_0", "west_out_0"}, table());
  ASSERT_TRUE(inside);
  EXPECT_EQ(inside->from_lane, ":c_11_0");
  EXPECT_FALSE(next_junction_entry({"a_0", "b_0"}, table()));  // no junction on the way
}

TEST(RightOfWay, AnotherJunctionFirstIsNotAskedAbout) {
  int asked = 0;
  const LinkPriority counting = [&](const std::string& from, const std::string& via) {
    ++asked;
    return table()(from, via);
  };
  const std::vector<std::string> lanes = {"north_in_0", ":c_4_0", "south_out_0"};
  EXPECT_FALSE(next_junction_entry(lanes, counting, "d"));
  EXPECT_EQ(asked, 0);
  const auto same = next_junction_entry(lanes, counting, "c");
  ASSERT_TRUE(same);
  EXPECT_TRUE(same->has_priority);
  EXPECT_EQ(asked, 1);
}

TEST(RightOfWay, DifferentPrioritiesAtTheSameJunctionDecide) {
  const auto ego = next_junction_entry({"south_in_0", ":c_11_0", "west_out_0"}, table());
  const auto oncoming = next_junction_entry({"north_in_0", ":c_4_0", "south_out_0"}, table());
  const auto side = next_junction_entry({"east_in_0", ":c_7_0", "west_out_0"}, table());
  EXPECT_EQ(right_of_way(ego, oncoming), RightOfWay::Obstacle);  // the ego turns across it
  EXPECT_EQ(right_of_way(ego, side), RightOfWay::Unknown);       // both minor: by arrival
  EXPECT_EQ(right_of_way(oncoming, side), RightOfWay::Ego);      // seen from the major road
  EXPECT_EQ(right_of_way(ego, std::nullopt), RightOfWay::Unknown);
  JunctionEntry elsewhere = *oncoming;
  elsewhere.junction_id = "d";
  EXPECT_EQ(right_of_way(ego, elsewhere), RightOfWay::Unknown);
  // A foe already inside the junction: the geometry decides, not the rules.
  JunctionEntry inside = *oncoming;
  inside.from_lane = ":c_3_0";
  EXPECT_EQ(right_of_way(ego, inside), RightOfWay::Unknown);
}

}  // namespace
}  // namespace inlane::sim
