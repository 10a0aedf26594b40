#pragma once
// Per-run comfort and safety metrics from the per-step rows. Both controllers go
// through this same code on the same guide line, so their numbers compare fairly.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/io/step_row.hpp"

namespace inlane::sim {

struct RunMetrics {
  int steps = 0;
  double travel_time_s = 0.0;
  double distance_m = 0.0;
  double max_abs_a = 0.0;
  double rms_a = 0.0;
  double max_a = 0.0;
  double min_a = 0.0;
  double max_abs_jerk = 0.0;
  double rms_jerk = 0.0;
  double max_abs_ac = 0.0;
  double rms_ac = 0.0;
  double seconds_over_ac = 0.0;  // time with |ac| above the limit
  // The same on the lane shapes (StepRow::ac_lane)
  double max_abs_ac_lane = 0.0;
  double rms_ac_lane = 0.0;
  double seconds_over_ac_lane = 0.0;
  std::optional<double> min_gap_m;  // none: never had a leader
  std::optional<double> min_ttc_s;  // none: never closing in on a leader
  std::map<std::string, int> rung_counts;
  std::map<std::string, int> status_counts;  // Phase II plan status per planned step
  int budget_overruns = 0;  // planned steps that solved on past the replan budget
  double solve_ms_p50 = 0.0;
  double solve_ms_p99 = 0.0;
  double solve_ms_max = 0.0;
  double solve_cpu_ms_p50 = 0.0;  // the same steps in the planning thread's CPU time
  double solve_cpu_ms_p99 = 0.0;
  double solver_ms_p50 = 0.0;  // Phase II solver calls alone
  double solver_ms_p99 = 0.0;
};

class MetricsAccumulator {
 public:
  // ac_limit_mps2: the a_c,max used for seconds_over_ac; step_s: SUMO's step length.
  MetricsAccumulator(double ac_limit_mps2, double step_s);

  // Fills row.jerk (from the previous row's a), row.ac (v^2 kappa) and row.ac_lane
  // (v^2 kappa_lane), records the row
  // and returns the completed row.
  StepRow add(StepRow row);
  void add_solver_ms(double ms) { solver_ms_.push_back(ms); }
  void add_status(const std::string& status) { ++status_counts_[status]; }
  void add_budget_overrun() { ++budget_overruns_; }
  void add_distance(double metres) { distance_m_ += metres; }

  RunMetrics summary() const;
  int steps() const { return steps_; }
  // No row follows (the vehicle is done): the summary is kept and the planning times
  // kept for its percentiles are freed, so that a long fleet run does not hold every
  // step of the vehicles that left (summary() returns the same as before).
  void freeze();

 private:
  // Running max |x|, sum of x^2 and steps over a limit of one per-row value: the same
  // figures, in the same order of operations, as from a list of every row's value.
  struct Running {
    double max_abs = 0.0;
    double sum_squares = 0.0;
    int over = 0;
    void add(double value, double limit);
  };
  double ac_limit_mps2_;
  double step_s_;
  double distance_m_ = 0.0;
  int steps_ = 0;
  double last_a_ = 0.0;
  double max_a_ = 0.0, min_a_ = 0.0;  // once steps_ > 0
  Running a_, jerk_, ac_, ac_lane_;
  std::vector<double> solve_ms_, solve_cpu_ms_, solver_ms_;  // planned steps, for percentiles
  std::optional<RunMetrics> frozen_;
  std::optional<double> min_gap_, min_ttc_;
  std::map<std::string, int> rung_counts_;
  std::map<std::string, int> status_counts_;
  int budget_overruns_ = 0;
  double first_t_ = 0.0;
  double last_t_ = 0.0;
};

// Linear-interpolation percentile (q in [0, 100]) of values; 0 for an empty list.
double percentile(std::vector<double> values, double q);

}  // namespace inlane::sim
