#include "sim/io/summary_json.hpp"

#include <cmath>

#include "planner/solvers/fault_injection.hpp"
#include "sim/io/atomic_file.hpp"

namespace inlane::sim {
namespace {

// JSON has no NaN or infinity: absent or non-finite values become null.
nlohmann::json number_or_null(const std::optional<double>& value) {
  if (!value || !std::isfinite(*value)) return nullptr;
  return *value;
}

nlohmann::json finite(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr); }

}  // namespace

nlohmann::json to_json(const RunSummary& s) {
  const RunMetrics& m = s.metrics;
  nlohmann::json j;
  j["complete"] = s.complete;
  j["reason"] = s.reason;
  j["controller"] = s.controller;
  j["preset"] = s.preset;
  j["config"] = s.config;
  j["command"] = s.command;
  j["ego"] = s.ego_id;
  j["horizon_s"] = finite(s.horizon_s);
  j["ac_limit_mps2"] = finite(s.ac_limit_mps2);
  j["step_s"] = finite(s.step_s);
  j["limits"] = {{"v_max", finite(s.limits.v_max_mps)},     {"a_min", finite(s.limits.a_min_mps2)},
                 {"a_max", finite(s.limits.a_max_mps2)},    {"jerk_min", finite(s.limits.jerk_min_mps3)},
                 {"jerk_max", finite(s.limits.jerk_max_mps3)}, {"ac_max", finite(s.limits.ac_max_mps2)}};
  j["travel_time_s"] = finite(m.travel_time_s);
  j["distance_m"] = finite(m.distance_m);
  j["max_abs_a"] = finite(m.max_abs_a);
  j["rms_a"] = finite(m.rms_a);
  j["max_a"] = finite(m.max_a);
  j["min_a"] = finite(m.min_a);
  j["max_abs_jerk"] = finite(m.max_abs_jerk);
  j["rms_jerk"] = finite(m.rms_jerk);
  j["max_abs_ac"] = finite(m.max_abs_ac);
  j["rms_ac"] = finite(m.rms_ac);
  j["seconds_over_ac"] = finite(m.seconds_over_ac);
  j["max_abs_ac_lane"] = finite(m.max_abs_ac_lane);
  j["rms_ac_lane"] = finite(m.rms_ac_lane);
  j["seconds_over_ac_lane"] = finite(m.seconds_over_ac_lane);
  j["min_gap_m"] = number_or_null(m.min_gap_m);
  j["min_ttc_s"] = number_or_null(m.min_ttc_s);
  j["collisions"] = s.collisions;
  j["rung_counts"] = m.rung_counts;
  j["status_counts"] = m.status_counts;
  j["budget_overruns"] = m.budget_overruns;
  j["solve_ms_p50"] = finite(m.solve_ms_p50);
  j["solve_ms_p99"] = finite(m.solve_ms_p99);
  j["solve_ms_max"] = finite(m.solve_ms_max);
  j["solve_cpu_ms_p50"] = finite(m.solve_cpu_ms_p50);
  j["solve_cpu_ms_p99"] = finite(m.solve_cpu_ms_p99);
  j["solver_ms_p50"] = finite(m.solver_ms_p50);
  j["solver_ms_p99"] = finite(m.solver_ms_p99);
  j["steps"] = m.steps;
  j["wall_s"] = finite(s.wall_s);
  j["sim_time_s"] = finite(s.sim_time_s);
  j["realtime_factor"] = finite(s.realtime_factor);
  j["sumo_clipped_steps"] = s.sumo_clipped_steps;
  j["guide_line_builds"] = s.guide_line_builds;
  j["guide_line_deferred"] = s.guide_line_deferred;
  j["lane_changes_held_s"] = finite(s.lane_changes_held_s);
  j["guide_line_ms_max"] = finite(s.guide_line_ms_max);
  j["guide_line_failures"] = s.guide_line_failures;
  if (s.guide_line_failures > 0) j["guide_line_error"] = s.guide_line_error;
  // Test-only faults (INLANE_FAULT): what was injected, so that the run says so itself.
  if (fault::enabled()) j["injected_faults"] = fault::log();
  j["stalled_s"] = finite(s.stalled_s);
  j["stalls"] = s.stalls;
  j["neighbours_per_step"] = finite(s.neighbours_per_step);
  j["neighbours_dropped_per_step"] = finite(s.neighbours_dropped_per_step);
  j["predictions"] = s.predictions;
  j["shared_plan_predictions"] = s.shared_plan_predictions;
  j["inserted_over_limit_s"] = finite(s.inserted_over_limit_s);
  j["max_abs_ac_settled"] = finite(s.max_abs_ac_settled);
  j["max_abs_ac_lane_settled"] = finite(s.max_abs_ac_lane_settled);
  return j;
}

void write_summary_json(const std::string& path, const RunSummary& summary) {
  write_file_atomically(path, to_json(summary).dump(2) + "\n");
}

}  // namespace inlane::sim
