// The stall criterion (sim/io/stall_log.hpp) on hand-made snapshots: what excuses the ego
// standing (a leader, a light, a stop, a car merging ahead of it, a foe with priority at
// its junction) and what does not (a car that merges or crosses behind it, one waiting at
// its own link for the ego), and how stalls add up.
#include "sim/io/stall_log.hpp"

#include <gtest/gtest.h>

namespace inlane::sim {
namespace {

// The ego stands on the internal lane of a junction, 4 m before the lane it merges into.
struct StandingEgo {
  WorldSnapshot world;
  NeighbourRelations relations;
  double ego_s = 100.0;

  StandingEgo() {
    world.ego.lane_id = ":j_0_0";
    world.ego.speed_mps = 0.0;
  }
  // A neighbour `meet_m` from the lane the ego's path shares with it (its front), the
  // ego `ego_meet_m` from that lane.
  NeighbourAssessment& add(LaneRelation relation, double meet_m, double ego_meet_m, double speed_mps = 0.0,
                           const std::string& lane = ":j_1_0") {
    NeighbourState n;
    n.id = "n" + std::to_string(world.neighbours.size());
    n.lane_id = lane;
    n.speed_mps = speed_mps;
    n.length_m = 5.0;
    world.neighbours.push_back(n);
    NeighbourAssessment a;
    a.lanes.relation = relation;
    a.meet_distance_m = meet_m;
    a.ego_meet_distance_m = ego_meet_m;
    relations.neighbours.push_back(a);
    return relations.neighbours.back();
  }
  std::string reason(bool sumo_held = false) const { return stand_reason(world, relations, ego_s, sumo_held); }
};

TEST(StandReason, NothingAroundIsAStall) { EXPECT_EQ(StandingEgo().reason(), ""); }

TEST(StandReason, ALeaderALightAStopOrSumosOwnRulesExcuseStanding) {
  StandingEgo leader;
  leader.world.leader_gap_m = 8.0;
  EXPECT_EQ(leader.reason(), "leader");
  leader.world.leader_gap_m = 12.0;
  EXPECT_EQ(leader.reason(), "");

  StandingEgo light;
  light.world.signals.push_back({"tls", 3.0, 'r'});
  EXPECT_EQ(light.reason(), "signal");

  StandingEgo stop;
  stop.world.ego.lane_pos_m = 40.0;
  stop.world.stops.push_back({":j_0_0", 42.0, 10.0});
  EXPECT_EQ(stop.reason(), "stop");

  EXPECT_EQ(StandingEgo().reason(true), "sumo_rules");
}

TEST(StandReason, ACarMergingAheadOfTheEgoIsItsLeader) {
  // Its front 1 m from the merge, the ego's 4 m: it goes first, although SUMO's
  // getLeader does not report it (the ego's leader_gap_m stays unset).
  StandingEgo ego;
  ego.world.ego.lane_id = "before_0";  // not inside the junction: only the leader rule applies
  ego.add(LaneRelation::Merge, 1.0, 4.0);
  EXPECT_EQ(ego.reason(), "merging_leader");
  // At the merge while the ego is 20 m from it (its rear 15 m ahead): not a reason.
  StandingEgo far;
  far.world.ego.lane_id = "before_0";
  far.add(LaneRelation::Merge, 0.0, 20.0);
  EXPECT_EQ(far.reason(), "");
}

TEST(StandReason, ACarThatMergesOrCrossesBehindTheEgoIsNoReason) {
  // Braunschweig (study at c349dc9): a car 7.8 m before the merge waited for the ego
  // (0.4 m before it), the ego waited for the car's footprint, and the stall criterion
  // excused 150 s as a junction foe. Merging behind, it is LaneRelation::Behind.
  StandingEgo ego;
  ego.add(LaneRelation::Behind, 7.8, 0.4);
  ego.add(LaneRelation::Behind, 0.5, -3.0, 0.0, ":j_2_0");
  EXPECT_EQ(ego.reason(), "");
}

TEST(StandReason, AFoeWithPriorityAtTheJunctionExcusesWaiting) {
  StandingEgo ego;
  NeighbourAssessment& foe = ego.add(LaneRelation::Crossing, 6.0, 2.0, 8.0, "major_0");
  foe.right_of_way = RightOfWay::Obstacle;
  EXPECT_EQ(ego.reason(), "junction_foe");
  foe.right_of_way = RightOfWay::Ego;  // it gives way to the ego: no reason to stand
  EXPECT_EQ(ego.reason(), "");
}

TEST(StandReason, ASlowFoeWithPriorityHoldsTheEgoUntilItCouldClearTheMergeFirst) {
  // a10kw town27 (t = 93.6 s): 4.65 m before the merge, town26 with priority 16.9 m from
  // it at 2.93 m/s (5.8 s). From rest at 1 m/s^2 the ego needs 4.4 s to have its rear past
  // the merge; with the 3 s lookahead that is 7.4 s: SUMO's junction model held it there.
  StandingEgo ego;
  NeighbourAssessment& foe = ego.add(LaneRelation::Merge, 16.9, 4.65, 2.93, "major_0");
  foe.right_of_way = RightOfWay::Obstacle;
  ego.world.ego.length_m = 5.0;
  EXPECT_EQ(ego.reason(), "junction_foe");
  foe.meet_distance_m = 25.0;  // 8.5 s away: time to go
  EXPECT_EQ(ego.reason(), "");
  foe.meet_distance_m = 16.9;
  foe.right_of_way = RightOfWay::Unknown;  // no priority known: only the 10 m / 3 s rule
  EXPECT_EQ(ego.reason(), "");
}

TEST(StandReason, AFoeStandingAtItsOwnLinkWithoutPriorityIsNoReason) {
  // Equal priorities (or none known): standing before its link it does not take the
  // junction from the ego; if SUMO's junction model holds the ego for it, sumo_held says so.
  StandingEgo ego;
  ego.add(LaneRelation::Crossing, 0.1, 2.0, 0.0, "minor_0");
  EXPECT_EQ(ego.reason(), "");
  // Moving towards the junction, or already inside it: it may take the junction first.
  StandingEgo moving;
  moving.add(LaneRelation::Crossing, 6.0, 2.0, 5.0, "minor_0");
  EXPECT_EQ(moving.reason(), "junction_foe");
  StandingEgo inside;
  inside.add(LaneRelation::Crossing, 0.0, 2.0, 0.0, ":j_3_0");
  EXPECT_EQ(inside.reason(), "junction_foe");
}

TEST(StallLog, StallsOfASecondOrMoreAddUpAndEachIsListed) {
  StallLog log;
  const double dt = 0.1;
  double t = 0.0;
  auto run = [&](bool stalled, int steps) {
    for (int i = 0; i < steps; ++i) {
      t += dt;
      log.add(stalled, t, dt, 10.0, 1.0, 2.0, "car1 follow ahead_in_lane", 4.0);
    }
  };
  run(false, 5);
  run(true, 25);  // 2.5 s
  run(false, 3);
  run(true, 5);  // 0.5 s: too short to count
  run(false, 1);
  run(true, 12);  // 1.2 s, still open at the end
  log.finish();
  ASSERT_EQ(log.stalls().size(), 2u);
  EXPECT_NEAR(log.stalls()[0].duration_s(), 2.5, 1e-9);
  EXPECT_NEAR(log.stalls()[1].duration_s(), 1.2, 1e-9);
  EXPECT_EQ(log.stalls()[0].held_by, "car1 follow ahead_in_lane");
  EXPECT_NEAR(log.stalled_s(), 3.7, 1e-9);
}

}  // namespace
}  // namespace inlane::sim

namespace inlane::sim {
namespace {

// Before an intersection from s = 102 to 122 whose far side is full: the leader 30 m
// ahead stands 3 m beyond the exit, where the ego (5 m, min gap 2.5) has no room.
TEST(StandReason, WaitingForRoomBeyondAnIntersectionIsExcused) {
  WorldSnapshot world;
  world.ego.lane_id = "in_0";
  world.ego.speed_mps = 0.0;
  world.ego.length_m = 5.0;
  world.ego.min_gap_m = 2.5;
  NeighbourRelations relations;
  relations.ego_junction = JunctionSpan{"J", 102.0, 122.0, true};
  world.leader_gap_m = 25.0;
  EXPECT_EQ(stand_reason(world, relations, 100.0, false), "junction_exit");
  // Room enough beyond it (the leader 60 m ahead): nothing holds the ego.
  world.leader_gap_m = 60.0;
  EXPECT_EQ(stand_reason(world, relations, 100.0, false), "");
  // Far before the junction, or a joint without foes, or no leader: not this reason.
  world.leader_gap_m = 25.0;
  EXPECT_EQ(stand_reason(world, relations, 80.0, false), "");
  relations.ego_junction->has_foes = false;
  EXPECT_EQ(stand_reason(world, relations, 100.0, false), "");
  relations.ego_junction->has_foes = true;
  world.leader_gap_m = -1.0;
  EXPECT_EQ(stand_reason(world, relations, 100.0, false), "");
}

}  // namespace
}  // namespace inlane::sim
