#include "planner/speed/speed_problem.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "planner/speed/speed_problem_centripetal.hpp"
#include "planner/speed/speed_problem_envelope.hpp"
#include "planner/speed/speed_problem_kinematics.hpp"
#include "planner/speed/speed_problem_path_time.hpp"

namespace inlane {
namespace {

bool has_finite_side(const std::vector<double>& lo, const std::vector<double>& hi, int i) {
  return (!lo.empty() && lo[i] > -kNlpInfinity) || (!hi.empty() && hi[i] < kNlpInfinity);
}

}  // namespace

SpeedProblem::SpeedProblem(SpeedProblemDefinition definition) : def_(std::move(definition)) {
  const int n = def_.num_points;
  if (n < 2 || !(def_.dt_s > 0.0)) throw std::invalid_argument("speed problem: needs num_points >= 2 and dt_s > 0");
  if (!def_.curvature) throw std::invalid_argument("speed problem: curvature function missing");
  const auto sized = [n](const std::vector<double>& v) { return v.empty() || static_cast<int>(v.size()) == n; };
  if (!sized(def_.s_min) || !sized(def_.s_max)) throw std::invalid_argument("speed problem: s_min/s_max need num_points entries");
  layout_.n = n;
  curvature_ = std::make_unique<GridCurvature>(def_.curvature, n);

  std::vector<int> free_points;
  for (int i = 1; i < n; ++i) free_points.push_back(i);
  int slack_cursor = layout_.state_count();
  const auto take_slacks = [&](int count) {
    if (!def_.soft) return -1;
    const int begin = slack_cursor;
    slack_cursor += count;
    return begin;
  };

  sets_.push_back(std::make_unique<ContinuityConstraints>(layout_, def_.dt_s));
  sets_.push_back(std::make_unique<JerkRateConstraints>(layout_, def_.dt_s, def_.limits.jerk_min_mps3, def_.limits.jerk_max_mps3));
  sets_.push_back(std::make_unique<ProgressConstraints>(layout_));
  const double ac_bound = std::max(0.0, def_.limits.ac_max_mps2 - def_.ac_margin_mps2);
  sets_.push_back(std::make_unique<CentripetalConstraints>(layout_, *curvature_, ac_bound, free_points,
                                                           take_slacks(static_cast<int>(free_points.size()))));
  if (def_.limit_envelope)
    sets_.push_back(std::make_unique<EnvelopeConstraints>("speed_limit", layout_, *def_.limit_envelope, free_points,
                                                          take_slacks(static_cast<int>(free_points.size())),
                                                          def_.v_margin_mps));
  if (def_.end_envelope)
    sets_.push_back(std::make_unique<EnvelopeConstraints>("end_envelope", layout_, *def_.end_envelope,
                                                          std::vector<int>{n - 1}, take_slacks(1)));
  if (def_.stop_line_s)
    sets_.push_back(std::make_unique<StopLineConstraint>(layout_, *def_.stop_line_s - def_.s_margin_m,
                                                         def_.stop_decel_mps2, take_slacks(1)));
  if (def_.soft) {
    std::vector<int> bounded;
    for (int i = 1; i < n; ++i)
      if (has_finite_side(def_.s_min, def_.s_max, i)) bounded.push_back(i);
    if (!bounded.empty()) {
      std::vector<double> lo(n, -kNlpInfinity), hi(n, kNlpInfinity);
      for (int i = 0; i < n; ++i) {
        if (!def_.s_min.empty() && def_.s_min[i] > -kNlpInfinity) lo[i] = def_.s_min[i] + def_.s_margin_m;
        if (!def_.s_max.empty() && def_.s_max[i] < kNlpInfinity) hi[i] = def_.s_max[i] - def_.s_margin_m;
        if (lo[i] > hi[i]) lo[i] = hi[i] = 0.5 * (lo[i] + hi[i]);
      }
      sets_.push_back(std::make_unique<PathTimeConstraints>(layout_, bounded, lo, hi,
                                                            take_slacks(static_cast<int>(bounded.size()))));
    }
  }
  num_variables_ = slack_cursor;

  const SpeedWeights& w = def_.weights;
  if (w.accel > 0.0) costs_.push_back(std::make_unique<AccelerationCost>(layout_, w.accel));
  if (w.jerk > 0.0) costs_.push_back(std::make_unique<JerkCost>(layout_, w.jerk, def_.dt_s));
  if (w.centripetal > 0.0) costs_.push_back(std::make_unique<CentripetalCost>(layout_, *curvature_, w.centripetal));
  if (w.ref_speed > 0.0) costs_.push_back(std::make_unique<ReferenceSpeedCost>(layout_, w.ref_speed, def_.v_ref_mps));
  costs_.push_back(std::make_unique<TerminalCost>(layout_, def_.terminal));
  if (slack_count() > 0) costs_.push_back(std::make_unique<SlackPenalty>(slack_begin(), slack_count(), def_.slack_weight));

  // Jacobian: the sets' blocks stacked. (Capacity reserved up front throughout: the
  // vectors' regrowth was a quarter of this constructor, which runs twice per replan.)
  jacobian_.rows.reserve(8 * num_variables_), jacobian_.cols.reserve(8 * num_variables_);
  Triplets t;
  t.rows.reserve(8 * num_variables_), t.cols.reserve(8 * num_variables_);
  for (const auto& set : sets_) {
    set_rows_.push_back(num_constraints_);
    set_jac_offsets_.push_back(jacobian_.nonzeros());
    t.rows.clear(), t.cols.clear();
    set->jacobian_structure(t);
    for (size_t k = 0; k < t.rows.size(); ++k) {
      jacobian_.rows.push_back(t.rows[k] + num_constraints_);
      jacobian_.cols.push_back(t.cols[k]);
    }
    num_constraints_ += set->rows();
  }

  // Hessian: every piece's entries merged into unique lower-triangle slots, numbered in
  // order of first occurrence (sorted, not a std::map: this runs for every plan).
  Triplets all;
  all.rows.reserve(8 * num_variables_), all.cols.reserve(8 * num_variables_);
  for (const auto& cost : costs_) {
    cost_hess_offsets_.push_back(static_cast<int>(all.rows.size()));
    cost->hessian_structure(all);
  }
  for (const auto& set : sets_) {
    set_hess_offsets_.push_back(static_cast<int>(all.rows.size()));
    set->hessian_structure(all);
  }
  // Entries bucketed by their row (a stable counting sort: O(entries), where sorting
  // all keys took a tenth of a warm replan); within a row's few entries, an entry's
  // first occurrence is the earliest with the same column.
  const int entries = static_cast<int>(all.rows.size());
  std::vector<int> bucket(num_variables_ + 1, 0);
  for (int e = 0; e < entries; ++e) ++bucket[std::max(all.rows[e], all.cols[e]) + 1];
  for (int r = 0; r < num_variables_; ++r) bucket[r + 1] += bucket[r];
  std::vector<int> by_row(entries), cursor(bucket.begin(), bucket.end() - 1);
  for (int e = 0; e < entries; ++e) by_row[cursor[std::max(all.rows[e], all.cols[e])]++] = e;
  std::vector<int> first_of(entries), slot_of_first(entries, -1);
  for (int r = 0; r < num_variables_; ++r)
    for (int q = bucket[r]; q < bucket[r + 1]; ++q) {
      const int e = by_row[q], col = std::min(all.rows[e], all.cols[e]);
      first_of[e] = e;
      for (int p = bucket[r]; p < q; ++p)
        if (std::min(all.rows[by_row[p]], all.cols[by_row[p]]) == col) {
          first_of[e] = first_of[by_row[p]];
          break;
        }
    }
  hessian_slot_.resize(entries);
  hessian_.rows.reserve(entries), hessian_.cols.reserve(entries);
  for (int e = 0; e < entries; ++e) {
    int& slot = slot_of_first[first_of[e]];
    if (slot < 0) {
      slot = hessian_.nonzeros();
      hessian_.rows.push_back(std::max(all.rows[e], all.cols[e]));
      hessian_.cols.push_back(std::min(all.rows[e], all.cols[e]));
    }
    hessian_slot_[e] = slot;
  }
  piece_hessian_entries_ = static_cast<int>(hessian_slot_.size());
  hessian_scratch_.assign(piece_hessian_entries_, 0.0);
}

void SpeedProblem::variable_bounds(double* lo, double* hi) const {
  const SpeedLayout& L = layout_;
  const SpeedLimits& lim = def_.limits;
  for (int i = 0; i < L.n; ++i) {
    lo[L.s(i)] = -kNlpInfinity;
    hi[L.s(i)] = kNlpInfinity;
    if (!def_.soft) {
      if (!def_.s_min.empty() && def_.s_min[i] > -kNlpInfinity) lo[L.s(i)] = def_.s_min[i] + def_.s_margin_m;
      if (!def_.s_max.empty() && def_.s_max[i] < kNlpInfinity) hi[L.s(i)] = def_.s_max[i] - def_.s_margin_m;
      if (lo[L.s(i)] > hi[L.s(i)]) lo[L.s(i)] = hi[L.s(i)] = 0.5 * (lo[L.s(i)] + hi[L.s(i)]);
    }
    lo[L.v(i)] = 0.0;
    hi[L.v(i)] = std::max(0.0, lim.v_max_mps - def_.v_margin_mps);
    lo[L.a(i)] = lim.a_min_mps2;
    hi[L.a(i)] = lim.a_max_mps2;
  }
  lo[L.s(0)] = hi[L.s(0)] = def_.start.s;
  lo[L.v(0)] = hi[L.v(0)] = def_.start.v;
  lo[L.a(0)] = hi[L.a(0)] = def_.start.a;
  if (def_.rest_at_end) {
    lo[L.v(L.n - 1)] = hi[L.v(L.n - 1)] = 0.0;
    lo[L.a(L.n - 1)] = hi[L.a(L.n - 1)] = 0.0;
  }
  for (int k = slack_begin(); k < num_variables_; ++k) {
    lo[k] = 0.0;
    hi[k] = kNlpInfinity;
  }
}

void SpeedProblem::constraint_bounds(double* lo, double* hi) const {
  for (size_t k = 0; k < sets_.size(); ++k) sets_[k]->bounds(lo + set_rows_[k], hi + set_rows_[k]);
}

void SpeedProblem::initial_point(double* x) const {
  const SpeedLayout& L = layout_;
  if (static_cast<int>(def_.initial_states.size()) == L.state_count()) {
    std::copy(def_.initial_states.begin(), def_.initial_states.end(), x);
  } else {
    for (int i = 0; i < L.n; ++i) {
      x[L.s(i)] = def_.start.s + def_.start.v * def_.dt_s * i;
      x[L.v(i)] = def_.start.v;
      x[L.a(i)] = 0.0;
    }
  }
  std::vector<double> lo(num_variables_), hi(num_variables_);
  variable_bounds(lo.data(), hi.data());
  for (int k = 0; k < L.state_count(); ++k) x[k] = std::clamp(x[k], lo[k], hi[k]);
  fit_slacks(x);
}

void SpeedProblem::fit_slacks(double* x) const {
  for (const auto& set : sets_)
    if (const auto* soft = dynamic_cast<const SoftenableConstraintSet*>(set.get())) soft->fit_slacks(x);
}

double SpeedProblem::objective(const double* x) const {
  double f = 0.0;
  for (const auto& cost : costs_) f += cost->value(x);
  return f;
}

double SpeedProblem::objective_without_slack(const double* x) const {
  double f = 0.0;
  for (const auto& cost : costs_)
    if (!dynamic_cast<const SlackPenalty*>(cost.get())) f += cost->value(x);
  return f;
}

double SpeedProblem::slack_sum(const double* x) const {
  double sum = 0.0;
  for (int k = slack_begin(); k < num_variables_; ++k) sum += x[k];
  return sum;
}

void SpeedProblem::objective_gradient(const double* x, double* gradient) const {
  std::fill(gradient, gradient + num_variables_, 0.0);
  for (const auto& cost : costs_) cost->add_gradient(x, gradient);
}

void SpeedProblem::constraints(const double* x, double* g) const {
  for (size_t k = 0; k < sets_.size(); ++k) sets_[k]->values(x, g + set_rows_[k]);
}

void SpeedProblem::jacobian_values(const double* x, double* values) const {
  for (size_t k = 0; k < sets_.size(); ++k) sets_[k]->jacobian_values(x, values + set_jac_offsets_[k]);
}

void SpeedProblem::hessian_values(const double* x, double sigma, const double* lambda, double* values) const {
  double* scratch = hessian_scratch_.data();
  for (size_t k = 0; k < costs_.size(); ++k) costs_[k]->hessian_values(x, sigma, scratch + cost_hess_offsets_[k]);
  for (size_t k = 0; k < sets_.size(); ++k)
    sets_[k]->hessian_values(x, lambda + set_rows_[k], scratch + set_hess_offsets_[k]);
  std::fill(values, values + hessian_.nonzeros(), 0.0);
  for (int e = 0; e < piece_hessian_entries_; ++e) values[hessian_slot_[e]] += scratch[e];
}

std::vector<TrajectoryPoint> SpeedProblem::trajectory(const double* x) const {
  const SpeedLayout& L = layout_;
  std::vector<TrajectoryPoint> out(L.n);
  for (int i = 0; i < L.n; ++i) {
    out[i].t = i * def_.dt_s;
    out[i].s = x[L.s(i)];
    out[i].v = x[L.v(i)];
    out[i].a = x[L.a(i)];
    out[i].jerk = i + 1 < L.n ? (x[L.a(i + 1)] - x[L.a(i)]) / def_.dt_s : 0.0;
  }
  return out;
}

}  // namespace inlane
