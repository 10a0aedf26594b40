#include "sim/sweep/sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <sstream>

#include "sim/sweep/seed_list.hpp"
#include "sim/sweep/seed_stats.hpp"

namespace inlane::sim {
namespace {

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

template <typename Get>
std::vector<std::string> distinct(const std::vector<SweepRow>& rows, Get get) {
  std::vector<std::string> values;
  for (const auto& row : rows) {
    const std::string value = get(row);
    if (std::find(values.begin(), values.end(), value) == values.end()) values.push_back(value);
  }
  return values;
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + (item.empty() ? std::string("–") : item);
  return text;
}

std::string counts_line(const std::vector<SweepRow>& rows) {
  std::map<RunStatus, int> counts;
  for (const auto& row : rows) ++counts[row.state.status];
  std::ostringstream out;
  out << rows.size() << " runs: " << counts[RunStatus::kComplete] << " complete, " << counts[RunStatus::kFailed]
      << " failed, " << counts[RunStatus::kStarted] << " started and unfinished, " << counts[RunStatus::kPending]
      << " pending";
  return out.str();
}

void metric_rows(std::ostringstream& out, const std::vector<SweepRow>& group, const ReportMetric& metric,
                 const std::string& label) {
  std::vector<double> values;
  for (const auto& row : group) {
    if (row.state.status != RunStatus::kComplete) continue;  // an unfinished ride has no travel time to average
    const auto it = row.metrics.find(metric.key);
    values.push_back(it == row.metrics.end() ? NAN : it->second);
  }
  const SeedStats s = seed_stats(values);
  const int d = metric.decimals;
  out << "| " << metric.title << " | " << label << " | " << s.n << " | ";
  if (s.n == 0) {
    out << "– | – | – | – | – |\n";
    return;
  }
  out << fixed(s.mean, d) << " | " << (s.n > 1 ? fixed(s.sd, d) : "–") << " | " << fixed(s.min, d) << " | "
      << fixed(s.max, d) << " | " << (s.n > 1 ? "[" + fixed(s.ci_low, d) + ", " + fixed(s.ci_high, d) + "]" : "–")
      << " |\n";
}

void scenario_section(std::ostringstream& out, const std::vector<SweepRow>& rows, const std::string& scenario,
                      const std::vector<ReportMetric>& metrics) {
  std::vector<SweepRow> mine;
  std::copy_if(rows.begin(), rows.end(), std::back_inserter(mine), [&](const SweepRow& r) { return r.run.scenario == scenario; });
  const auto labels = distinct(mine, [](const SweepRow& r) { return r.run.label(); });
  out << "\n## " << scenario << "\n\n"
      << "![box plots over seeds](plots/" << scenario << ".png)\n\n"
      << "| metric | controller | n | mean | sd | min | max | 95 % CI of the mean |\n"
      << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& metric : metrics)
    for (const auto& label : labels) {
      if (metric.planner_only && label.rfind("planner", 0) != 0) continue;
      std::vector<SweepRow> group;
      std::copy_if(mine.begin(), mine.end(), std::back_inserter(group), [&](const SweepRow& r) { return r.run.label() == label; });
      metric_rows(out, group, metric, label);
    }
}

void failures_section(std::ostringstream& out, const std::vector<SweepRow>& rows) {
  bool any = false;
  for (const auto& row : rows) {
    if (row.state.status != RunStatus::kFailed) continue;
    if (!any) out << "\n## Failed runs\n\n`inlane sweep --rerun-failed --out DIR` runs them again.\n\n";
    any = true;
    std::string reason = row.state.reason;
    std::replace(reason.begin(), reason.end(), '|', '/');
    out << "- " << row.run.index << ": " << row.run.scenario << ' ' << row.run.label() << " seed " << row.run.seed
        << " (" << row.run.run_dir << "): " << reason << '\n';
  }
}

}  // namespace

std::vector<ReportMetric> sweep_report_metrics(const std::vector<SweepRow>& rows) {
  auto present = [&](const std::string& key) {
    return std::any_of(rows.begin(), rows.end(), [&](const SweepRow& r) { return r.metrics.count(key) != 0; });
  };
  // Distance next to travel time: with --end cutting the runs short, travel time is the end.
  std::vector<ReportMetric> metrics = {{"travel_time_s", "travel time [s]", 2},
                                       {"distance_m", "distance [m]", 1},
                                       {"max_abs_ac", "max \\|a_c\\| [m/s²]", 3}};
  if (present("max_abs_ac_lane")) metrics.push_back({"max_abs_ac_lane", "max \\|a_c\\| on the lanes [m/s²]", 3});
  metrics.insert(metrics.end(), {{"rms_jerk", "RMS jerk [m/s³]", 3}, {"min_gap_m", "min gap [m]", 2},
                                 {"collisions", "collisions", 2}});
  if (present("stalled_s")) metrics.push_back({"stalled_s", "stalled [s]", 1});
  metrics.push_back({"solve_ms_p99", "solve p99 [ms]", 2, true});
  return metrics;
}

std::string sweep_report_markdown(const std::vector<SweepRow>& rows) {
  std::vector<int> seeds;
  for (const auto& row : rows)
    if (std::find(seeds.begin(), seeds.end(), row.run.seed) == seeds.end()) seeds.push_back(row.run.seed);
  std::ostringstream out;
  out << "# inlane sweep report\n\n"
      << "- " << counts_line(rows) << "\n"
      << "- scenarios: " << joined(distinct(rows, [](const SweepRow& r) { return r.run.scenario; })) << "\n"
      << "- controllers: " << joined(distinct(rows, [](const SweepRow& r) { return r.run.label(); })) << "\n"
      << "- seeds: " << seed_list_text(seeds) << " (" << seeds.size() << ")\n\n"
      << "Statistics over the seeds of each controller's complete runs: n, mean, sample standard "
         "deviation, min, max and the 95 % confidence interval of the mean (Student t with n−1 "
         "degrees of freedom; – when n < 2). max |a_c| is max |v²κ| on the smoothed guide line; min "
         "gap is to the leader, bumper to bumper (n counts the runs that had one). Everything is "
         "deterministic for fixed seeds except solve p99, a timing of the machine that ran it and "
         "of its load. Per-run values: summary.csv.\n";
  const auto metrics = sweep_report_metrics(rows);
  for (const auto& scenario : distinct(rows, [](const SweepRow& r) { return r.run.scenario; }))
    scenario_section(out, rows, scenario, metrics);
  failures_section(out, rows);
  return out.str();
}

}  // namespace inlane::sim
