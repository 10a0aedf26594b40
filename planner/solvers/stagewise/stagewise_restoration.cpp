#include "planner/solvers/stagewise/stagewise_restoration.hpp"

#include <algorithm>
#include <cmath>

namespace inlane {
namespace {

// The restoration problem's objective is scaled as any (stagewise_iterate.cpp: largest
// gradient entry at most 100), and its gradient at the start is rho on every p and n.
constexpr double kScaledRho = std::min(RestorationNlp::kRho, 100.0);
// The start is the point where the line search failed, strictly inside its bounds;
// pushing it further would move the rows p and n were fitted to.
constexpr double kBoundPush = 1e-12;

}  // namespace

RestorationNlp::RestorationNlp(const StagewiseWork& outer)
    : base_(outer.nlp), n_(outer.n), m_(outer.m) {
  for (int r = 0; r < m_; ++r)
    if (outer.is_eq[r] || outer.ineq_of[r] >= 0) pair_row_.push_back(r);
  const SparsityPattern& bj = base_->jacobian_pattern();
  const SparsityPattern& bh = base_->hessian_pattern();
  base_jac_ = bj.nonzeros(), base_hes_ = bh.nonzeros();
  jac_ = bj;
  for (int k = 0; k < pair_count(); ++k) {
    jac_.rows.push_back(pair_row_[k]), jac_.cols.push_back(n_ + 2 * k);
    jac_.rows.push_back(pair_row_[k]), jac_.cols.push_back(n_ + 2 * k + 1);
  }
  hes_ = bh;
  for (int j = 0; j < n_; ++j) hes_.rows.push_back(j), hes_.cols.push_back(j);
  x_ref_.assign(n_, 0.0), weight_.assign(n_, 0.0);
  p0_.assign(pair_count(), 0.0), n0_.assign(pair_count(), 0.0);
}

void RestorationNlp::set_reference(const double* x_ref, double zeta, const std::vector<double>& p,
                                   const std::vector<double>& n) {
  for (int j = 0; j < n_; ++j) {
    x_ref_[j] = x_ref[j];
    const double d = std::min(1.0, 1.0 / std::abs(x_ref[j]));
    weight_[j] = zeta * d * d;
  }
  p0_ = p, n0_ = n;
}

std::vector<int> RestorationNlp::variable_stages(const std::vector<int>& outer_stage) const {
  std::vector<int> stage(outer_stage);
  std::vector<int> row_stage(m_, 0);
  const SparsityPattern& bj = base_->jacobian_pattern();
  for (int k = 0; k < bj.nonzeros(); ++k)
    row_stage[bj.rows[k]] = std::max(row_stage[bj.rows[k]], outer_stage[bj.cols[k]]);
  for (int k = 0; k < pair_count(); ++k) stage.push_back(row_stage[pair_row_[k]]), stage.push_back(row_stage[pair_row_[k]]);
  return stage;
}

void RestorationNlp::variable_bounds(double* lower, double* upper) const {
  base_->variable_bounds(lower, upper);
  for (int j = n_; j < num_variables(); ++j) lower[j] = 0.0, upper[j] = kNlpInfinity;
}

void RestorationNlp::initial_point(double* x) const {
  std::copy(x_ref_.begin(), x_ref_.end(), x);
  for (int k = 0; k < pair_count(); ++k) x[n_ + 2 * k] = p0_[k], x[n_ + 2 * k + 1] = n0_[k];
}

double RestorationNlp::objective(const double* x) const {
  double penalty = 0.0, proximity = 0.0;
  for (int j = n_; j < num_variables(); ++j) penalty += x[j];
  for (int j = 0; j < n_; ++j) proximity += weight_[j] * (x[j] - x_ref_[j]) * (x[j] - x_ref_[j]);
  return kRho * penalty + 0.5 * proximity;
}

void RestorationNlp::objective_gradient(const double* x, double* gradient) const {
  for (int j = 0; j < n_; ++j) gradient[j] = weight_[j] * (x[j] - x_ref_[j]);
  for (int j = n_; j < num_variables(); ++j) gradient[j] = kRho;
}

void RestorationNlp::constraints(const double* x, double* g) const {
  base_->constraints(x, g);
  for (int k = 0; k < pair_count(); ++k) g[pair_row_[k]] += x[n_ + 2 * k + 1] - x[n_ + 2 * k];
}

void RestorationNlp::jacobian_values(const double* x, double* values) const {
  base_->jacobian_values(x, values);
  for (int k = 0; k < pair_count(); ++k) values[base_jac_ + 2 * k] = -1.0, values[base_jac_ + 2 * k + 1] = 1.0;
}

void RestorationNlp::hessian_values(const double* x, double sigma, const double* lambda, double* values) const {
  base_->hessian_values(x, 0.0, lambda, values);
  for (int j = 0; j < n_; ++j) values[base_hes_ + j] = sigma * weight_[j];
}

namespace {

StagewiseSettings restoration_settings(const StagewiseWork& outer) {
  StagewiseSettings s;
  s.tolerance = outer.set.tolerance;
  s.adaptive_mu = false, s.filter = true;
  s.bound_push = kBoundPush;
  s.restoration = false;
  s.acceptable_iterations = 0;  // it ends at the outer filter's test, or converged
  s.max_half_bandwidth = 4 * outer.set.max_half_bandwidth;
  return s;
}

}  // namespace

StagewiseRestoration::StagewiseRestoration(const StagewiseWork& outer)
    : nlp(outer), work(nlp, nlp.variable_stages(outer.stage), restoration_settings(outer)) {
  start.x.assign(nlp.num_variables(), 0.0);
  start.lambda.assign(nlp.num_constraints(), 0.0);
  start.z_lower.assign(nlp.num_variables(), 0.0);
  start.z_upper.assign(nlp.num_variables(), 0.0);
  p.assign(nlp.pair_count(), 0.0), n.assign(nlp.pair_count(), 0.0);
}

namespace {

// p and n of each row at the start (Ipopt's closed form): the central point of
// min rho (p + n) - mu (log p + log n) with p - n = c, c the row's residual.
void fit_pairs(const StagewiseWork& w, StagewiseRestoration& R, double mu) {
  const std::vector<int>& rows = R.nlp.pair_row();
  for (size_t k = 0; k < rows.size(); ++k) {
    const int r = rows[k];
    const double c = w.ineq_of[r] >= 0 ? w.g[r] - w.it.s[w.ineq_of[r]] : w.g[r] - w.gl[r];
    const double a = (mu - kScaledRho * c) / (2.0 * kScaledRho);
    R.n[k] = a + std::sqrt(a * a + mu * c / (2.0 * kScaledRho));
    R.p[k] = c + R.n[k];
  }
}

// The outer problem's test of a restoration iterate: its rows' violation reduced
// enough, and (theta, barrier) acceptable to the outer filter (which holds the point
// where the phase began).
bool acceptable_to_outer(StagewiseWork& w, const StagewiseWork& inner, double theta_start, double reduction) {
  std::copy(inner.it.x.begin(), inner.it.x.begin() + w.n, w.xt.begin());
  std::copy(inner.it.s.begin(), inner.it.s.end(), w.st.begin());
  w.nlp->constraints(w.xt.data(), w.gt.data());
  const double theta = w.infeasibility(w.gt.data(), w.st.data());
  if (!(theta <= reduction * theta_start)) return false;
  const double phi = w.barrier(w.xt.data(), w.st.data());
  if (!std::isfinite(phi)) return false;
  for (const auto& [theta_j, phi_j] : w.filter)
    if (theta >= theta_j && phi >= phi_j) return false;
  return true;
}

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

bool restore(StagewiseWork& w, int& iterations, std::chrono::steady_clock::time_point t0, double reduction) {
  if (!w.resto) w.resto = std::make_unique<StagewiseRestoration>(w);
  StagewiseRestoration& R = *w.resto;
  R.nlp.set_base(w.nlp);
  StagewiseWork& inner = R.work;
  inner.nlp = &R.nlp;
  inner.read_bounds();  // the base's bounds may have changed (StagewiseSolver::reuse)
  w.nlp->constraints(w.it.x.data(), w.g.data());
  const double theta_start = w.infeasibility(w.g.data(), w.it.s.data());
  const double phi_start = w.barrier(w.it.x.data(), w.it.s.data());
  // The point where the phase begins enters the filter (Ipopt's), so that it is not
  // come back to.
  if (w.filter.size() == w.filter.capacity()) w.filter.erase(w.filter.begin());
  w.filter.emplace_back(theta_start, phi_start);
  double worst = 0.0;
  for (int r = 0; r < w.m; ++r)
    if (w.is_eq[r]) worst = std::max(worst, std::abs(w.g[r] - w.gl[r]));
  for (int i = 0; i < w.ni; ++i) worst = std::max(worst, std::abs(w.g[w.ineq_row[i]] - w.it.s[i]));
  const double mu = std::max(w.mu, worst);  // Ipopt's restoration barrier
  fit_pairs(w, R, mu);
  R.nlp.set_reference(w.it.x.data(), std::sqrt(w.mu), R.p, R.n);
  R.nlp.initial_point(R.start.x.data());
  inner.set.mu_init = mu;
  inner.set.max_iterations = w.set.max_iterations - iterations;
  inner.set.max_wall_ms = w.set.max_wall_ms > 0.0 ? w.set.max_wall_ms - elapsed_ms(t0) : 0.0;
  if (inner.set.max_iterations <= 0 || inner.set.max_wall_ms < 0.0) return false;
  inner.set.on_iteration = nullptr;
  if (w.set.on_iteration)
    inner.set.on_iteration = [&w](const StagewiseIteration& it) {
      StagewiseIteration marked = it;
      marked.restoration = true;
      w.set.on_iteration(marked);
    };
  inner.finished_early = [&w, theta_start, reduction](const StagewiseWork& at) {
    return acceptable_to_outer(w, at, theta_start, reduction);
  };
  const SolveResult r = solve_work(inner, &R.start);
  iterations += r.iterations;
  // A converged restoration problem is a success when the rows' violation fell (the
  // filter may still refuse the point: the outer line search decides from there).
  if (!r.success) return false;
  std::copy(inner.it.x.begin(), inner.it.x.begin() + w.n, w.it.x.begin());
  std::copy(inner.it.s.begin(), inner.it.s.end(), w.it.s.begin());
  w.nlp->constraints(w.it.x.data(), w.g.data());
  if (!(w.infeasibility(w.g.data(), w.it.s.data()) <= reduction * theta_start)) return false;
  // Bound multipliers on the central path of the outer barrier, row multipliers by
  // least squares (as a cold start).
  for (int j = 0; j < w.n; ++j) {
    w.it.zl[j] = w.has_xl[j] ? w.mu / (w.it.x[j] - w.xl[j]) : 0.0;
    w.it.zu[j] = w.has_xu[j] ? w.mu / (w.xu[j] - w.it.x[j]) : 0.0;
  }
  for (int i = 0; i < w.ni; ++i) {
    w.it.vl[i] = w.has_sl[i] ? w.mu / (w.it.s[i] - w.sl[i]) : 0.0;
    w.it.vu[i] = w.has_su[i] ? w.mu / (w.su[i] - w.it.s[i]) : 0.0;
  }
  w.evaluate();
  w.least_squares_multipliers();
  w.watchdog.active = false;
  w.watchdog.shortened = w.watchdog.trials = 0;
  return true;
}

}  // namespace inlane
