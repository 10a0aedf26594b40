#include "sim/io/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace inlane::sim {
namespace {

double rms(double sum_squares, int n) { return n > 0 ? std::sqrt(sum_squares / static_cast<double>(n)) : 0.0; }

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

void MetricsAccumulator::Running::add(double value, double limit) {
  max_abs = std::max(max_abs, std::abs(value));
  sum_squares += value * value;
  over += std::abs(value) > limit ? 1 : 0;
}

StepRow MetricsAccumulator::add(StepRow row) {
  row.jerk = steps_ == 0 ? 0.0 : (row.a - last_a_) / step_s_;
  row.ac = row.v * row.v * row.kappa;
  row.ac_lane = row.v * row.v * row.kappa_lane;
  if (steps_ == 0) {
    first_t_ = row.t;
    max_a_ = min_a_ = row.a;
  }
  // As std::max_element / std::min_element: the first extreme, NaN never taken.
  if (max_a_ < row.a) max_a_ = row.a;
  if (row.a < min_a_) min_a_ = row.a;
  last_t_ = row.t;
  last_a_ = row.a;
  ++steps_;
  a_.add(row.a, ac_limit_mps2_);
  jerk_.add(row.jerk, ac_limit_mps2_);
  ac_.add(row.ac, ac_limit_mps2_);
  ac_lane_.add(row.ac_lane, ac_limit_mps2_);
  if (row.rung != "sumo") {
    solve_ms_.push_back(row.solve_ms);
    solve_cpu_ms_.push_back(row.solve_cpu_ms);
  }
  if (std::isfinite(row.gap)) min_gap_ = std::min(min_gap_.value_or(row.gap), row.gap);
  if (std::isfinite(row.ttc)) min_ttc_ = std::min(min_ttc_.value_or(row.ttc), row.ttc);
  ++rung_counts_[row.rung];
  return row;
}

void MetricsAccumulator::freeze() {
  if (frozen_) return;
  frozen_ = summary();
  for (std::vector<double>* times : {&solve_ms_, &solve_cpu_ms_, &solver_ms_}) std::vector<double>().swap(*times);
}

RunMetrics MetricsAccumulator::summary() const {
  if (frozen_) return *frozen_;
  RunMetrics m;
  m.steps = steps_;
  // Rows are taken at the end of each step: the first row already covers one step.
  m.travel_time_s = steps_ == 0 ? 0.0 : last_t_ - first_t_ + step_s_;
  m.distance_m = distance_m_;
  m.max_abs_a = a_.max_abs;
  m.rms_a = rms(a_.sum_squares, steps_);
  if (steps_ > 0) {
    m.max_a = max_a_;
    m.min_a = min_a_;
  }
  m.max_abs_jerk = jerk_.max_abs;
  m.rms_jerk = rms(jerk_.sum_squares, steps_);
  m.max_abs_ac = ac_.max_abs;
  m.rms_ac = rms(ac_.sum_squares, steps_);
  m.seconds_over_ac = ac_.over * step_s_;
  m.max_abs_ac_lane = ac_lane_.max_abs;
  m.rms_ac_lane = rms(ac_lane_.sum_squares, steps_);
  m.seconds_over_ac_lane = ac_lane_.over * step_s_;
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
