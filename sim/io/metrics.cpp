#include "sim/io/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace inlane::sim {
namespace {

double max_abs(const std::vector<double>& values) {
  double m = 0.0;
  for (double v : values) m = std::max(m, std::abs(v));
  return m;
}

double rms(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return std::sqrt(sum / static_cast<double>(values.size()));
}

// Time with |value| above limit, one step per row.
double seconds_over(const std::vector<double>& values, double limit, double step_s) {
  int over = 0;
  for (double value : values) over += std::abs(value) > limit ? 1 : 0;
  return over * step_s;
}

}  // namespace

double time_to_collision(double gap_m, double speed_mps, double leader_speed_mps) {
  const double closing = speed_mps - leader_speed_mps;
  if (!std::isfinite(gap_m) || closing <= 1e-9) return kNoValue;
  return std::max(gap_m, 0.0) / closing;
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(q, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(rank));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (rank - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

MetricsAccumulator::MetricsAccumulator(double ac_limit_mps2, double step_s)
    : ac_limit_mps2_(ac_limit_mps2), step_s_(step_s) {}

StepRow MetricsAccumulator::add(StepRow row) {
  row.jerk = a_.empty() ? 0.0 : (row.a - a_.back()) / step_s_;
  row.ac = row.v * row.v * row.kappa;
  row.ac_lane = row.v * row.v * row.kappa_lane;
  if (a_.empty()) first_t_ = row.t;
  last_t_ = row.t;
  a_.push_back(row.a);
  jerk_.push_back(row.jerk);
  ac_.push_back(row.ac);
  ac_lane_.push_back(row.ac_lane);
  if (row.rung != "sumo") {
    solve_ms_.push_back(row.solve_ms);
    solve_cpu_ms_.push_back(row.solve_cpu_ms);
  }
  if (std::isfinite(row.gap)) min_gap_ = std::min(min_gap_.value_or(row.gap), row.gap);
  if (std::isfinite(row.ttc)) min_ttc_ = std::min(min_ttc_.value_or(row.ttc), row.ttc);
  ++rung_counts_[row.rung];
  return row;
}

RunMetrics MetricsAccumulator::summary() const {
  RunMetrics m;
  m.steps = steps();
  // Rows are taken at the end of each step: the first row already covers one step.
  m.travel_time_s = a_.empty() ? 0.0 : last_t_ - first_t_ + step_s_;
  m.distance_m = distance_m_;
  m.max_abs_a = max_abs(a_);
  m.rms_a = rms(a_);
  if (!a_.empty()) {
    m.max_a = *std::max_element(a_.begin(), a_.end());
    m.min_a = *std::min_element(a_.begin(), a_.end());
  }
  m.max_abs_jerk = max_abs(jerk_);
  m.rms_jerk = rms(jerk_);
  m.max_abs_ac = max_abs(ac_);
  m.rms_ac = rms(ac_);
  m.seconds_over_ac = seconds_over(ac_, ac_limit_mps2_, step_s_);
  m.max_abs_ac_lane = max_abs(ac_lane_);
  m.rms_ac_lane = rms(ac_lane_);
  m.seconds_over_ac_lane = seconds_over(ac_lane_, ac_limit_mps2_, step_s_);
  m.min_gap_m = min_gap_;
  m.min_ttc_s = min_ttc_;
  m.rung_counts = rung_counts_;
  m.status_counts = status_counts_;
  m.budget_overruns = budget_overruns_;
  m.solve_ms_p50 = percentile(solve_ms_, 50.0);
  m.solve_ms_p99 = percentile(solve_ms_, 99.0);
  m.solve_ms_max = solve_ms_.empty() ? 0.0 : *std::max_element(solve_ms_.begin(), solve_ms_.end());
  m.solve_cpu_ms_p50 = percentile(solve_cpu_ms_, 50.0);
  m.solve_cpu_ms_p99 = percentile(solve_cpu_ms_, 99.0);
  m.solver_ms_p50 = percentile(solver_ms_, 50.0);
  m.solver_ms_p99 = percentile(solver_ms_, 99.0);
  return m;
}

}  // namespace inlane::sim
