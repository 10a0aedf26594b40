// Lane chains through junction internal lanes, route extension, and the concatenated
// shape, on a hand-made net (no SUMO).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "sim/sumo/lane_sequence.hpp"

namespace inlane::sim {
namespace {

// a_0 (100 m east) -> :J_0_0 (internal, 90 deg left, R 5 m) -> b_0 (north, 50 m)
// -> :K_0_0 -> :K_1_0 (internal junction: two internal lanes) -> c_0 (50 m north).
// a_0 also links straight on to d_0 (east) via :J_1_0.
class FakeNet {
 public:
  FakeNet() {
    add("a_0", "a", {{0, 0}, {100, 0}}, 100.0, 13.9, {{"b_0", ":J_0_0"}, {"d_0", ":J_1_0"}});
    std::vector<Point2> arc;
    for (int k = 0; k <= 6; ++k) {
      const double phi = -M_PI / 2 + k * (M_PI / 2) / 6;
      arc.push_back({100 + 5 * std::cos(phi), 5 + 5 * std::sin(phi)});
    }
    add(":J_0_0", ":J", arc, 7.85, 13.9, {{"b_0", ""}});
    add(":J_1_0", ":J", {{100, 0}, {110, 0}}, 10.0, 13.9, {{"d_0", ""}});
    add("b_0", "b", {{105, 5}, {105, 55}}, 50.0, 10.0, {{"c_0", ":K_0_0"}});
    add(":K_0_0", ":K", {{105, 55}, {105, 57}}, 2.0, 10.0, {{"c_0", ":K_1_0"}});
    add(":K_1_0", ":K", {{105, 57}, {105, 60}}, 3.0, 10.0, {{"c_0", ""}});
    add("c_0", "c", {{105, 60}, {105, 110}}, 50.0, 10.0, {});
    add("d_0", "d", {{110, 0}, {200, 0}}, 90.0, 20.0, {});
  }
  LaneLookup lookup() const {
    return [this](const std::string& id) -> const LaneInfo& { return lanes_.at(id); };
  }

 private:
  void add(const std::string& id, const std::string& edge, std::vector<Point2> shape, double length,
           double speed, std::vector<LaneLink> links) {
    LaneInfo info;
    info.id = id;
    info.edge_id = edge;
    info.shape = std::move(shape);
    info.length_m = length;
    info.max_speed_mps = speed;
    info.links = std::move(links);
    lanes_[id] = info;
  }
  std::map<std::string, LaneInfo> lanes_;
};

TEST(LaneChain, InsertsInternalLanesBetweenContinuationLanes) {
  FakeNet net;
  const LaneChain chain = chain_lanes("a_0", {"a_0", "b_0", "c_0"}, net.lookup());
  EXPECT_TRUE(chain.complete);
  const std::vector<std::string> expected = {"a_0", ":J_0_0", "b_0", ":K_0_0", ":K_1_0", "c_0"};
  EXPECT_EQ(chain.lane_ids, expected);
}

TEST(LaneChain, PicksTheLinkTowardsTheNextLaneNotTheFirstLink) {
  FakeNet net;
  const LaneChain chain = chain_lanes("a_0", {"a_0", "d_0"}, net.lookup());
  const std::vector<std::string> expected = {"a_0", ":J_1_0", "d_0"};
  EXPECT_EQ(chain.lane_ids, expected);
}

TEST(LaneChain, FollowsTheRouteWhereTheContinuationStops) {
  FakeNet net;
  // SUMO cuts the best-lane continuation at a <stop>: only a_0 is given.
  const LaneChain chain = chain_lanes("a_0", {"a_0"}, net.lookup(), {"b", "c"});
  const std::vector<std::string> expected = {"a_0", ":J_0_0", "b_0", ":K_0_0", ":K_1_0", "c_0"};
  EXPECT_EQ(chain.lane_ids, expected);
  EXPECT_TRUE(chain.complete);
  EXPECT_TRUE(chain.reaches_route_end);
}

TEST(LaneChain, StopsExtendingOnceLongEnough) {
  FakeNet net;
  const LaneChain chain = chain_lanes("a_0", {"a_0"}, net.lookup(), {"b", "c"}, 120.0);
  EXPECT_EQ(chain.lane_ids.back(), "b_0");
  EXPECT_FALSE(chain.reaches_route_end);
}

TEST(LaneChain, FromAnInternalLaneReachesTheNextNormalLane) {
  FakeNet net;
  const LaneChain chain = chain_lanes(":K_0_0", {"c_0"}, net.lookup());
  const std::vector<std::string> expected = {":K_0_0", ":K_1_0", "c_0"};
  EXPECT_EQ(chain.lane_ids, expected);
}

TEST(LaneChain, MissingLinkMarksTheChainIncomplete) {
  FakeNet net;
  const LaneChain chain = chain_lanes("b_0", {"b_0", "d_0"}, net.lookup());
  EXPECT_FALSE(chain.complete);
  EXPECT_EQ(chain.lane_ids.back(), "b_0");
}

TEST(LaneSequence, ConcatenatesShapesFromTheStartPositionAndCutsAtTheLength) {
  FakeNet net;
  const std::vector<std::string> ids = {"a_0", ":J_0_0", "b_0", ":K_0_0", ":K_1_0", "c_0"};
  const LaneSequence seq = make_lane_sequence(ids, net.lookup(), 40.0, 100.0);
  EXPECT_NEAR(seq.length(), 100.0, 0.5);
  EXPECT_NEAR(seq.path.points().front().x, 40.0, 1e-9);
  ASSERT_GE(seq.lanes.size(), 3u);
  EXPECT_EQ(seq.lanes[1].lane_id, ":J_0_0");
  // Lane positions map onto the path: the start of b_0 is 60 m plus the junction arc.
  const auto s_b = seq.s_at("b_0", 0.0);
  ASSERT_TRUE(s_b.has_value());
  EXPECT_NEAR(*s_b, 60.0 + seq.lanes[1].shape_length_m, 0.3);
  EXPECT_DOUBLE_EQ(seq.speed_limit_at(10.0), 13.9);
  EXPECT_DOUBLE_EQ(seq.speed_limit_at(*s_b + 5.0), 10.0);
  EXPECT_FALSE(seq.s_at("d_0", 0.0).has_value());
}

TEST(LaneSequence, ALaneCutShortIsTheLastOneWhateverTheRounding) {
  // Cut inside a_0, the path ends there: the next lane must not follow (spreewaldring:
  // start 350 m, length 935.2 m left the sum of pieces 1e-13 short of the length, the
  // next lane's start was appended, a 290 m chord to the first lane's far end, and every
  // lane position was stretched by 1.31 to fit).
  FakeNet net;
  const std::vector<std::string> ids = {"a_0", ":J_0_0", "b_0"};
  int cases = 0;
  for (double start = 0.0; start < 60.0; start += 0.7)
    for (double length = 0.3; start + length < 100.0; length += 1.3) {
      const LaneSequence seq = make_lane_sequence(ids, net.lookup(), start, length);
      ASSERT_EQ(seq.lanes.size(), 1u) << start << " " << length;
      EXPECT_NEAR(seq.length(), length, 1e-9) << start << " " << length;
      EXPECT_NEAR(seq.lanes.front().path_m_per_lane_m, 1.0, 1e-9);
      ++cases;
    }
  EXPECT_GT(cases, 1000);
}

TEST(LaneSequence, ScalesLanePositionsWhenSumoLengthDiffersFromTheShape) {
  FakeNet net;
  // :J_0_0's shape is ~7.8 m of polyline, its SUMO length 7.85 m: mid-lane maps mid-shape.
  const LaneSequence seq = make_lane_sequence({"a_0", ":J_0_0", "b_0"}, net.lookup(), 0.0, 1000.0);
  const auto s_mid = seq.s_at(":J_0_0", 7.85 / 2);
  ASSERT_TRUE(s_mid.has_value());
  EXPECT_NEAR(*s_mid, seq.lanes[1].start_s + seq.lanes[1].shape_length_m / 2, 1e-6);
}

}  // namespace
}  // namespace inlane::sim
