#include "sim/io/fleet_outputs.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>

#include "sim/io/steps_csv.hpp"

namespace inlane::sim {
namespace {

std::string optional_number(const std::optional<double>& value) { return value ? csv_number(*value) : ""; }

std::string rung_list(const std::map<std::string, int>& counts) {
  std::string out;
  for (const auto& [rung, n] : counts) out += (out.empty() ? "" : ";") + rung + ":" + std::to_string(n);
  return out;
}

}  // namespace

std::string vehicles_csv(const std::vector<FleetVehicle>& vehicles) {
  std::ostringstream out;
  out << "id,vtype,depart,complete,travel_time,distance,max_abs_ac,rms_ac,max_abs_ac_lane,rms_ac_lane,"
         "seconds_over_ac_lane,rms_jerk,max_abs_jerk,min_gap,min_ttc,collisions,stalled,solve_ms_p50,"
         "solve_ms_p99,solve_cpu_ms_p99,rungs,inserted_over_limit_s,max_abs_ac_settled,max_abs_ac_lane_settled,reason\n";
  for (const FleetVehicle& v : vehicles) {
    const RunSummary& s = v.summary;
    const RunMetrics& m = s.metrics;
    std::string reason = s.reason;
    std::replace(reason.begin(), reason.end(), ',', ';');  // one field
    out << s.ego_id << ',' << v.vtype << ',' << csv_number(v.depart_s) << ',' << (s.complete ? 1 : 0) << ','
        << csv_number(m.travel_time_s) << ',' << csv_number(m.distance_m) << ',' << csv_number(m.max_abs_ac) << ','
        << csv_number(m.rms_ac) << ',' << csv_number(m.max_abs_ac_lane) << ',' << csv_number(m.rms_ac_lane) << ','
        << csv_number(m.seconds_over_ac_lane) << ',' << csv_number(m.rms_jerk) << ',' << csv_number(m.max_abs_jerk)
        << ',' << optional_number(m.min_gap_m) << ',' << optional_number(m.min_ttc_s) << ',' << s.collisions << ','
        << csv_number(s.stalled_s) << ',' << csv_number(m.solve_ms_p50) << ',' << csv_number(m.solve_ms_p99) << ','
        << csv_number(m.solve_cpu_ms_p99) << ',' << rung_list(m.rung_counts) << ',' << csv_number(s.inserted_over_limit_s) << ','
        << csv_number(s.max_abs_ac_settled) << ',' << csv_number(s.max_abs_ac_lane_settled) << ',' << reason << '\n';
  }
  return out.str();
}

std::string fleet_summary_json(const std::vector<FleetVehicle>& vehicles, const RunSummary& labels, double sim_time_s,
                               double wall_s) {
  nlohmann::json j;
  j["controller"] = labels.controller;
  j["preset"] = labels.preset;
  j["config"] = labels.config;
  j["command"] = labels.command;
  j["vehicles"] = vehicles.size();
  int complete = 0, collisions = 0;
  double stalled = 0.0, max_ac = 0.0, max_ac_lane = 0.0, worst_p99 = 0.0, worst_cpu_p99 = 0.0, sum_jerk = 0.0, sum_time = 0.0;
  double settled_ac = 0.0, settled_ac_lane = 0.0;
  int inserted_over = 0;
  std::string reason;
  for (const FleetVehicle& v : vehicles) {
    const RunSummary& s = v.summary;
    complete += s.complete ? 1 : 0;
    if (!s.complete && reason.empty()) reason = s.ego_id + ": " + s.reason;
    collisions += s.collisions;
    stalled += s.stalled_s;
    max_ac = std::max(max_ac, s.metrics.max_abs_ac);
    max_ac_lane = std::max(max_ac_lane, s.metrics.max_abs_ac_lane);
    settled_ac = std::max(settled_ac, s.max_abs_ac_settled);
    settled_ac_lane = std::max(settled_ac_lane, s.max_abs_ac_lane_settled);
    inserted_over += s.inserted_over_limit_s > 0.0 ? 1 : 0;
    worst_p99 = std::max(worst_p99, s.metrics.solve_ms_p99);
    worst_cpu_p99 = std::max(worst_cpu_p99, s.metrics.solve_cpu_ms_p99);
    sum_jerk += s.metrics.rms_jerk;
    sum_time += s.metrics.travel_time_s;
  }
  const double n = std::max<double>(1.0, static_cast<double>(vehicles.size()));
  j["complete"] = !vehicles.empty() && complete == static_cast<int>(vehicles.size());
  j["reason"] = vehicles.empty() ? "no vehicle was controlled" : reason.empty() ? "every vehicle complete" : reason;
  j["vehicles_complete"] = complete;
  j["collisions"] = collisions;
  j["stalled_s"] = stalled;
  j["max_abs_ac"] = max_ac;
  j["max_abs_ac_lane"] = max_ac_lane;
  j["ac_limit_mps2"] = labels.ac_limit_mps2;
  // Vehicles SUMO inserted over the limit, and the maxima once each was within it.
  j["inserted_over_limit"] = inserted_over;
  j["max_abs_ac_settled"] = settled_ac;
  j["max_abs_ac_lane_settled"] = settled_ac_lane;
  j["mean_rms_jerk"] = sum_jerk / n;
  j["mean_travel_time_s"] = sum_time / n;
  j["solve_ms_p99_worst"] = worst_p99;
  j["solve_cpu_ms_p99_worst"] = worst_cpu_p99;  // the same in planning-thread CPU time
  j["sim_time_s"] = sim_time_s;
  j["wall_s"] = wall_s;
  j["realtime_factor"] = wall_s > 0.0 ? sim_time_s / wall_s : 0.0;
  return j.dump(2) + "\n";
}

}  // namespace inlane::sim
