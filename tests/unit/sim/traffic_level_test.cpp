// The traffic level of a fleet run: SUMO's tripinfo.xml parsed (a fixture SUMO wrote),
// the per-group statistics of the trips, vehicles.csv's time_loss column, and every
// vehicle's comfort metrics from per-step samples (sim/io/traffic_table.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/io/traffic_level.hpp"
#include "sim/io/traffic_table.hpp"
#include "sim/io/tripinfo.hpp"

namespace inlane::sim {
namespace {

const std::string kFixture = std::string(INLANE_SOURCE_DIR) + "/tests/fixtures/tripinfo/a10kw_three.xml";

TEST(Tripinfo, ReadsTripsEmissionsAndUnfinished) {
  const auto trips = read_tripinfo(kFixture);
  ASSERT_EQ(trips.size(), 3u);
  EXPECT_EQ(trips[0].id, "pre108");
  EXPECT_EQ(trips[0].vtype, "pre_passenger");
  EXPECT_DOUBLE_EQ(trips[0].depart_s, 0.3);
  EXPECT_DOUBLE_EQ(trips[0].duration_s, 7.4);
  EXPECT_DOUBLE_EQ(trips[0].route_length_m, 223.17);
  EXPECT_DOUBLE_EQ(trips[0].time_loss_s, 0.02);
  EXPECT_TRUE(trips[0].arrived());
  EXPECT_TRUE(trips[0].has_emissions);
  EXPECT_DOUBLE_EQ(trips[0].fuel_mg, 13972.589015);
  EXPECT_DOUBLE_EQ(trips[1].co2_mg, 22660.670656);
  EXPECT_EQ(trips[2].id, "ego");
  EXPECT_FALSE(trips[2].arrived());
  EXPECT_DOUBLE_EQ(trips[2].waiting_time_s, 3.7);
  EXPECT_DOUBLE_EQ(trips[2].time_loss_s, 17.13);
}

TEST(Tripinfo, BadInputNamesFileLineAndAttribute) {
  try {
    parse_tripinfo_text("<tripinfos>\n<tripinfo id=\"a\" timeLoss=\"x1\"/>\n</tripinfos>", "t.xml");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "t.xml:2: <tripinfo> attribute 'timeLoss': expected a finite number, got 'x1'");
  }
  EXPECT_THROW(parse_tripinfo_text("<tripinfos><tripinfo id=\"a\"", "cut.xml"), std::runtime_error);  // cut short
  EXPECT_THROW(parse_tripinfo_text("", "empty.xml"), std::runtime_error);
  EXPECT_THROW(parse_tripinfo_text("<tripinfos><tripinfo duration=\"1\"/></tripinfos>", "noid.xml"), std::runtime_error);
  EXPECT_THROW(parse_tripinfo_text("<tripinfos><tripinfo id=\"a\" duration=\"nan\"/></tripinfos>", "nan.xml"),
               std::runtime_error);
  EXPECT_THROW(read_tripinfo("/nonexistent/tripinfo.xml"), std::runtime_error);
}

TEST(TrafficLevel, TripsSplitIntoControlledAndSumoDriven) {
  const auto trips = read_tripinfo(kFixture);
  const auto j = trips_json(trips, {"ego"}, 60.0);
  EXPECT_EQ(j["controlled"]["trips"], 1);
  EXPECT_EQ(j["controlled"]["arrived"], 0);
  EXPECT_DOUBLE_EQ(j["controlled"]["time_loss_s"]["mean"].get<double>(), 17.13);
  EXPECT_EQ(j["sumo_driven"]["trips"], 2);
  EXPECT_DOUBLE_EQ(j["sumo_driven"]["time_loss_s"]["mean"].get<double>(), (0.02 + 1.76) / 2.0);
  EXPECT_DOUBLE_EQ(j["sumo_driven"]["duration_s"]["p50"].get<double>(), (7.4 + 8.3) / 2.0);
  // fuel per km: mg / m = g / km
  EXPECT_NEAR(j["sumo_driven"]["fuel_g_per_km"].get<double>(), (13972.589015 + 7227.654541) / (223.17 + 194.13), 1e-9);
  EXPECT_EQ(j["all"]["trips"], 3);
  EXPECT_EQ(j["throughput"]["arrived"], 2);
  EXPECT_DOUBLE_EQ(j["throughput"]["arrived_per_hour"].get<double>(), 2.0 * 60.0);
}

TEST(TrafficLevel, TimeLossColumnByVehicleId) {
  const auto trips = read_tripinfo(kFixture);
  const std::string out = with_time_loss("id,vtype,reason\nego,ego_type,ok\nnone,x,ok\n", trips);
  EXPECT_EQ(out, "id,vtype,reason,time_loss\nego,ego_type,ok,17.13\nnone,x,ok,\n");
  EXPECT_THROW(with_time_loss("", trips), std::runtime_error);
}

TEST(TrafficTable, SameDefinitionsAsTheControlledMetrics) {
  TrafficTable table(2.0, 0.1);
  // v = 10 m/s on kappa 0.03: a_c 3 (over the limit) for two steps, then 0.
  table.add({"a", 0.1, 10.0, 0.0, 0.03, 5.0, 1.0}, "car", true);
  table.add({"a", 0.2, 10.0, 1.0, 0.03, 4.0, 2.0}, "car", true);
  table.add({"a", 0.3, 10.0, 1.0, 0.0, NAN, 3.0}, "car", true);
  table.add({"b", 0.3, 0.0, 0.0, 0.0, NAN, 0.0}, "truck", false);
  const auto rows = table.rows();
  ASSERT_EQ(rows.size(), 2u);
  const TrafficVehicleRow& a = rows[0];
  EXPECT_EQ(a.vtype, "car");
  EXPECT_TRUE(a.controlled);
  EXPECT_EQ(a.steps, 3);
  EXPECT_NEAR(a.travel_time_s, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(a.distance_m, 3.0);
  EXPECT_NEAR(a.max_abs_ac_lane, 3.0, 1e-12);
  EXPECT_NEAR(a.rms_ac_lane, std::sqrt(2.0 * 9.0 / 3.0), 1e-12);
  EXPECT_NEAR(a.seconds_over_ac_lane, 0.2, 1e-12);
  EXPECT_NEAR(a.max_abs_jerk, 10.0, 1e-9);                         // (1 - 0) / 0.1 on the second step
  EXPECT_NEAR(a.rms_jerk, std::sqrt(100.0 / 3.0), 1e-9);           // first step's jerk is 0, as metrics.cpp
  ASSERT_TRUE(a.min_gap_m.has_value());
  EXPECT_DOUBLE_EQ(*a.min_gap_m, 4.0);
  EXPECT_FALSE(rows[1].min_gap_m.has_value());
  const std::string csv = traffic_csv(rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), kTrafficCsvHeader);
  EXPECT_NE(csv.find("\nb,truck,0,"), std::string::npos);
  EXPECT_EQ(csv.back(), '\n');
}

TEST(TrafficLevel, ComfortGroupsShareOverTheLimit) {
  TrafficTable table(2.0, 0.1);
  table.add({"a", 0.1, 10.0, 0.0, 0.03, NAN, 1.0}, "car", true);   // over
  table.add({"b", 0.1, 10.0, 0.0, 0.0, NAN, 1.0}, "car", false);   // not
  table.add({"b", 0.2, 10.0, 0.0, 0.0, NAN, 2.0}, "car", false);
  const auto j = traffic_comfort_json(table.rows(), {3, 1, {{"car", "HBEFA3/PC_G_EU4"}}}, 2.0);
  EXPECT_DOUBLE_EQ(j["comfort"]["controlled"]["share_over_ac_lane"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["comfort"]["sumo_driven"]["share_over_ac_lane"].get<double>(), 0.0);
  EXPECT_NEAR(j["comfort"]["all"]["share_over_ac_lane"].get<double>(), 0.1 / 0.3, 1e-12);
  EXPECT_EQ(j["comfort"]["all"]["vehicles"], 2);
  EXPECT_TRUE(j["comfort"]["all"]["min_gap_m"].is_null());
  EXPECT_EQ(j["collisions"], 3);
  EXPECT_EQ(j["collisions_with_controlled"], 1);
  EXPECT_EQ(j["emission_classes"]["car"], "HBEFA3/PC_G_EU4");
}

}  // namespace
}  // namespace inlane::sim
