#include "planner/speed/speed_condensed_problem.hpp"

#include <algorithm>

namespace inlane {

SpeedCondensedProblem::SpeedCondensedProblem(const SpeedProblem& full) : full_(full) {
  const SpeedLayout& L = full_.layout();
  const int n = L.n;
  const double dt = full_.definition().dt_s;
  const int states = L.state_count();
  jerks_ = n - 1;
  num_u_ = jerks_ + full_.slack_count();

  // c: the start state carried forward at zero jerk; T: each jerk's unit response.
  c_.assign(states, 0.0);
  MotionState x = full_.definition().start;
  for (int i = 0; i < n; ++i) {
    c_[L.s(i)] = x.s;
    c_[L.v(i)] = x.v;
    c_[L.a(i)] = x.a;
    x = step_constant_jerk(x, 0.0, dt);
  }
  t_.assign(static_cast<size_t>(states) * jerks_, 0.0);
  for (int k = 0; k < jerks_; ++k) {
    MotionState d{0.0, 0.0, 0.0};
    for (int i = k + 1; i < n; ++i) {
      d = step_constant_jerk(d, i == k + 1 ? 1.0 : 0.0, dt);
      t_[static_cast<size_t>(L.s(i)) * jerks_ + k] = d.s;
      t_[static_cast<size_t>(L.v(i)) * jerks_ + k] = d.v;
      t_[static_cast<size_t>(L.a(i)) * jerks_ + k] = d.a;
    }
  }

  // Rows: the full problem's rows except continuity (identically true) and jerk (now
  // variable bounds), then the finite bounds of the free states.
  std::vector<double> g_lo(full_.num_constraints()), g_hi(full_.num_constraints());
  full_.constraint_bounds(g_lo.data(), g_hi.data());
  const auto& sets = full_.constraint_sets();
  const auto& offsets = full_.set_row_offsets();
  for (size_t k = 0; k < sets.size(); ++k) {
    if (sets[k]->role() != SpeedConstraintSet::Role::General) continue;
    for (int r = 0; r < sets[k]->rows(); ++r) {
      const int fr = offsets[k] + r;
      rows_.push_back({fr, -1, g_lo[fr], g_hi[fr]});
    }
  }
  std::vector<double> x_lo(full_.num_variables()), x_hi(full_.num_variables());
  full_.variable_bounds(x_lo.data(), x_hi.data());
  for (int i = 1; i < n; ++i)
    for (int q : {L.s(i), L.v(i), L.a(i)})
      if (x_lo[q] > -kNlpInfinity || x_hi[q] < kNlpInfinity) rows_.push_back({-1, q, x_lo[q], x_hi[q]});

  // Which states each full row touches -> which jerks (all before its latest point).
  const auto& fj = full_.jacobian_pattern();
  std::vector<int> latest_point(full_.num_constraints(), -1);
  std::vector<std::vector<int>> slack_cols(full_.num_constraints());
  for (int e = 0; e < fj.nonzeros(); ++e) {
    const int col = fj.cols[e];
    if (col < states) latest_point[fj.rows[e]] = std::max(latest_point[fj.rows[e]], col % n);
    else slack_cols[fj.rows[e]].push_back(col);
  }
  for (size_t r = 0; r < rows_.size(); ++r) {
    row_jac_begin_.push_back(jacobian_.nonzeros());
    const int point = rows_[r].full_row >= 0 ? latest_point[rows_[r].full_row] : rows_[r].state % n;
    for (int k = 0; k < point; ++k) {
      jacobian_.rows.push_back(static_cast<int>(r));
      jacobian_.cols.push_back(k);
    }
    if (rows_[r].full_row >= 0)
      for (int col : slack_cols[rows_[r].full_row]) {
        jacobian_.rows.push_back(static_cast<int>(r));
        jacobian_.cols.push_back(jerks_ + col - states);
      }
  }
  row_jac_begin_.push_back(jacobian_.nonzeros());
  // Dense lower triangle over the jerks (slacks enter linearly).
  for (int r = 0; r < jerks_; ++r)
    for (int c = 0; c <= r; ++c) {
      hessian_.rows.push_back(r);
      hessian_.cols.push_back(c);
    }

  x_.assign(full_.num_variables(), 0.0);
  grad_.assign(full_.num_variables(), 0.0);
  full_g_.assign(full_.num_constraints(), 0.0);
  full_jac_.assign(fj.nonzeros(), 0.0);
  full_lambda_.assign(full_.num_constraints(), 0.0);
  full_hess_.assign(full_.hessian_pattern().nonzeros(), 0.0);
}

void SpeedCondensedProblem::expand(const double* u, std::vector<double>& x) const {
  const int states = full_.layout().state_count();
  for (int q = 0; q < states; ++q) {
    double value = c_[q];
    const double* row = &t_[static_cast<size_t>(q) * jerks_];
    for (int k = 0; k < jerks_; ++k) value += row[k] * u[k];
    x[q] = value;
  }
  for (int k = 0; k < full_.slack_count(); ++k) x[states + k] = u[jerks_ + k];
}

std::vector<double> SpeedCondensedProblem::full_point(const double* u) const {
  std::vector<double> x(full_.num_variables());
  expand(u, x);
  return x;
}

std::vector<double> SpeedCondensedProblem::condensed_point(const std::vector<double>& x) const {
  const SpeedLayout& L = full_.layout();
  const double dt = full_.definition().dt_s;
  const SpeedLimits& lim = full_.definition().limits;
  std::vector<double> u(num_u_);
  for (int k = 0; k < jerks_; ++k)
    u[k] = std::clamp((x[L.a(k + 1)] - x[L.a(k)]) / dt, lim.jerk_min_mps3, lim.jerk_max_mps3);
  for (int k = 0; k < full_.slack_count(); ++k) u[jerks_ + k] = x[L.state_count() + k];
  return u;
}

void SpeedCondensedProblem::variable_bounds(double* lo, double* hi) const {
  const SpeedLimits& lim = full_.definition().limits;
  for (int k = 0; k < jerks_; ++k) {
    lo[k] = lim.jerk_min_mps3;
    hi[k] = lim.jerk_max_mps3;
  }
  for (int k = jerks_; k < num_u_; ++k) {
    lo[k] = 0.0;
    hi[k] = kNlpInfinity;
  }
}

void SpeedCondensedProblem::constraint_bounds(double* lo, double* hi) const {
  for (size_t r = 0; r < rows_.size(); ++r) {
    lo[r] = rows_[r].lower;
    hi[r] = rows_[r].upper;
  }
}

void SpeedCondensedProblem::initial_point(double* u) const {
  std::vector<double> x(full_.num_variables());
  full_.initial_point(x.data());
  std::vector<double> guess = condensed_point(x);
  // Slacks that fit the states the jerks actually produce.
  expand(guess.data(), x);
  full_.fit_slacks(x.data());
  for (int k = 0; k < full_.slack_count(); ++k) guess[jerks_ + k] = x[full_.layout().state_count() + k];
  std::copy(guess.begin(), guess.end(), u);
}

double SpeedCondensedProblem::objective(const double* u) const {
  expand(u, x_);
  return full_.objective(x_.data());
}

void SpeedCondensedProblem::objective_gradient(const double* u, double* gradient) const {
  expand(u, x_);
  full_.objective_gradient(x_.data(), grad_.data());
  const int states = full_.layout().state_count();
  std::fill(gradient, gradient + jerks_, 0.0);
  for (int q = 0; q < states; ++q) {
    if (grad_[q] == 0.0) continue;
    const double* row = &t_[static_cast<size_t>(q) * jerks_];
    for (int k = 0; k < jerks_; ++k) gradient[k] += grad_[q] * row[k];
  }
  for (int k = 0; k < full_.slack_count(); ++k) gradient[jerks_ + k] = grad_[states + k];
}

void SpeedCondensedProblem::constraints(const double* u, double* g) const {
  expand(u, x_);
  if (full_.num_constraints() > 0) full_.constraints(x_.data(), full_g_.data());
  for (size_t r = 0; r < rows_.size(); ++r) g[r] = rows_[r].full_row >= 0 ? full_g_[rows_[r].full_row] : x_[rows_[r].state];
}

void SpeedCondensedProblem::jacobian_values(const double* u, double* values) const {
  expand(u, x_);
  full_.jacobian_values(x_.data(), full_jac_.data());
  const auto& fj = full_.jacobian_pattern();
  const int states = full_.layout().state_count();
  // Row-wise: condensed row of each full row (-1 when eliminated).
  std::vector<int> condensed_row(full_.num_constraints(), -1);
  for (size_t r = 0; r < rows_.size(); ++r)
    if (rows_[r].full_row >= 0) condensed_row[rows_[r].full_row] = static_cast<int>(r);
  std::fill(values, values + jacobian_.nonzeros(), 0.0);
  std::vector<int> slack_at(rows_.size(), 0);
  for (int e = 0; e < fj.nonzeros(); ++e) {
    const int r = condensed_row[fj.rows[e]];
    if (r < 0) continue;
    const int begin = row_jac_begin_[r];
    const int col = fj.cols[e];
    if (col < states) {
      const double* trow = &t_[static_cast<size_t>(col) * jerks_];
      const int point = col % full_.layout().n;
      for (int k = 0; k < point; ++k) values[begin + k] += full_jac_[e] * trow[k];
    } else {
      // Slack entries follow the jerk entries in the row's block.
      int at = begin;
      while (at < row_jac_begin_[r + 1] && jacobian_.cols[at] != jerks_ + col - states) ++at;
      values[at] += full_jac_[e];
    }
  }
  for (size_t r = 0; r < rows_.size(); ++r) {
    if (rows_[r].state < 0) continue;
    const double* trow = &t_[static_cast<size_t>(rows_[r].state) * jerks_];
    const int begin = row_jac_begin_[r];
    for (int at = begin; at < row_jac_begin_[r + 1]; ++at) values[at] = trow[jacobian_.cols[at]];
  }
}

// T^T (sigma Hess f + sum lambda Hess g) T over the jerks; bound rows are linear.
void SpeedCondensedProblem::hessian_values(const double* u, double sigma, const double* lambda,
                                           double* values) const {
  expand(u, x_);
  std::fill(full_lambda_.begin(), full_lambda_.end(), 0.0);
  for (size_t r = 0; r < rows_.size(); ++r)
    if (rows_[r].full_row >= 0) full_lambda_[rows_[r].full_row] = lambda[r];
  full_.hessian_values(x_.data(), sigma, full_lambda_.data(), full_hess_.data());
  const auto& hp = full_.hessian_pattern();
  const int states = full_.layout().state_count();
  std::vector<double> dense(static_cast<size_t>(jerks_) * jerks_, 0.0);
  for (int e = 0; e < hp.nonzeros(); ++e) {
    const int p = hp.rows[e], q = hp.cols[e];
    if (p >= states || q >= states || full_hess_[e] == 0.0) continue;
    const double h = full_hess_[e];
    const double* tp = &t_[static_cast<size_t>(p) * jerks_];
    const double* tq = &t_[static_cast<size_t>(q) * jerks_];
    for (int r = 0; r < jerks_; ++r) {
      if (tp[r] == 0.0 && tq[r] == 0.0) continue;
      for (int c = 0; c <= r; ++c) {
        double add = h * tp[r] * tq[c];
        if (p != q) add += h * tq[r] * tp[c];  // the symmetric partner of an off-diagonal entry
        dense[static_cast<size_t>(r) * jerks_ + c] += add;
      }
    }
  }
  int at = 0;
  for (int r = 0; r < jerks_; ++r)
    for (int c = 0; c <= r; ++c) values[at++] = dense[static_cast<size_t>(r) * jerks_ + c];
}

}  // namespace inlane
