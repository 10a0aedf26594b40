// The stagewise interior-point solver's point-wise pieces: start, errors, merit
// function, step lengths and the barrier parameter.
#include <algorithm>
#include <cmath>

#include "planner/solvers/stagewise/stagewise_work.hpp"

namespace inlane {
namespace {

constexpr double kBoundPushFraction = 1e-2;  // Ipopt's bound_frac
constexpr double kScaleMax = 100.0;          // Ipopt's s_max for the error scaling
constexpr double kKappaSigma = 1e10;         // bound multipliers kept within this of mu / slack

// A point pushed inside [lo, hi] (Ipopt's bound_push / bound_frac).
double pushed(double v, bool has_lo, double lo, bool has_hi, double hi, double push) {
  const double width = has_lo && has_hi ? hi - lo : kNlpInfinity;
  if (has_lo) v = std::max(v, lo + std::min(push * std::max(1.0, std::abs(lo)), kBoundPushFraction * width));
  if (has_hi) v = std::min(v, hi - std::min(push * std::max(1.0, std::abs(hi)), kBoundPushFraction * width));
  return v;
}

double clamp_multiplier(double z, double mu, double slack) {
  return std::clamp(z, mu / (kKappaSigma * slack), kKappaSigma * mu / slack);
}

}  // namespace

void PrimalDual::resize(int n, int ni, int m) {
  for (auto* v : {&x, &zl, &zu}) v->assign(n, 0.0);
  for (auto* v : {&s, &vl, &vu}) v->assign(ni, 0.0);
  y.assign(m, 0.0);
}

// x (fixed variables at their value) and the slacks pushed inside their bounds; g at x.
void StagewiseWork::push_inside(double push) {
  for (int j = 0; j < n; ++j)
    it.x[j] = fixed[j] ? xl[j] : pushed(it.x[j], has_xl[j], xl[j], has_xu[j], xu[j], push);
  nlp->constraints(it.x.data(), g.data());
  for (int i = 0; i < ni; ++i) it.s[i] = pushed(g[ineq_row[i]], has_sl[i], sl[i], has_su[i], su[i], push);
}

void StagewiseWork::initialise(const SolveResult* warm, bool cold_barrier) {
  const bool warm_x = warm && static_cast<int>(warm->x.size()) == n;
  bool warm_duals = warm_x && static_cast<int>(warm->lambda.size()) == m &&
                          static_cast<int>(warm->z_lower.size()) == n && static_cast<int>(warm->z_upper.size()) == n;
  if (warm_x) std::copy(warm->x.begin(), warm->x.end(), it.x.begin());
  else nlp->initial_point(it.x.data());
  nlp->objective_gradient(it.x.data(), grad.data());
  double grad_max = 0.0;
  for (int j = 0; j < n; ++j)
    if (!fixed[j]) grad_max = std::max(grad_max, std::abs(grad[j]));
  obj_scale = grad_max > kScaleMax ? kScaleMax / grad_max : 1.0;
  mu = mu_cap = set.mu_init;
  push_inside(set.bound_push);
  // A warm start restarted with the cold barrier, push and multipliers from its x
  // (stagewise_solver.cpp: one that has not converged in kWarmRestartIteration).
  if (warm_x && cold_barrier) {
    const StagewiseSettings cold;
    mu = mu_cap = std::max(set.mu_init, cold.mu_init);
    push_inside(std::max(set.bound_push, cold.bound_push));
    warm_duals = false;
  }
  // Multipliers live in the scaled problem.
  for (int r = 0; r < m; ++r) it.y[r] = warm_duals ? obj_scale * warm->lambda[r] : 0.0;
  // Bound multipliers: the warm ones (at least mu / slack, on the central path), else 1.
  for (int j = 0; j < n; ++j) {
    it.zl[j] = has_xl[j] ? (warm_duals ? std::max(obj_scale * warm->z_lower[j], mu / (it.x[j] - xl[j])) : 1.0) : 0.0;
    it.zu[j] = has_xu[j] ? (warm_duals ? std::max(obj_scale * warm->z_upper[j], mu / (xu[j] - it.x[j])) : 1.0) : 0.0;
  }
  for (int i = 0; i < ni; ++i) {
    const double y = it.y[ineq_row[i]];  // y = vu - vl at a stationary point
    it.vl[i] = has_sl[i] ? (warm_duals ? std::max(-y, mu / (it.s[i] - sl[i])) : 1.0) : 0.0;
    it.vu[i] = has_su[i] ? (warm_duals ? std::max(y, mu / (su[i] - it.s[i])) : 1.0) : 0.0;
  }
  if (!warm_duals) {
    evaluate();
    least_squares_multipliers();
  }
  nu = 1.0;
  delta_w_last = 0.0;
  filter.clear();
  watchdog.active = false;
  watchdog.shortened = watchdog.trials = 0;
  nlp->constraints(it.x.data(), g.data());
  const double theta0 = infeasibility(g.data(), it.s.data());
  theta_max = 1e4 * std::max(1.0, theta0);
  theta_min = 1e-4 * std::max(1.0, theta0);
  monotone = !set.adaptive_mu;
  filter_mode = set.filter;
  l1_shortened = 0;
}

// Ipopt's scaled optimality error at the barrier parameter `barrier` (0: the NLP's).
double StagewiseWork::kkt_error(double barrier) {
  const SparsityPattern& jp = nlp->jacobian_pattern();
  double dual = 0.0, primal = 0.0, compl_err = 0.0, sum_y = 0.0, sum_z = 0.0;
  int count_z = 0;
  std::vector<double>& gl_x = grad_lagrangian;  // grad f + J^T y
  std::copy(grad.begin(), grad.end(), gl_x.begin());
  for (int k = 0; k < jp.nonzeros(); ++k) gl_x[jp.cols[k]] += jac[k] * it.y[jp.rows[k]];
  for (int j = 0; j < n; ++j) {
    if (fixed[j]) continue;
    dual = std::max(dual, std::abs(gl_x[j] - it.zl[j] + it.zu[j]));
    if (has_xl[j]) compl_err = std::max(compl_err, std::abs((it.x[j] - xl[j]) * it.zl[j] - barrier)), ++count_z;
    if (has_xu[j]) compl_err = std::max(compl_err, std::abs((xu[j] - it.x[j]) * it.zu[j] - barrier)), ++count_z;
    sum_z += it.zl[j] + it.zu[j];
  }
  for (int i = 0; i < ni; ++i) {
    dual = std::max(dual, std::abs(-it.y[ineq_row[i]] - it.vl[i] + it.vu[i]));
    if (has_sl[i]) compl_err = std::max(compl_err, std::abs((it.s[i] - sl[i]) * it.vl[i] - barrier)), ++count_z;
    if (has_su[i]) compl_err = std::max(compl_err, std::abs((su[i] - it.s[i]) * it.vu[i] - barrier)), ++count_z;
    sum_z += it.vl[i] + it.vu[i];
    primal = std::max(primal, std::abs(g[ineq_row[i]] - it.s[i]));
  }
  for (int r = 0; r < m; ++r) {
    sum_y += std::abs(it.y[r]);
    if (is_eq[r]) primal = std::max(primal, std::abs(g[r] - gl[r]));
  }
  const double total = static_cast<double>(m + count_z);
  const double s_d = std::max(kScaleMax, (sum_y + sum_z) / std::max(1.0, total)) / kScaleMax;
  const double s_c = std::max(kScaleMax, sum_z / std::max(1, count_z)) / kScaleMax;
  return std::max({dual / s_d, primal, compl_err / s_c});
}

// The barrier function f - mu sum log(slacks) (scaled f); at the iterate from the
// objective evaluate() computed (the line searches need it once per iteration).
double StagewiseWork::barrier(const double* x, const double* s) const {
  return obj_scale * nlp->objective(x) - mu * log_slacks(x, s);
}

double StagewiseWork::barrier_at_iterate() const { return f - mu * log_slacks(it.x.data(), it.s.data()); }

namespace {

// sum log(t) over the terms given to add(), as the log of their running product: one
// log per ~10 terms instead of one per term (a log was a tenth of a warm replan). The
// product and the terms multiplied into it stay within [1e-150, 1e150], so it never
// under- or overflows; other terms (also zero, negative, NaN: log's -inf or NaN, as
// one log each would give) go to log alone.
class LogSum {
 public:
  void add(double t) {
    if (!(t >= kLow && t <= kHigh)) {
      sum_ += std::log(t);
      return;
    }
    product_ *= t;
    if (!(product_ >= kLow && product_ <= kHigh)) flush();
  }
  double value() {
    flush();
    return sum_;
  }

 private:
  void flush() {
    sum_ += std::log(product_);
    product_ = 1.0;
  }
  static constexpr double kLow = 1e-150, kHigh = 1e150;
  double product_ = 1.0, sum_ = 0.0;
};

}  // namespace

double StagewiseWork::log_slacks(const double* x, const double* s) const {
  LogSum logs;
  for (int j = 0; j < n; ++j) {
    if (fixed[j]) continue;
    if (has_xl[j]) logs.add(x[j] - xl[j]);
    if (has_xu[j]) logs.add(xu[j] - x[j]);
  }
  for (int i = 0; i < ni; ++i) {
    if (has_sl[i]) logs.add(s[i] - sl[i]);
    if (has_su[i]) logs.add(su[i] - s[i]);
  }
  return logs.value();
}

// |c|_1 + |g_d - s|_1.
double StagewiseWork::infeasibility(const double* gx, const double* s) const {
  double theta = 0.0;
  for (int i = 0; i < ni; ++i) theta += std::abs(gx[ineq_row[i]] - s[i]);
  for (int r = 0; r < m; ++r)
    if (is_eq[r]) theta += std::abs(gx[r] - gl[r]);
  return theta;
}

// l1 merit of the barrier problem: barrier + nu (|c|_1 + |g_d - s|_1).
double StagewiseWork::merit(const double* x, const double* s, const double* gx) const {
  return barrier(x, s) + nu * infeasibility(gx, s);
}

// Directional derivative of the barrier function along d (without the penalty term).
double StagewiseWork::merit_slope() const {
  double slope = 0.0;
  for (int j = 0; j < n; ++j) {
    if (fixed[j]) continue;
    double gj = grad[j];
    if (has_xl[j]) gj -= mu / (it.x[j] - xl[j]);
    if (has_xu[j]) gj += mu / (xu[j] - it.x[j]);
    slope += gj * d.x[j];
  }
  for (int i = 0; i < ni; ++i) {
    double gi = 0.0;
    if (has_sl[i]) gi -= mu / (it.s[i] - sl[i]);
    if (has_su[i]) gi += mu / (su[i] - it.s[i]);
    slope += gi * d.s[i];
  }
  return slope;
}

// Largest step in (0, 1] that keeps every slack at least (1 - tau) of its value.
static double ftb(double alpha, double value, double step, double tau) {
  return step < 0.0 ? std::min(alpha, -tau * value / step) : alpha;
}

double StagewiseWork::max_step_primal(double tau) const {
  double a = 1.0;
  for (int j = 0; j < n; ++j) {
    if (fixed[j]) continue;
    if (has_xl[j]) a = ftb(a, it.x[j] - xl[j], d.x[j], tau);
    if (has_xu[j]) a = ftb(a, xu[j] - it.x[j], -d.x[j], tau);
  }
  for (int i = 0; i < ni; ++i) {
    if (has_sl[i]) a = ftb(a, it.s[i] - sl[i], d.s[i], tau);
    if (has_su[i]) a = ftb(a, su[i] - it.s[i], -d.s[i], tau);
  }
  return a;
}

double StagewiseWork::max_step_dual(double tau) const {
  double a = 1.0;
  for (int j = 0; j < n; ++j) {
    if (has_xl[j]) a = ftb(a, it.zl[j], d.zl[j], tau);
    if (has_xu[j]) a = ftb(a, it.zu[j], d.zu[j], tau);
  }
  for (int i = 0; i < ni; ++i) {
    if (has_sl[i]) a = ftb(a, it.vl[i], d.vl[i], tau);
    if (has_su[i]) a = ftb(a, it.vu[i], d.vu[i], tau);
  }
  return a;
}

void StagewiseWork::take_step(double alpha, double alpha_z) {
  for (int j = 0; j < n; ++j) {
    it.x[j] += alpha * d.x[j];
    if (has_xl[j]) it.zl[j] = clamp_multiplier(it.zl[j] + alpha_z * d.zl[j], mu, it.x[j] - xl[j]);
    if (has_xu[j]) it.zu[j] = clamp_multiplier(it.zu[j] + alpha_z * d.zu[j], mu, xu[j] - it.x[j]);
  }
  for (int i = 0; i < ni; ++i) {
    it.s[i] = filter_mode ? st[i] : it.s[i] + alpha * d.s[i];  // the filter's trial slacks (magic step)
    if (has_sl[i]) it.vl[i] = clamp_multiplier(it.vl[i] + alpha_z * d.vl[i], mu, it.s[i] - sl[i]);
    if (has_su[i]) it.vu[i] = clamp_multiplier(it.vu[i] + alpha_z * d.vu[i], mu, su[i] - it.s[i]);
  }
  for (int r = 0; r < m; ++r) it.y[r] += alpha * d.y[r];
}

double StagewiseWork::complementarity_average(double& min_product) const {
  double sum = 0.0;
  int count = 0;
  min_product = kNlpInfinity;
  const auto add = [&](double p) {
    sum += p;
    ++count;
    min_product = std::min(min_product, p);
  };
  for (int j = 0; j < n; ++j) {
    if (fixed[j]) continue;
    if (has_xl[j]) add((it.x[j] - xl[j]) * it.zl[j]);
    if (has_xu[j]) add((xu[j] - it.x[j]) * it.zu[j]);
  }
  for (int i = 0; i < ni; ++i) {
    if (has_sl[i]) add((it.s[i] - sl[i]) * it.vl[i]);
    if (has_su[i]) add((su[i] - it.s[i]) * it.vu[i]);
  }
  if (count == 0) min_product = 0.0;
  return count > 0 ? sum / count : 0.0;
}

// Monotone: Fiacco-McCormick as Ipopt (kappa_eps 10, kappa_mu 0.2, theta_mu 1.5).
// Adaptive: LOQO's rule mu = sigma * average complementarity, sigma from its spread.
void StagewiseWork::update_mu() {
  const double mu_before = mu;
  update_mu_value();
  if (mu == mu_before) return;
  filter.clear();  // the filter holds values of one barrier function
  // So does the watchdog's reference point: a new barrier ends the watchdog at the
  // current point (Ipopt's line search Reset). Going back from there to the stored
  // point at the old barrier cycled: softened seed 6973 reached error 1e-1 in the
  // watchdog's full steps, went back to 1e2, crept, and did so again to 300 iterations.
  watchdog.active = false;
  watchdog.shortened = 0;
}

void StagewiseWork::update_mu_value() {
  const double mu_min = set.tolerance / 10.0;
  if (monotone) {
    while (mu > mu_min && kkt_error(mu) <= 10.0 * mu) mu = std::max(mu_min, std::min(0.2 * mu, std::pow(mu, 1.5)));
    return;
  }
  double min_product = 0.0;
  const double avg = complementarity_average(min_product);
  if (avg <= 0.0) {
    mu = mu_min;
    return;
  }
  const double xi = std::max(1e-300, min_product / avg);
  const double sigma = 0.1 * std::pow(std::min(0.05 * (1.0 - xi) / xi, 2.0), 3.0);
  mu = std::clamp(sigma * avg, mu_min, std::max(mu_min, mu_cap));
}

}  // namespace inlane
