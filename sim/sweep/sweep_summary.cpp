#include "sim/sweep/sweep_summary.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sim/sweep/csv_quoting.hpp"

namespace inlane::sim {
namespace {

const std::set<std::string> kOptionalKeys = {"max_abs_ac_lane", "stalled_s"};

// Ten significant digits: enough to tell two engines' runs apart, stable to print.
std::string number_cell(double value) {
  if (!std::isfinite(value)) return "";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

std::map<std::string, double> read_metrics(const std::filesystem::path& path) {
  std::map<std::string, double> metrics;
  std::ifstream in(path);
  if (!in) return metrics;
  nlohmann::json summary;
  try {
    in >> summary;
  } catch (const nlohmann::json::exception&) {
    return metrics;
  }
  if (!summary.is_object()) return metrics;
  for (const auto& [key, value] : summary.items()) {
    if (value.is_boolean()) metrics[key] = value.get<bool>() ? 1.0 : 0.0;
    else if (value.is_number()) metrics[key] = value.get<double>();
  }
  return metrics;
}

std::vector<std::string> present_keys(const std::vector<SweepRow>& rows, const std::vector<std::string>& keys) {
  std::vector<std::string> present;
  for (const auto& key : keys) {
    bool wanted = kOptionalKeys.count(key) == 0;
    for (const auto& row : rows) wanted = wanted || row.metrics.count(key) != 0;
    if (wanted) present.push_back(key);
  }
  return present;
}

}  // namespace

const std::vector<std::string>& sweep_physics_keys() {
  static const std::vector<std::string> keys = {
      "travel_time_s", "distance_m",   "max_abs_ac", "max_abs_ac_lane", "rms_ac",    "seconds_over_ac",
      "rms_jerk",      "max_abs_jerk", "max_abs_a",  "rms_a",           "max_a",     "min_a",
      "min_gap_m",     "min_ttc_s",    "collisions", "stalled_s",       "sumo_clipped_steps",
      "guide_line_builds", "steps",    "sim_time_s"};
  return keys;
}

const std::vector<std::string>& sweep_timing_keys() {
  static const std::vector<std::string> keys = {"solve_ms_p50", "solve_ms_p99", "solve_ms_max", "solver_ms_p50",
                                                "solver_ms_p99", "budget_overruns", "guide_line_ms_max", "wall_s",
                                                "realtime_factor"};
  return keys;
}

std::vector<SweepRow> read_sweep_rows(const std::filesystem::path& sweep_dir, const std::vector<SweepRun>& runs) {
  std::vector<SweepRow> rows;
  for (const auto& run : runs) {
    SweepRow row;
    row.run = run;
    row.state = read_run_state(sweep_dir, run);
    // Only a run started with this plan's command counts; a leftover of another plan does not.
    if (row.state.status == RunStatus::kComplete || row.state.status == RunStatus::kFailed)
      row.metrics = read_metrics(sweep_dir / run.run_dir / "summary.json");
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string sweep_summary_csv(const std::vector<SweepRow>& rows) {
  const auto physics = present_keys(rows, sweep_physics_keys());
  const auto& timing = sweep_timing_keys();
  std::ostringstream out;
  out << "index,scenario,controller,preset,seed,status,reason";
  for (const auto& key : physics) out << ',' << key;
  for (const auto& key : timing) out << ',' << key;
  out << ",run_dir\n";
  for (const auto& row : rows) {
    const SweepRun& r = row.run;
    out << r.index << ',' << csv_field(r.scenario) << ',' << r.controller << ',' << r.preset << ',' << r.seed << ','
        << status_name(row.state.status) << ',' << csv_field(row.state.status == RunStatus::kFailed ? row.state.reason : "");
    for (const auto* keys : {&physics, &timing})
      for (const auto& key : *keys) {
        const auto it = row.metrics.find(key);
        out << ',' << (it == row.metrics.end() ? "" : number_cell(it->second));
      }
    out << ',' << csv_field(r.run_dir) << '\n';
  }
  return out.str();
}

}  // namespace inlane::sim
