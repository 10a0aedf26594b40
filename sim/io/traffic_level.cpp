#include "sim/io/traffic_level.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/io/atomic_file.hpp"
#include "sim/io/metrics.hpp"

namespace inlane::sim {
namespace {

nlohmann::json spread(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return {{"mean", values.empty() ? 0.0 : sum / static_cast<double>(values.size())},
          {"p50", percentile(values, 50.0)},
          {"p95", percentile(values, 95.0)}};
}

nlohmann::json comfort_group(const std::vector<const TrafficVehicleRow*>& rows) {
  std::vector<double> rms_jerk, max_jerk, rms_ac, max_ac;
  double seconds = 0.0, over = 0.0, distance = 0.0, worst_ac = 0.0;
  std::optional<double> min_gap;
  for (const TrafficVehicleRow* r : rows) {
    seconds += r->travel_time_s;
    over += r->seconds_over_ac_lane;
    distance += r->distance_m;
    worst_ac = std::max(worst_ac, r->max_abs_ac_lane);
    rms_jerk.push_back(r->rms_jerk);
    max_jerk.push_back(r->max_abs_jerk);
    rms_ac.push_back(r->rms_ac_lane);
    max_ac.push_back(r->max_abs_ac_lane);
    if (r->min_gap_m) min_gap = std::min(min_gap.value_or(*r->min_gap_m), *r->min_gap_m);
  }
  nlohmann::json j = {{"vehicles", rows.size()},
                      {"vehicle_seconds", seconds},
                      {"distance_km", distance / 1000.0},
                      {"seconds_over_ac_lane", over},
                      {"share_over_ac_lane", seconds > 0.0 ? over / seconds : 0.0},
                      {"max_abs_ac_lane", worst_ac},
                      {"max_abs_ac_lane_per_vehicle", spread(max_ac)},
                      {"rms_ac_lane", spread(rms_ac)},
                      {"rms_jerk", spread(rms_jerk)},
                      {"max_abs_jerk", spread(max_jerk)}};
  j["min_gap_m"] = min_gap ? nlohmann::json(*min_gap) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json trips_group(const std::vector<const TripInfo*>& trips) {
  std::vector<double> duration, loss, waiting;
  double length = 0.0, fuel = 0.0, co2 = 0.0;
  int arrived = 0, with_emissions = 0;
  for (const TripInfo* t : trips) {
    duration.push_back(t->duration_s);
    loss.push_back(t->time_loss_s);
    waiting.push_back(t->waiting_time_s);
    arrived += t->arrived() ? 1 : 0;
    length += t->route_length_m;
    if (t->has_emissions) {
      ++with_emissions;
      fuel += t->fuel_mg;
      co2 += t->co2_mg;
    }
  }
  const double km = length / 1000.0;
  nlohmann::json j = {{"trips", trips.size()},         {"arrived", arrived},        {"route_km", km},
                      {"duration_s", spread(duration)}, {"time_loss_s", spread(loss)}, {"waiting_time_s", spread(waiting)},
                      {"with_emissions", with_emissions}};
  // mg / km = g per 1000 km: divide by 1000 for g/km.
  j["fuel_g_per_km"] = km > 0.0 && with_emissions > 0 ? nlohmann::json(fuel / 1000.0 / km) : nlohmann::json(nullptr);
  j["co2_g_per_km"] = km > 0.0 && with_emissions > 0 ? nlohmann::json(co2 / 1000.0 / km) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not JSON (" + std::string(e.what()) + ")");
  }
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

nlohmann::json traffic_comfort_json(const std::vector<TrafficVehicleRow>& rows, const TrafficCounts& counts,
                                    double ac_limit_mps2) {
  std::vector<const TrafficVehicleRow*> controlled, sumo, all;
  for (const TrafficVehicleRow& r : rows) {
    (r.controlled ? controlled : sumo).push_back(&r);
    all.push_back(&r);
  }
  nlohmann::json j;
  j["ac_limit_mps2"] = ac_limit_mps2;
  j["comfort"] = {{"controlled", comfort_group(controlled)}, {"sumo_driven", comfort_group(sumo)},
                  {"all", comfort_group(all)}};
  j["collisions"] = counts.collisions;
  j["collisions_with_controlled"] = counts.controlled_collisions;
  j["emission_classes"] = counts.emission_classes;
  return j;
}

void write_traffic_outputs(const std::string& dir, const std::vector<TrafficVehicleRow>& rows,
                           const TrafficCounts& counts, double ac_limit_mps2, bool complete, const std::string& reason) {
  write_file_atomically(dir + "/traffic.csv", traffic_csv(rows));
  nlohmann::json summary = read_json(dir + "/summary.json");
  if (summary.value("vehicles", 0) == 0) {  // the traffic alone: its own end decides
    summary["complete"] = complete;
    summary["reason"] = complete ? "no vehicle controlled: the traffic alone (" + reason + ")" : reason;
  }
  summary["traffic"] = traffic_comfort_json(rows, counts, ac_limit_mps2);
  write_file_atomically(dir + "/summary.json", summary.dump(2) + "\n");
}

nlohmann::json trips_json(const std::vector<TripInfo>& trips, const std::set<std::string>& controlled,
                          double sim_time_s) {
  std::vector<const TripInfo*> mine, sumo, all;
  double km = 0.0;
  int arrived = 0;
  for (const TripInfo& t : trips) {
    (controlled.count(t.id) > 0 ? mine : sumo).push_back(&t);
    all.push_back(&t);
    km += t.route_length_m / 1000.0;
    arrived += t.arrived() ? 1 : 0;
  }
  const double hours = sim_time_s / 3600.0;
  nlohmann::json j = {{"controlled", trips_group(mine)}, {"sumo_driven", trips_group(sumo)}, {"all", trips_group(all)}};
  j["throughput"] = {{"arrived", arrived},
                     {"arrived_per_hour", hours > 0.0 ? arrived / hours : 0.0},
                     {"vehicle_km_per_hour", hours > 0.0 ? km / hours : 0.0}};
  return j;
}

std::string with_time_loss(const std::string& text, const std::vector<TripInfo>& trips) {
  std::map<std::string, double> loss;
  for (const TripInfo& t : trips) loss[t.id] = t.time_loss_s;
  std::istringstream in(text);
  std::ostringstream out;
  std::string line;
  if (!std::getline(in, line) || line.rfind("id,", 0) != 0)
    throw std::runtime_error("vehicles.csv: expected a header starting with 'id,'");
  out << line << ",time_loss\n";
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto it = loss.find(line.substr(0, line.find(',')));
    std::ostringstream cell;
    if (it != loss.end()) cell << it->second;
    out << line << ',' << cell.str() << '\n';
  }
  return out.str();
}

TrafficRunStatus add_trip_outputs(const std::string& dir) {
  try {
    const std::vector<TripInfo> trips = read_tripinfo(dir + "/tripinfo.xml");
    const std::string vehicles_path = dir + "/vehicles.csv";
    const std::string vehicles_text = read_text(vehicles_path);
    std::set<std::string> controlled;
    {
      std::istringstream in(vehicles_text);
      std::string line;
      std::getline(in, line);  // header
      while (std::getline(in, line))
        if (!line.empty()) controlled.insert(line.substr(0, line.find(',')));
    }
    nlohmann::json summary = read_json(dir + "/summary.json");
    const double sim_time_s = summary.value("sim_time_s", 0.0);
    summary["traffic"]["trips"] = trips_json(trips, controlled, sim_time_s);
    write_file_atomically(vehicles_path, with_time_loss(vehicles_text, trips));
    write_file_atomically(dir + "/summary.json", summary.dump(2) + "\n");
    const auto reason = summary.find("reason");
    return {summary.value("complete", false), reason != summary.end() && reason->is_string() ? reason->get<std::string>() : ""};
  } catch (const std::exception& e) {
    const std::string reason = std::string("traffic level: ") + e.what();
    try {  // the run's summary must not pass for complete without its traffic level
      nlohmann::json summary = read_json(dir + "/summary.json");
      summary["complete"] = false;
      summary["reason"] = reason;
      write_file_atomically(dir + "/summary.json", summary.dump(2) + "\n");
    } catch (const std::exception&) {
      // no readable summary.json: the run's own reason stands
    }
    return {false, reason};
  }
}

}  // namespace inlane::sim
