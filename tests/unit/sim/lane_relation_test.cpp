// The lane-relation rules on hand-built lanes (no SUMO): a junction c where the ego goes
// west -> east straight, with a crossing from the south, a right turn merging into the
// ego's exit, an opposite carriageway and a bridge that shares no junction.
#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include "sim/sumo/lane_relation.hpp"

namespace inlane::sim {
namespace {

class HandBuiltJunction : public ::testing::Test {
 protected:
  void SetUp() override {
    add("w_in_0", "w_in");
    add(":c_0_0", ":c_0", {":c_1_0", ":c_2_0"});  // ego straight: crossed, merged into
    add("e_out_0", "e_out");
    add("e_out_1", "e_out");                        // beside the ego's exit lane
    add("s_in_0", "s_in");
    add(":c_1_0", ":c_1", {":c_0_0"});              // south -> north, crosses
    add(":c_2_0", ":c_2", {":c_0_0"});              // south -> east, right turn: merges
    add("n_out_0", "n_out");
    add("e_in_0", "e_in");
    add(":c_3_0", ":c_3");                          // east -> west, opposite: no conflict
    add("w_out_0", "w_out");
    add("bridge_0", "bridge");                      // over the junction, no link at all
    ego_ = make_ego_path_lanes({"w_in_0", ":c_0_0", "e_out_0"}, lookup());
  }
  void add(const std::string& id, const std::string& edge, std::vector<std::string> foes = {}) {
    LaneInfo& info = lanes_[id];
    info.id = id;
    info.edge_id = edge;
    info.length_m = 50.0;
    info.internal_foes = std::move(foes);
  }
  LaneLookup lookup() {
    return [this](const std::string& id) -> const LaneInfo& { return lanes_.at(id); };
  }
  RelationResult classify(NeighbourLanes n) { return classify_neighbour(ego_, n, lookup()); }

  std::map<std::string, LaneInfo> lanes_;
  EgoPathLanes ego_;
};

TEST_F(HandBuiltJunction, OnTheEgosLanesIsFollowAheadOrBehind) {
  const auto ahead = classify({"e_out_0", {"e_out_0"}, "", 0.0});
  EXPECT_EQ(ahead.relation, LaneRelation::Follow);
  EXPECT_EQ(ahead.ego_lane_index, 2);
  EXPECT_EQ(classify({"w_in_0", {"w_in_0", ":c_0_0", "e_out_0"}, "", 0.0}).relation, LaneRelation::Follow);
}

TEST_F(HandBuiltJunction, AFoeInternalLaneIsCrossingAndTheSharedExitIsMerge) {
  const auto crossing = classify({"s_in_0", {"s_in_0", ":c_1_0", "n_out_0"}, "", 0.0});
  EXPECT_EQ(crossing.relation, LaneRelation::Crossing);
  EXPECT_EQ(crossing.ego_lane_index, 1);  // the ego's internal lane
  EXPECT_EQ(crossing.chain_index, 1);
  // The right turn is a foe too, but it stays on the ego's lane after the junction.
  const auto merge = classify({"s_in_0", {"s_in_0", ":c_2_0", "e_out_0"}, "", 0.0});
  EXPECT_EQ(merge.relation, LaneRelation::Merge);
  EXPECT_EQ(merge.ego_lane_index, 2);
  EXPECT_EQ(merge.chain_index, 2);
}

TEST_F(HandBuiltJunction, OppositeCarriagewayAndBridgeAreNone) {
  EXPECT_EQ(classify({"e_in_0", {"e_in_0", ":c_3_0", "w_out_0"}, "", 0.0}).relation, LaneRelation::None);
  EXPECT_EQ(classify({"bridge_0", {"bridge_0"}, "", 0.0}).relation, LaneRelation::None);
}

TEST_F(HandBuiltJunction, ALaneChangeIntoAnEgoLaneIsCutIn) {
  // SUMO's target lane, or (sublane models) an offset towards the ego's lane on its right.
  EXPECT_EQ(classify({"e_out_1", {"e_out_1"}, "e_out_0", 0.0}).relation, LaneRelation::CutIn);
  EXPECT_EQ(classify({"e_out_1", {"e_out_1"}, "", -0.8}).relation, LaneRelation::CutIn);
  // Drifting within its lane, or towards the other side: stays None.
  EXPECT_EQ(classify({"e_out_1", {"e_out_1"}, "", -0.3}).relation, LaneRelation::None);
  EXPECT_EQ(classify({"e_out_1", {"e_out_1"}, "", 0.8}).relation, LaneRelation::None);
}

TEST_F(HandBuiltJunction, NoLaneOrAnUnknownLaneIsGeometryOnly) {
  // Geometry-only rule: topology cannot rule it out, so its footprint decides.
  EXPECT_EQ(classify({"", {}, "", 0.0}).relation, LaneRelation::GeometryOnly);
  EXPECT_EQ(classify({"teleport_target_0", {"teleport_target_0"}, "", 0.0}).relation, LaneRelation::GeometryOnly);
}

// The ego placed on its path (place_ego): what meets the path behind its front is
// Behind, which never bounds the plan (Braunschweig, study at c349dc9: a car queued
// behind the ego on the lane before it projected ahead of the ego on a kinked guide line,
// and each waited for the other for 250 s).
TEST_F(HandBuiltJunction, WhatMeetsThePathBehindTheEgoIsBehind) {
  place_ego(ego_, ":c_0_0", 3.0, 5.0, lookup());  // in the junction
  EXPECT_EQ(classify({"w_in_0", {"w_in_0", ":c_0_0"}, "", 0.0, 45.0}).relation, LaneRelation::Behind);
  EXPECT_EQ(classify({":c_0_0", {":c_0_0"}, "", 0.0, 1.0}).relation, LaneRelation::Behind);
  EXPECT_EQ(classify({":c_0_0", {":c_0_0"}, "", 0.0, 12.0}).relation, LaneRelation::Follow);
  EXPECT_EQ(classify({"e_out_0", {"e_out_0"}, "", 0.0, 1.0}).relation, LaneRelation::Follow);
  // Still ahead of it: the crossing conflicts with the ego's lane, the merge joins later.
  EXPECT_EQ(classify({"s_in_0", {"s_in_0", ":c_1_0", "n_out_0"}, "", 0.0, 40.0}).relation, LaneRelation::Crossing);
  EXPECT_EQ(classify({"s_in_0", {"s_in_0", ":c_2_0", "e_out_0"}, "", 0.0, 40.0}).relation, LaneRelation::Merge);

  place_ego(ego_, "e_out_0", 20.0, 5.0, lookup());  // past the junction
  EXPECT_EQ(classify({"s_in_0", {"s_in_0", ":c_1_0", "n_out_0"}, "", 0.0, 40.0}).relation, LaneRelation::Behind);
  EXPECT_EQ(classify({"s_in_0", {"s_in_0", ":c_2_0", "e_out_0"}, "", 0.0, 40.0}).relation, LaneRelation::Behind);
  // Changing into the ego's lane: behind its rear, or alongside and ahead (a cut-in).
  EXPECT_EQ(classify({"e_out_1", {"e_out_1"}, "e_out_0", 0.0, 10.0}).relation, LaneRelation::Behind);
  EXPECT_EQ(classify({"e_out_1", {"e_out_1"}, "e_out_0", 0.0, 18.0}).relation, LaneRelation::CutIn);
  EXPECT_EQ(classify({"e_out_0", {"e_out_0"}, "", 0.0, 25.0}).relation, LaneRelation::Follow);

  // Beside its path lane (its guide line runs on e_out_0, the lane it is to change to):
  // a car on that lane, alongside or ahead, is Beside (SUMO's lane-change model finds the
  // gap; osm-town sport, study at c349dc9: 8.2 s stalled beside a car alongside in the
  // lane to change to; osm-town comfort 78 s behind one 4 m ahead in it); one on a later
  // path lane is still followed, one on an earlier one is Behind.
  place_ego(ego_, "e_out_1", 20.0, 5.0, lookup());
  EXPECT_EQ(classify({"e_out_0", {"e_out_0"}, "", 0.0, 24.0, 5.0}).relation, LaneRelation::Beside);
  EXPECT_EQ(classify({"e_out_0", {"e_out_0"}, "", 0.0, 27.0, 5.0}).relation, LaneRelation::Beside);
  EXPECT_EQ(classify({"w_in_0", {"w_in_0", ":c_0_0"}, "", 0.0, 45.0}).relation, LaneRelation::Behind);
  // On a road that is not on its path at all: nothing is Behind.
  place_ego(ego_, "bridge_0", 20.0, 5.0, lookup());
  EXPECT_EQ(classify({"w_in_0", {"w_in_0", ":c_0_0"}, "", 0.0, 45.0}).relation, LaneRelation::Follow);
}

TEST_F(HandBuiltJunction, ALaneThePathPassesAgainAheadIsNotBehind) {
  // A loop: the path comes back to w_in_0 after e_out_0.
  ego_ = make_ego_path_lanes({"w_in_0", ":c_0_0", "e_out_0", "w_in_0"}, lookup());
  place_ego(ego_, "e_out_0", 20.0, 5.0, lookup());
  EXPECT_EQ(classify({"w_in_0", {"w_in_0"}, "", 0.0, 10.0}).relation, LaneRelation::Follow);
  EXPECT_EQ(classify({":c_0_0", {":c_0_0"}, "", 0.0, 10.0}).relation, LaneRelation::Behind);
}

TEST_F(HandBuiltJunction, ACrossingOfTheLaneTheEgoIsOnIsNotBehindWhereItAlsoCrossedAnEarlierOne) {
  // Two internal lanes of one junction in a row (SUMO's internal junctions), both foes of
  // the crossing lane: on the second, the ego is still in the conflict.
  add(":c_5_0", ":c_5", {":c_1_0"});
  ego_ = make_ego_path_lanes({"w_in_0", ":c_0_0", ":c_5_0", "e_out_0"}, lookup());
  place_ego(ego_, ":c_5_0", 2.0, 5.0, lookup());
  EXPECT_EQ(classify({"s_in_0", {"s_in_0", ":c_1_0", "n_out_0"}, "", 0.0, 40.0}).relation, LaneRelation::Crossing);
  place_ego(ego_, "e_out_0", 20.0, 5.0, lookup());
  EXPECT_EQ(classify({"s_in_0", {"s_in_0", ":c_1_0", "n_out_0"}, "", 0.0, 40.0}).relation, LaneRelation::Behind);
}

TEST(LaneBeside, ChangesOnlyTheLaneIndex) {
  EXPECT_EQ(lane_beside("n2_1to2_2_1", 1), "n2_1to2_2_2");
  EXPECT_EQ(lane_beside("edge_0", -1), "");
  EXPECT_EQ(lane_beside(":c_0_0", 1), ":c_0_1");
  EXPECT_EQ(lane_beside("noindex", 1), "");
}

}  // namespace
}  // namespace inlane::sim
