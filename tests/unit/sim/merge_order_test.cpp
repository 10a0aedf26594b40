// Who goes first where a neighbour's lanes merge into the ego's (merges_behind in
// sim/sumo/neighbour_relations.hpp): inside a junction SUMO's drivers take the merge in
// the order they reach it, so a car farther from the merge than the ego merges behind it.
#include <gtest/gtest.h>

#include "sim/sumo/neighbour_relations.hpp"

namespace inlane::sim {
namespace {

constexpr double kMargin = 1.0;

NeighbourAssessment merging(double its_distance_m, double ego_distance_m, RightOfWay right_of_way = RightOfWay::Unknown) {
  NeighbourAssessment a;
  a.lanes.relation = LaneRelation::Merge;
  a.meet_distance_m = its_distance_m;
  a.ego_meet_distance_m = ego_distance_m;
  a.right_of_way = right_of_way;
  return a;
}

TEST(MergeOrder, InsideTheJunctionTheCarNearerTheMergeGoesFirst) {
  // Braunschweig at t = 252 s: the ego 0.4 m before the merge, the other car 7.8 m.
  EXPECT_TRUE(merges_behind(merging(7.8, 0.4), true, true, kMargin));
  EXPECT_TRUE(merges_behind(merging(7.8, 0.4), false, true, kMargin));  // it still before its link
  EXPECT_TRUE(merges_behind(merging(7.8, 0.4), true, false, kMargin));  // the ego still before its own
  // Nearer the merge than the ego, or about as near (within the margin): it may go first.
  EXPECT_FALSE(merges_behind(merging(0.4, 7.8), true, true, kMargin));
  EXPECT_FALSE(merges_behind(merging(1.2, 0.4), true, true, kMargin));
}

TEST(MergeOrder, BeforeTheJunctionOrAgainstPriorityTheOrderIsNotByDistance) {
  // Both before their links: the links' priorities and the path-time graph decide.
  EXPECT_FALSE(merges_behind(merging(30.0, 5.0), false, false, kMargin));
  // A car with the right of way is yielded to however far it is.
  EXPECT_FALSE(merges_behind(merging(30.0, 5.0, RightOfWay::Obstacle), true, true, kMargin));
  // Unknown distances, or another relation: nothing to decide.
  EXPECT_FALSE(merges_behind(merging(30.0, -1.0), true, true, kMargin));
  NeighbourAssessment crossing = merging(30.0, 5.0);
  crossing.lanes.relation = LaneRelation::Crossing;
  EXPECT_FALSE(merges_behind(crossing, true, true, kMargin));
}

}  // namespace
}  // namespace inlane::sim
