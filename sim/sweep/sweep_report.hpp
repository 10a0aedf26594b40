#pragma once
// DIR/report.md of a sweep: per scenario x controller x preset, the statistics over seeds
// (sim/sweep/seed_stats.hpp) of the metrics users compare, the box plots
// tools/sweep_plots.py draws, and the runs that failed with their reason. Only what the
// runs say is in it (no date, host or path), so the same runs give the same bytes.
#include <string>
#include <vector>

#include "sim/sweep/sweep_summary.hpp"

namespace inlane::sim {

struct ReportMetric {
  std::string key, title;
  int decimals;
  bool planner_only = false;  // SUMO's own driver plans nothing (solve time)
};
// travel time, distance, max |a_c| (and on the lanes when present), RMS jerk, min gap, collisions,
// stalled time (when present), solve p99 (planner runs only).
std::vector<ReportMetric> sweep_report_metrics(const std::vector<SweepRow>& rows);

std::string sweep_report_markdown(const std::vector<SweepRow>& rows);

}  // namespace inlane::sim
