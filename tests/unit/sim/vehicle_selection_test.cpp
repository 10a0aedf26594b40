// Which vehicles a fleet run controls (sim/control/vehicle_selection.hpp): the
// penetration draw is uniform, reproducible, independent of the other vehicles, and
// nested across shares; listed ids and vTypes are always taken.
#include <gtest/gtest.h>

#include <string>

#include "sim/control/vehicle_selection.hpp"

namespace inlane::sim {
namespace {

TEST(VehicleSelection, TheDrawIsUniformAndDependsOnSeedAndIdOnly) {
  int below_quarter = 0, below_half = 0, differ = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const std::string id = "car" + std::to_string(i);
    const double u = penetration_draw(id, 42);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    EXPECT_EQ(u, penetration_draw(id, 42));  // reproducible
    below_quarter += u < 0.25;
    below_half += u < 0.5;
    differ += u != penetration_draw(id, 43);
  }
  // Binomial: sd of the share is sqrt(p (1 - p) / n) <= 0.0035; 5 sd of slack.
  EXPECT_NEAR(below_quarter / double(n), 0.25, 0.02);
  EXPECT_NEAR(below_half / double(n), 0.5, 0.02);
  EXPECT_EQ(differ, n);  // another seed, another draw
}

TEST(VehicleSelection, ASmallerShareControlsASubsetOfALargerOne) {
  inlane::VehicleSelection quarter, half;
  quarter.ids.clear();
  half.ids.clear();
  quarter.penetration = 0.25;
  half.penetration = 0.5;
  int in_quarter = 0;
  for (int i = 0; i < 5000; ++i) {
    const std::string id = "veh" + std::to_string(i);
    if (!is_selected(quarter, id, "passenger")) continue;
    ++in_quarter;
    EXPECT_TRUE(is_selected(half, id, "passenger")) << id;
  }
  EXPECT_GT(in_quarter, 1000);
}

TEST(VehicleSelection, ListedIdsAndVTypesAreAlwaysTaken) {
  inlane::VehicleSelection s;
  s.ids = {"ego"};
  s.vtypes = {"automated"};
  EXPECT_TRUE(is_selected(s, "ego", "passenger"));
  EXPECT_TRUE(is_selected(s, "car7", "automated"));
  EXPECT_FALSE(is_selected(s, "car7", "passenger"));  // no share
  EXPECT_TRUE(s.fleet());
  inlane::VehicleSelection single;
  EXPECT_FALSE(single.fleet());  // one id, nothing else: the single-ego layout
}

}  // namespace
}  // namespace inlane::sim
