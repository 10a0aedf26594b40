#include "sim/suite/suite_report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <sys/utsname.h>
#include <thread>

namespace inlane::sim {
namespace {

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

double number_or_missing(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return kMissing;
  return it->get<double>();
}

std::string format(double value, int decimals = 2) {
  if (!std::isfinite(value)) return "";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string cell(double value, int decimals = 2) {
  const std::string text = format(value, decimals);
  return text.empty() ? "–" : text;
}

std::string run_command(const std::string& command) {
  std::string output;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    std::array<char, 256> buffer{};
    while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
    pclose(pipe);
  }
  while (!output.empty() && (output.back() == '\n' || output.back() == ' ')) output.pop_back();
  return output;
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace

nlohmann::json read_run_summary(const std::filesystem::path& run_dir) {
  std::ifstream in(run_dir / "summary.json");
  nlohmann::json summary;
  try {
    if (in) in >> summary;
  } catch (const nlohmann::json::exception&) {
    return nlohmann::json();
  }
  return summary.is_object() ? summary : nlohmann::json();
}

SuiteRow read_suite_row(const SuiteRun& run, const std::filesystem::path& suite_dir) {
  SuiteRow row;
  row.scenario = run.scenario;
  row.controller = run.controller;
  row.preset = run.preset;
  row.run_dir = std::filesystem::relative(run.dir, suite_dir).string();
  row.reason = run.failure;
  row.jobs = run.jobs;
  const nlohmann::json summary = read_run_summary(run.dir);
  if (!summary.is_object()) {
    if (row.reason.empty()) row.reason = "no readable summary.json";
    return row;
  }
  row.has_metrics = true;
  row.complete = summary.value("complete", false) && run.failure.empty();
  if (row.reason.empty() && summary.contains("reason") && summary["reason"].is_string())
    row.reason = summary["reason"].get<std::string>();
  row.travel_time_s = number_or_missing(summary, "travel_time_s");
  row.distance_m = number_or_missing(summary, "distance_m");
  row.max_abs_ac = number_or_missing(summary, "max_abs_ac");
  row.seconds_over_ac = number_or_missing(summary, "seconds_over_ac");
  row.max_abs_ac_lane = number_or_missing(summary, "max_abs_ac_lane");
  row.stalled_s = number_or_missing(summary, "stalled_s");
  row.rms_jerk = number_or_missing(summary, "rms_jerk");
  row.max_abs_jerk = number_or_missing(summary, "max_abs_jerk");
  row.max_a = number_or_missing(summary, "max_a");
  row.min_a = number_or_missing(summary, "min_a");
  row.min_gap_m = number_or_missing(summary, "min_gap_m");
  const double collisions = number_or_missing(summary, "collisions");
  row.collisions = std::isfinite(collisions) ? static_cast<int>(collisions) : 0;
  row.solve_ms_p50 = number_or_missing(summary, "solve_ms_p50");
  row.solve_ms_p99 = number_or_missing(summary, "solve_ms_p99");
  if (summary.contains("status_counts") && summary["status_counts"].is_object()) {
    double planned = 0.0, optimal = 0.0;
    for (const auto& [status, count] : summary["status_counts"].items()) {
      if (!count.is_number()) continue;
      planned += count.get<double>();
      if (status == "optimal") optimal += count.get<double>();
    }
    if (planned > 0.0) row.not_optimal_pct = 100.0 * (planned - optimal) / planned;
  }
  const double clipped = number_or_missing(summary, "sumo_clipped_steps");
  row.sumo_clipped_steps = std::isfinite(clipped) ? static_cast<int>(clipped) : 0;
  row.realtime_factor = number_or_missing(summary, "realtime_factor");
  return row;
}

std::string summary_csv(const std::vector<SuiteRow>& rows) {
  std::ostringstream out;
  out << "scenario,controller,preset,complete,reason,travel_time_s,distance_m,max_abs_ac,"
         "seconds_over_ac,rms_jerk,max_abs_jerk,max_a,min_a,min_gap_m,collisions,"
         "solve_ms_p50,solve_ms_p99,not_optimal_pct,sumo_clipped_steps,realtime_factor,max_abs_ac_lane,stalled_s,jobs,"
         "run_dir\n";
  for (const auto& r : rows) {
    std::string reason = r.reason;
    std::replace(reason.begin(), reason.end(), ',', ';');
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    out << r.scenario << ',' << r.controller << ',' << r.preset << ',' << (r.complete ? 1 : 0) << ','
        << reason << ',' << format(r.travel_time_s) << ',' << format(r.distance_m) << ','
        << format(r.max_abs_ac, 3) << ',' << format(r.seconds_over_ac) << ',' << format(r.rms_jerk, 3)
        << ',' << format(r.max_abs_jerk, 3) << ',' << format(r.max_a, 3) << ',' << format(r.min_a, 3)
        << ',' << format(r.min_gap_m) << ',' << (r.has_metrics ? std::to_string(r.collisions) : "")
        << ',' << format(r.solve_ms_p50, 3) << ',' << format(r.solve_ms_p99, 3) << ','
        << format(r.not_optimal_pct, 2) << ',' << (r.has_metrics ? std::to_string(r.sumo_clipped_steps) : "")
        << ',' << format(r.realtime_factor, 1) << ',' << format(r.max_abs_ac_lane, 3) << ',' << format(r.stalled_s, 1) << ','
        << r.jobs << ','
        << r.run_dir << '\n';
  }
  return out.str();
}

ReportContext describe_environment(const std::filesystem::path& source_dir, const std::string& command) {
  ReportContext context;
  context.command = command;
  context.sumo_version = first_line(run_command("sumo --version 2>/dev/null"));
  context.commit = run_command("git -C '" + source_dir.string() + "' describe --always --dirty 2>/dev/null");
  if (context.commit.empty()) context.commit = "unknown";
  std::string cpu = run_command("grep -m1 'model name' /proc/cpuinfo 2>/dev/null | cut -d: -f2");
  utsname uts{};
  uname(&uts);
  context.machine = std::string(uts.sysname) + " " + uts.release + " " + uts.machine + ", " +
                    std::to_string(std::thread::hardware_concurrency()) + " cores" +
                    (cpu.empty() ? "" : "," + cpu);
  return context;
}

std::string report_markdown(const std::vector<SuiteRow>& rows, const ReportContext& context) {
  std::ostringstream out;
  out << "# inlane suite report\n\n"
      << "- command: `" << context.command << "`\n"
      << "- SUMO: " << (context.sumo_version.empty() ? "unknown" : context.sumo_version) << "\n"
      << "- commit: " << context.commit << "\n"
      << "- machine: " << context.machine << "\n"
      << "- lateral limit a_c,max = " << format(context.a_c_max, 1)
      << " m/s²; physics metrics are deterministic (fixed seeds), timings are this machine's.\n"
      << "- runs at once: " << context.jobs << " (`--jobs`); solve times and real-time factors were "
      << "measured with " << context.jobs << (context.jobs == 1 ? " run" : " runs")
      << " sharing the machine (`--jobs 1` for timing studies).\n\n"
      << "Columns: travel time (the run's end when the ego had not arrived by then) and distance "
         "driven; max |a_c| = max |v²κ| on the smoothed guide line / on the "
         "lane shapes as SUMO draws them (a vertex's turn spread over its half segments); seconds "
         "with |a_c| over the limit; RMS and max |jerk|; max and min longitudinal a; min gap "
         "to the leader (bumper to bumper); SUMO collisions; seconds stalled (at rest with no "
         "leader, light, stop or priority foe holding the ego); planner solve time p50 / p99 per "
         "step; planned steps whose plan is not Ipopt's optimum (a budget stop's feasible "
         "iterate, the previous plan, SLSQP, least violation, braking); steps where SUMO drove "
         "another speed than commanded (its safe-speed, right-of-way and signal checks); "
         "real-time factor (simulated s per wall s).\n";

  std::vector<std::string> scenarios;
  for (const auto& r : rows)
    if (std::find(scenarios.begin(), scenarios.end(), r.scenario) == scenarios.end())
      scenarios.push_back(r.scenario);
  const std::string jobs_note = std::to_string(context.jobs) + " at once";
  for (const auto& scenario : scenarios) {
    out << "\n## " << scenario << "\n\n"
        << "| controller | preset | travel time [s] | distance [m] | max \\|ac\\| guide / lanes [m/s²] | over limit [s] | "
           "RMS jerk [m/s³] | max \\|jerk\\| [m/s³] | max a [m/s²] | min a [m/s²] | "
           "min gap [m] | collisions | stalled [s] | solve p50 / p99 [ms], " << jobs_note << " | not optimal [%] | "
           "SUMO clipped [steps] | real-time factor, " << jobs_note << " | status |\n"
        << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : rows) {
      if (r.scenario != scenario) continue;
      std::string status = r.complete ? "complete" : "FAILED: " + (r.reason.empty() ? "incomplete" : r.reason);
      std::replace(status.begin(), status.end(), '|', '/');
      std::replace(status.begin(), status.end(), '\n', ' ');
      const bool planner = r.controller != "sumo";
      out << "| [" << r.controller << "](" << r.run_dir << ") | " << (r.preset.empty() ? "–" : r.preset)
          << " | " << cell(r.travel_time_s, 1) << " | " << cell(r.distance_m, 0) << " | " << cell(r.max_abs_ac) << " / " << cell(r.max_abs_ac_lane) << " | "
          << cell(r.seconds_over_ac, 1) << " | " << cell(r.rms_jerk) << " | " << cell(r.max_abs_jerk)
          << " | " << cell(r.max_a) << " | " << cell(r.min_a) << " | " << cell(r.min_gap_m, 1) << " | "
          << (r.has_metrics ? std::to_string(r.collisions) : "–") << " | " << cell(r.stalled_s, 1) << " | "
          << (planner && std::isfinite(r.solve_ms_p99) ? cell(r.solve_ms_p50, 1) + " / " + cell(r.solve_ms_p99, 1) : "–")
          << " | " << (planner ? cell(r.not_optimal_pct, 1) : "–") << " | "
          << (r.has_metrics && planner ? std::to_string(r.sumo_clipped_steps) : "–") << " | "
          << cell(r.realtime_factor, 1) << " | " << status << " |\n";
    }
    out << "\nPlots: ![speed over distance](plots/" << scenario << "_speed.png) "
        << "![a, jerk, ac over time](plots/" << scenario << "_dynamics.png) "
        << "![path-time graph](plots/" << scenario << "_path_time.png) "
        << "![guide line](plots/" << scenario << "_guide_line.png)\n";
  }
  return out.str();
}

}  // namespace inlane::sim
