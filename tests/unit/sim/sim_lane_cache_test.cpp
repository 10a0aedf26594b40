// The lane cache a fleet's planning threads share (sim/sumo/lane_cache.hpp): preloaded, it
// answers link priorities without libsumo, and must answer them as SUMO does, at traffic
// lights too, whose priorities change with the signal (town: 9 traffic lights and
// priority junctions; 100 s of its traffic, every link of every lane each second).
#include "sim/sumo/lane_cache.hpp"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include "sim/sumo/right_of_way.hpp"
#include "sim/sumo/sumo_session.hpp"

namespace inlane::sim {
namespace {

class LaneCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    libsumo::Simulation::start({"sumo", "-c", std::string(INLANE_SOURCE_DIR) + "/routes/town.sumocfg", "--seed", "42",
                                "--no-warnings", "true", "--no-step-log", "true"});
  }
  void TearDown() override { libsumo::Simulation::close(); }
};

TEST_F(LaneCacheTest, PreloadedLinkPrioritiesAreSumosAtEveryStep) {
  LaneCache cache;
  const size_t lanes = cache.preload();
  ASSERT_EQ(lanes, libsumo::Lane::getIDList().size());
  ASSERT_TRUE(cache.frozen());
  int compared = 0;
  int changed = 0;
  std::map<std::string, bool> first_seen;
  for (int second = 0; second < 100; ++second) {
    for (int k = 0; k < 10; ++k) libsumo::Simulation::step();
    cache.refresh_signals();
    for (const std::string& lane : libsumo::Lane::getIDList()) {
      for (const LaneLink& link : cache.get(lane).links) {
        for (const std::string& via : {link.via_lane, link.to_lane}) {
          if (via.empty()) continue;
          const std::optional<bool> expected = sumo_link_priority(lane, via);
          ASSERT_EQ(cache.link_priority(lane, via), expected) << lane << " -> " << via << " at " << second << " s";
          ++compared;
          const std::string key = lane + ">" + via;
          if (!first_seen.count(key)) first_seen[key] = *expected;
          else if (first_seen[key] != *expected) ++changed;
        }
      }
    }
  }
  EXPECT_GT(compared, 10000);
  EXPECT_GT(changed, 0) << "no signal changed a priority in 100 s: the test tells nothing about signals";
}

TEST_F(LaneCacheTest, FrozenCacheRefusesUnknownLanesWithoutAskingSumo) {
  LaneCache cache;
  cache.preload();
  EXPECT_THROW(cache.get("no_such_lane_0"), SumoError);
  EXPECT_THROW(cache.link_priority("no_such_lane_0", "x"), SumoError);
}

}  // namespace
}  // namespace inlane::sim
