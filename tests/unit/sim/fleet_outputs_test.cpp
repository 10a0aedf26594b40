// A fleet run's vehicles.csv and summary.json (sim/io/fleet_outputs.hpp): one row per
// vehicle with empty cells where a vehicle has no value, and the worst and mean over them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sim/io/fleet_outputs.hpp"

namespace inlane::sim {
namespace {

FleetVehicle vehicle(const std::string& id, bool complete, double max_ac, int collisions) {
  FleetVehicle v;
  v.vtype = "passenger";
  v.depart_s = 1.5;
  v.summary.ego_id = id;
  v.summary.complete = complete;
  v.summary.reason = complete ? "ego arrived at the end of its route" : "ego teleported, at t = 3 s";
  v.summary.metrics.max_abs_ac = max_ac;
  v.summary.metrics.rms_jerk = 1.0;
  v.summary.metrics.travel_time_s = 10.0;
  v.summary.metrics.rung_counts = {{"ipopt", 3}, {"stagewise", 7}};
  v.summary.collisions = collisions;
  return v;
}

TEST(FleetOutputs, OneRowPerVehicleWithEmptyCellsForMissingValues) {
  const std::string csv = vehicles_csv({vehicle("a", true, 1.2, 0), vehicle("b", false, 1.9, 2)});
  std::istringstream lines(csv);
  std::string header, first, second, extra;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  EXPECT_FALSE(std::getline(lines, extra));
  const auto fields = [](const std::string& line) { return std::count(line.begin(), line.end(), ',') + 1; };
  EXPECT_EQ(fields(first), fields(header));
  EXPECT_EQ(fields(second), fields(header));  // the reason's comma does not split it
  EXPECT_EQ(first.rfind("a,passenger,1.5,1,", 0), 0u) << first;
  EXPECT_NE(first.find(",,"), std::string::npos) << "no leader: empty min_gap and min_ttc";
  EXPECT_NE(first.find("ipopt:3;stagewise:7"), std::string::npos);
}

TEST(FleetOutputs, TheSummaryIsCompleteOnlyWhenEveryVehicleIs) {
  RunSummary labels;
  labels.controller = "planner";
  labels.ac_limit_mps2 = 2.0;
  auto j = nlohmann::json::parse(
      fleet_summary_json({vehicle("a", true, 1.2, 0), vehicle("b", false, 1.9, 2)}, labels, 100.0, 20.0));
  EXPECT_EQ(j["vehicles"], 2);
  EXPECT_EQ(j["vehicles_complete"], 1);
  EXPECT_FALSE(j["complete"]);
  EXPECT_EQ(j["collisions"], 2);
  EXPECT_DOUBLE_EQ(j["max_abs_ac"], 1.9);
  EXPECT_DOUBLE_EQ(j["realtime_factor"], 5.0);
  EXPECT_NE(j["reason"].get<std::string>().find("b: "), std::string::npos);
  j = nlohmann::json::parse(fleet_summary_json({vehicle("a", true, 1.2, 0)}, labels, 1.0, 1.0));
  EXPECT_TRUE(j["complete"]);
  j = nlohmann::json::parse(fleet_summary_json({}, labels, 1.0, 1.0));
  EXPECT_FALSE(j["complete"]);
  EXPECT_EQ(j["reason"], "no vehicle was controlled");
}

}  // namespace
}  // namespace inlane::sim
