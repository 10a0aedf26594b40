#pragma once
// A fleet run's traffic level, in DIR/summary.json's "traffic" object, for controlled
// and SUMO-driven vehicles separately (and all): first, when the controller ends, the
// comfort metrics of every vehicle (DIR/traffic.csv, sim/io/traffic_table.hpp) and the
// collisions; then, once SUMO has closed and written DIR/tripinfo.xml, the trips
// (duration, timeLoss, waitingTime, fuel and CO2 of SUMO's emission model) and the
// throughput, and a time_loss column in DIR/vehicles.csv.
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "sim/io/traffic_table.hpp"
#include "sim/io/tripinfo.hpp"

namespace inlane::sim {

struct TrafficCounts {
  int collisions = 0;             // distinct pairs of vehicles SUMO saw collide
  int controlled_collisions = 0;  // those with a controlled vehicle in them
  std::map<std::string, std::string> emission_classes;  // vType -> SUMO's emission class
};

// {"controlled": {...}, "sumo_driven": {...}, "all": {...}, "collisions": ..., ...}
nlohmann::json traffic_comfort_json(const std::vector<TrafficVehicleRow>& rows, const TrafficCounts& counts,
                                    double ac_limit_mps2);
// Writes DIR/traffic.csv and puts traffic_comfort_json into DIR/summary.json["traffic"]
// (a summary.json the fleet outputs wrote just before). With no controlled vehicle (the
// traffic alone) the run is complete when it ended so (`complete`, `reason`: how the
// run ended). Throws std::runtime_error.
void write_traffic_outputs(const std::string& dir, const std::vector<TrafficVehicleRow>& rows,
                           const TrafficCounts& counts, double ac_limit_mps2, bool complete = true,
                           const std::string& reason = "");

// {"controlled": {...}, "sumo_driven": {...}, "all": {...}, "throughput": {...}}:
// mean / p50 / p95 of duration, time loss and waiting time over every trip SUMO wrote
// (unfinished ones too, up to the end), fuel and CO2 per km, arrivals per hour.
nlohmann::json trips_json(const std::vector<TripInfo>& trips, const std::set<std::string>& controlled,
                          double sim_time_s);
// vehicles.csv's text with a time_loss column appended (tripinfo's timeLoss; empty for
// a vehicle tripinfo does not list). Throws std::runtime_error for a text without header.
std::string with_time_loss(const std::string& vehicles_csv_text, const std::vector<TripInfo>& trips);

// After SUMO closed: reads DIR/tripinfo.xml, adds trips_json to DIR/summary.json's
// "traffic" and time_loss to DIR/vehicles.csv. Returns the run's status as summary.json
// then says it; on an error summary.json is marked incomplete with it.
struct TrafficRunStatus {
  bool complete = false;
  std::string reason;  // one line
};
TrafficRunStatus add_trip_outputs(const std::string& dir);

}  // namespace inlane::sim
