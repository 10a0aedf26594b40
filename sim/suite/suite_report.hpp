#pragma once
// The suite's outputs: summary.csv (one row per scenario x controller x preset) and
// report.md (one table per scenario, links to the plots tools/report.py draws).
#include <nlohmann/json.hpp>

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "sim/suite/suite.hpp"

namespace inlane::sim {

// One row of summary.csv: a run's summary.json flattened, plus its outcome.
struct SuiteRow {
  std::string scenario, controller, preset;
  bool complete = false;
  std::string reason;
  // NaN where the run did not report the metric (shown as "–" / an empty CSV cell).
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  double travel_time_s = kNone, distance_m = kNone, max_abs_ac = kNone, seconds_over_ac = kNone;
  double max_abs_ac_lane = kNone;  // |v^2 kappa| on the lane shapes as SUMO draws them
  double stalled_s = kNone;        // at rest with nothing that holds it (sim/io/stall_log.hpp)
  double rms_jerk = kNone, max_abs_jerk = kNone, max_a = kNone, min_a = kNone, min_gap_m = kNone;
  int collisions = 0;
  double solve_ms_p50 = kNone, solve_ms_p99 = kNone, realtime_factor = kNone;
  // Planner steps whose plan is not Ipopt's optimum (a budget stop's iterate, the previous
  // plan, SLSQP, least violation, braking), % of the planned steps; steps where SUMO
  // drove another speed than commanded (its safety checks).
  double not_optimal_pct = kNone;
  int sumo_clipped_steps = 0;
  int jobs = 1;              // runs at once when this one ran (solve times and real-time factor depend on it)
  bool has_metrics = false;  // false when the run left no readable summary.json
  std::string run_dir;       // relative to the suite folder
};

// Reads run.dir/summary.json; metrics it lacks stay NaN.
SuiteRow read_suite_row(const SuiteRun& run, const std::filesystem::path& suite_dir);

// A run's DIR/summary.json as an object; null when it is missing or unreadable.
nlohmann::json read_run_summary(const std::filesystem::path& run_dir);

std::string summary_csv(const std::vector<SuiteRow>& rows);

struct ReportContext {
  std::string sumo_version, commit, machine, command;
  double a_c_max = 2.0;
  int jobs = 1;  // runs at once
};
ReportContext describe_environment(const std::filesystem::path& source_dir, const std::string& command);

std::string report_markdown(const std::vector<SuiteRow>& rows, const ReportContext& context);

}  // namespace inlane::sim
