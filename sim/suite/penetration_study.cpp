#include "sim/suite/penetration_study.hpp"
#include "sim/suite/suite_report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

namespace inlane::sim {
namespace {

std::string format(double value, int decimals) {
  if (!std::isfinite(value)) return "";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string cell(double value, int decimals) {
  const std::string text = format(value, decimals);
  return text.empty() ? "–" : text;
}

// j[a][b]... as a number, NaN when any step is missing.
double at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* node = &j;
  for (const char* key : path) {
    if (!node->is_object()) return PenetrationRow::kNone;
    const auto it = node->find(key);
    if (it == node->end()) return PenetrationRow::kNone;
    node = &*it;
  }
  return node->is_number() ? node->get<double>() : PenetrationRow::kNone;
}

PenetrationRow::Group group(const nlohmann::json& traffic, const char* name) {
  PenetrationRow::Group g;
  g.vehicles = at(traffic, {"comfort", name, "vehicles"});
  g.share_over_ac_lane = at(traffic, {"comfort", name, "share_over_ac_lane"});
  g.rms_jerk = at(traffic, {"comfort", name, "rms_jerk", "mean"});
  g.time_loss_s = at(traffic, {"trips", name, "time_loss_s", "mean"});
  g.time_loss_p95_s = at(traffic, {"trips", name, "time_loss_s", "p95"});
  g.fuel_g_per_km = at(traffic, {"trips", name, "fuel_g_per_km"});
  if (g.vehicles == 0.0) g.share_over_ac_lane = g.rms_jerk = g.time_loss_s = g.time_loss_p95_s = PenetrationRow::kNone;
  return g;
}

}  // namespace

std::string penetration_label(double share) { return "p-" + format(share, 2); }

std::vector<SuiteRun> plan_penetration_runs(const SuiteOptions& options, const std::vector<std::string>& scenarios) {
  std::vector<double> shares = options.penetrations;
  std::sort(shares.rbegin(), shares.rend());
  std::vector<SuiteRun> runs;
  for (const double share : shares)
    for (const auto& scenario : scenarios) {
      SuiteRun run;
      run.scenario = scenario;
      run.controller = "planner";
      run.preset = options.presets.empty() ? "comfort" : options.presets.front();
      run.penetration = share;
      run.dir = options.out_dir / scenario / penetration_label(share);
      runs.push_back(run);
    }
  return runs;
}

PenetrationRow read_penetration_row(const SuiteRun& run, const std::filesystem::path& suite_dir) {
  PenetrationRow row;
  row.scenario = run.scenario;
  row.penetration = run.penetration;
  row.run_dir = std::filesystem::relative(run.dir, suite_dir).string();
  row.reason = run.failure;
  row.wall_s = run.wall_s;
  const nlohmann::json summary = read_run_summary(run.dir);
  if (!summary.is_object()) {
    if (row.reason.empty()) row.reason = "no readable summary.json";
    return row;
  }
  row.complete = summary.value("complete", false) && run.failure.empty();
  if (row.reason.empty() && summary.contains("reason") && summary["reason"].is_string())
    row.reason = summary["reason"].get<std::string>();
  row.sim_time_s = at(summary, {"sim_time_s"});
  row.solve_ms_p99_worst = at(summary, {"solve_ms_p99_worst"});
  if (!std::isfinite(row.wall_s) || row.wall_s <= 0.0) row.wall_s = at(summary, {"wall_s"});
  const auto it = summary.find("traffic");
  if (it == summary.end() || !it->is_object()) {
    if (row.complete) row.reason = "no traffic level in summary.json";
    row.complete = false;
    return row;
  }
  const nlohmann::json& traffic = *it;
  row.all = group(traffic, "all");
  row.controlled = group(traffic, "controlled");
  row.sumo = group(traffic, "sumo_driven");
  row.arrived_per_hour = at(traffic, {"trips", "throughput", "arrived_per_hour"});
  row.vehicle_km_per_hour = at(traffic, {"trips", "throughput", "vehicle_km_per_hour"});
  if (!(row.controlled.vehicles > 0.0)) row.solve_ms_p99_worst = PenetrationRow::kNone;  // nothing planned
  row.collisions = at(traffic, {"collisions"});
  row.collisions_with_controlled = at(traffic, {"collisions_with_controlled"});
  std::set<std::string> classes;
  if (traffic.contains("emission_classes") && traffic["emission_classes"].is_object())
    for (const auto& [vtype, name] : traffic["emission_classes"].items())
      if (name.is_string()) classes.insert(name.get<std::string>());
  for (const auto& name : classes) row.emission_classes += (row.emission_classes.empty() ? "" : ";") + name;
  return row;
}

std::string penetration_csv(const std::vector<PenetrationRow>& rows) {
  std::ostringstream out;
  out << "scenario,penetration,complete,reason,sim_time_s,wall_s,vehicles,controlled_vehicles,"
         "share_over_ac_lane,share_over_ac_lane_controlled,share_over_ac_lane_sumo,"
         "rms_jerk,rms_jerk_controlled,rms_jerk_sumo,time_loss_s,time_loss_s_controlled,time_loss_s_sumo,"
         "time_loss_p95_s,arrived_per_hour,vehicle_km_per_hour,fuel_g_per_km,fuel_g_per_km_controlled,"
         "fuel_g_per_km_sumo,collisions,collisions_with_controlled,solve_ms_p99_worst,emission_classes,run_dir\n";
  for (const auto& r : rows) {
    std::string reason = r.reason;
    std::replace(reason.begin(), reason.end(), ',', ';');
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    out << r.scenario << ',' << format(r.penetration, 2) << ',' << (r.complete ? 1 : 0) << ',' << reason << ','
        << format(r.sim_time_s, 1) << ',' << format(r.wall_s, 1) << ',' << format(r.all.vehicles, 0) << ','
        << format(r.controlled.vehicles, 0) << ',' << format(r.all.share_over_ac_lane, 5) << ','
        << format(r.controlled.share_over_ac_lane, 5) << ',' << format(r.sumo.share_over_ac_lane, 5) << ','
        << format(r.all.rms_jerk, 4) << ',' << format(r.controlled.rms_jerk, 4) << ',' << format(r.sumo.rms_jerk, 4)
        << ',' << format(r.all.time_loss_s, 3) << ',' << format(r.controlled.time_loss_s, 3) << ','
        << format(r.sumo.time_loss_s, 3) << ',' << format(r.all.time_loss_p95_s, 3) << ','
        << format(r.arrived_per_hour, 1) << ',' << format(r.vehicle_km_per_hour, 1) << ','
        << format(r.all.fuel_g_per_km, 2) << ',' << format(r.controlled.fuel_g_per_km, 2) << ','
        << format(r.sumo.fuel_g_per_km, 2) << ',' << format(r.collisions, 0) << ','
        << format(r.collisions_with_controlled, 0) << ',' << format(r.solve_ms_p99_worst, 2) << ','
        << r.emission_classes << ',' << r.run_dir << '\n';
  }
  return out.str();
}

std::string penetration_markdown(const std::vector<PenetrationRow>& rows, const ReportContext& context) {
  std::ostringstream out;
  out << "# inlane penetration study\n\n"
      << "- command: `" << context.command << "`\n"
      << "- SUMO: " << (context.sumo_version.empty() ? "unknown" : context.sumo_version) << "\n"
      << "- commit: " << context.commit << "\n"
      << "- machine: " << context.machine << "; runs at once: " << context.jobs << "\n\n"
      << "Each run is one `inlane sim` of the scenario with a share P of the departing vehicles "
         "driven by the planner (P = 0: SUMO drives everyone). Every vehicle is measured the same "
         "way (DIR/traffic.csv): the share of vehicle-seconds with |v²κ| on the lane shapes over "
         "a_c,max = " << format(context.a_c_max, 1) << " m/s², the mean over vehicles of RMS jerk; "
         "from SUMO's tripinfo (unfinished trips included, up to the end): mean time loss, arrivals "
         "per hour and vehicle-km per hour, fuel per km (SUMO's emission model; the classes are listed); "
         "collisions are distinct pairs SUMO reported (with a controlled vehicle in brackets). "
         "Values: all vehicles / controlled / SUMO-driven.\n";
  std::vector<std::string> scenarios;
  for (const auto& r : rows)
    if (std::find(scenarios.begin(), scenarios.end(), r.scenario) == scenarios.end()) scenarios.push_back(r.scenario);
  for (const auto& scenario : scenarios) {
    std::vector<PenetrationRow> mine;
    for (const auto& r : rows)
      if (r.scenario == scenario) mine.push_back(r);
    std::sort(mine.begin(), mine.end(), [](const auto& a, const auto& b) { return a.penetration < b.penetration; });
    out << "\n## " << scenario << "\n\n"
        << "| P | vehicles (controlled) | over a_c,max [% of veh-s] | RMS jerk [m/s³] | mean time loss [s] | "
           "arrived [1/h] | veh-km/h | fuel [g/km] | collisions | solve p99 [ms] | wall [s] | status |\n"
        << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    auto three = [](const PenetrationRow& r, double PenetrationRow::Group::*field, double scale, int decimals) {
      return cell(r.all.*field * scale, decimals) + " / " + cell(r.controlled.*field * scale, decimals) + " / " +
             cell(r.sumo.*field * scale, decimals);
    };
    for (const auto& r : mine) {
      std::string status = r.complete ? "complete" : "FAILED: " + (r.reason.empty() ? "incomplete" : r.reason);
      std::replace(status.begin(), status.end(), '|', '/');
      out << "| [" << format(r.penetration, 2) << "](" << r.run_dir << ") | " << cell(r.all.vehicles, 0) << " ("
          << cell(r.controlled.vehicles, 0) << ") | " << three(r, &PenetrationRow::Group::share_over_ac_lane, 100.0, 2)
          << " | " << three(r, &PenetrationRow::Group::rms_jerk, 1.0, 2) << " | "
          << three(r, &PenetrationRow::Group::time_loss_s, 1.0, 2) << " | " << cell(r.arrived_per_hour, 0) << " | "
          << cell(r.vehicle_km_per_hour, 0) << " | " << three(r, &PenetrationRow::Group::fuel_g_per_km, 1.0, 1)
          << " | " << cell(r.collisions, 0) << " (" << cell(r.collisions_with_controlled, 0) << ") | "
          << cell(r.solve_ms_p99_worst, 1) << " | " << cell(r.wall_s, 0) << " | " << status << " |\n";
    }
    if (!mine.empty() && !mine.front().emission_classes.empty())
      out << "\nEmission classes: " << mine.front().emission_classes << ".\n";
    out << "\n![traffic level against P](plots/" << scenario << "_penetration.png)\n";
  }
  return out.str();
}

}  // namespace inlane::sim
