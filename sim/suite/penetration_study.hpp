#pragma once
// `inlane suite --penetration 0,0.1,...`: each scenario run once per share P of
// planner-driven vehicles (a fleet, `inlane sim --ego '' --penetration P`; P = 0 is the
// traffic alone), and the traffic level of each run (its summary.json's "traffic",
// sim/io/traffic_level.hpp) tabulated against P: penetration.csv and report.md, plots
// by tools/penetration_report.py.
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "sim/suite/suite.hpp"
#include "sim/suite/suite_report.hpp"

namespace inlane::sim {

// The runs of the study, the largest share first (the longest runs start first, so
// that --jobs N ends sooner); directories DIR/<scenario>/p-<P>.
std::vector<SuiteRun> plan_penetration_runs(const SuiteOptions& options, const std::vector<std::string>& scenarios);

struct PenetrationRow {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  std::string scenario;
  double penetration = 0.0;
  bool complete = false;
  std::string reason, run_dir;
  double wall_s = kNone, sim_time_s = kNone;
  // Per group: all, controlled, sumo (SUMO-driven).
  struct Group {
    double vehicles = kNone, share_over_ac_lane = kNone, rms_jerk = kNone, time_loss_s = kNone,
           time_loss_p95_s = kNone, fuel_g_per_km = kNone;
  } all, controlled, sumo;
  double arrived_per_hour = kNone, vehicle_km_per_hour = kNone;
  double collisions = kNone, collisions_with_controlled = kNone;
  double solve_ms_p99_worst = kNone;
  std::string emission_classes;  // the distinct classes, ';'-separated
};

// From run.dir/summary.json (NaN where it has no traffic level).
PenetrationRow read_penetration_row(const SuiteRun& run, const std::filesystem::path& suite_dir);
std::string penetration_csv(const std::vector<PenetrationRow>& rows);
std::string penetration_markdown(const std::vector<PenetrationRow>& rows, const ReportContext& context);

}  // namespace inlane::sim
