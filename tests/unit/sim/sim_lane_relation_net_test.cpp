// Lane relations on nets that netconvert builds from tests/fixtures/nets at test time,
// with the lane facts (links, internal foes, link priorities) read from libsumo: what
// SUMO reports must give the relations the rules expect. One libsumo run per test
// (ctest runs each test in its own process).
#include <gtest/gtest.h>
#include <unistd.h>
#include <libsumo/libsumo.h>

#include <cstdlib>
#include <filesystem>

#include "sim/sumo/lane_cache.hpp"
#include "sim/sumo/lane_relation.hpp"
#include "sim/sumo/lane_sequence.hpp"
#include "sim/sumo/right_of_way.hpp"

namespace inlane::sim {
namespace {

namespace fs = std::filesystem;

// From the checkout (a compile definition: __FILE__ is relative under ccache's base_dir).
fs::path fixture_dir() { return fs::path(INLANE_SOURCE_DIR) / "tests" / "fixtures" / "nets"; }

class NetRelations : public ::testing::Test {
 protected:
  void TearDown() override {
    if (started_) libsumo::Simulation::close();
    fs::remove_all(dir_);
  }
  // netconvert NAME.nod.xml + NAME.edg.xml, then SUMO on the net alone.
  void load(const std::string& name) {
    dir_ = fs::temp_directory_path() /
           ("inlane_lane_relation_" + std::to_string(::getpid()) + "_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
    const fs::path net = dir_ / (name + ".net.xml");
    const std::string cmd = "SUMO_HOME=/usr/share/sumo netconvert --no-turnarounds true --no-warnings -n " +
                            (fixture_dir() / (name + ".nod.xml")).string() + " -e " +
                            (fixture_dir() / (name + ".edg.xml")).string() + " -o " + net.string() + " >/dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    libsumo::Simulation::start({"sumo", "-n", net.string(), "--no-step-log", "true", "--seed", "42"});
    started_ = true;
  }
  std::vector<std::string> chain(const std::string& from, const std::vector<std::string>& to) {
    return chain_lanes(from, to, cache_.lookup()).lane_ids;
  }
  RelationResult classify(const EgoPathLanes& ego, const std::string& lane, const std::vector<std::string>& lanes,
                          const std::string& target = "") {
    return classify_neighbour(ego, {lane, lanes, target, 0.0}, cache_.lookup());
  }
  EgoPathLanes ego(const std::vector<std::string>& lanes) { return make_ego_path_lanes(lanes, cache_.lookup()); }

  fs::path dir_;
  bool started_ = false;
  LaneCache cache_;
};

TEST_F(NetRelations, ABridgeWithNoJunctionIsNone) {
  load("overpass");
  const auto path = ego(chain("road_0", {}));
  EXPECT_EQ(classify(path, "bridge_0", chain("bridge_0", {})).relation, LaneRelation::None);
  EXPECT_EQ(classify(path, "road_0", chain("road_0", {})).relation, LaneRelation::Follow);
}

TEST_F(NetRelations, AParallelRoadTwoMetresAwayIsNone) {
  load("parallel");
  const auto path = ego(chain("road_0", {}));
  EXPECT_EQ(classify(path, "service_0", chain("service_0", {})).relation, LaneRelation::None);
}

TEST_F(NetRelations, CrossingTheMajorRoadGivesWayToTheEgo) {
  load("crossing");
  const auto ego_lanes = chain("w_in_0", {"e_out_0"});
  ASSERT_EQ(ego_lanes.size(), 3u);  // w_in_0, its internal lane, e_out_0
  const auto path = ego(ego_lanes);
  const auto other = chain("s_in_0", {"n_out_0"});
  EXPECT_EQ(classify(path, "s_in_0", other).relation, LaneRelation::Crossing);
  const auto ego_entry = next_junction_entry(ego_lanes, sumo_link_priority);
  ASSERT_TRUE(ego_entry);
  EXPECT_TRUE(ego_entry->has_priority);
  EXPECT_EQ(right_of_way(ego_entry, next_junction_entry(other, sumo_link_priority, "c")), RightOfWay::Ego);
}

TEST_F(NetRelations, FromTheMinorRoadTheEgoGivesWay) {
  load("crossing");
  const auto ego_lanes = chain("s_in_0", {"n_out_0"});
  const auto path = ego(ego_lanes);
  const auto major = chain("w_in_0", {"e_out_0"});
  EXPECT_EQ(classify(path, "w_in_0", major).relation, LaneRelation::Crossing);
  EXPECT_EQ(right_of_way(next_junction_entry(ego_lanes, sumo_link_priority),
                         next_junction_entry(major, sumo_link_priority, "c")),
            RightOfWay::Obstacle);
}

TEST_F(NetRelations, ARightTurnIntoTheEgosExitMergesAndTheOppositeStraightIsNone) {
  load("crossing");
  const auto path = ego(chain("w_in_0", {"e_out_0"}));
  EXPECT_EQ(classify(path, "s_in_0", chain("s_in_0", {"e_out_0"})).relation, LaneRelation::Merge);
  EXPECT_EQ(classify(path, "e_in_0", chain("e_in_0", {"w_out_0"})).relation, LaneRelation::None);
  // The opposite left turn crosses the ego's straight (SUMO: foe internal lanes).
  EXPECT_EQ(classify(path, "e_in_0", chain("e_in_0", {"s_out_0"})).relation, LaneRelation::Crossing);
}

TEST_F(NetRelations, AnOnRampMergesAndTheLaneBesideCutsIn) {
  load("merge");
  const auto path = ego(chain("main_0", {"out_0"}));
  EXPECT_EQ(classify(path, "ramp_0", chain("ramp_0", {"out_0"})).relation, LaneRelation::Merge);
  EXPECT_EQ(classify(path, "main_1", chain("main_1", {"out_1"})).relation, LaneRelation::None);
  EXPECT_EQ(classify(path, "main_1", chain("main_1", {"out_1"}), "main_0").relation, LaneRelation::CutIn);
}

}  // namespace
}  // namespace inlane::sim
