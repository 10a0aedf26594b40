// Ipopt's filter line search (Waechter & Biegler 2006, section 2.3) for the stagewise
// interior-point solver: a trial point is taken when it improves the infeasibility theta
// or the barrier function phi enough against the current point and the filter, with
// Armijo on phi when the step is mainly an optimality step (switching condition).
#include <algorithm>
#include <cmath>

#include "planner/solvers/stagewise/stagewise_work.hpp"

namespace inlane {
namespace {

constexpr double kGammaTheta = 1e-5, kGammaPhi = 1e-8, kDelta = 1.0, kSTheta = 1.1, kSPhi = 2.3;
constexpr double kEta = 1e-4, kMinStep = 1e-12, kEps = 2.2e-16;

enum class Verdict { Reject, Armijo, Decrease };

struct Point {
  double theta, phi, slope;  // at the iterate; slope: grad phi^T d
};

Verdict judge(const StagewiseWork& w, const Point& p, double theta_t, double phi_t, double alpha) {
  if (!std::isfinite(phi_t) || !std::isfinite(theta_t) || theta_t > w.theta_max) return Verdict::Reject;
  for (const auto& [theta_j, phi_j] : w.filter)
    if (theta_t >= theta_j && phi_t >= phi_j) return Verdict::Reject;
  const bool switching = p.slope < 0.0 && alpha * std::pow(-p.slope, kSPhi) > kDelta * std::pow(p.theta, kSTheta);
  const double tolerance = 10.0 * kEps * std::abs(p.phi);
  if (p.theta <= w.theta_min && switching)
    return phi_t <= p.phi + kEta * alpha * p.slope + tolerance ? Verdict::Armijo : Verdict::Reject;
  if (theta_t <= (1.0 - kGammaTheta) * p.theta || phi_t <= p.phi - kGammaPhi * p.theta + tolerance)
    return Verdict::Decrease;
  return Verdict::Reject;
}

void evaluate_trial(StagewiseWork& w, double alpha, double& theta_t, double& phi_t) {
  for (int j = 0; j < w.n; ++j) w.xt[j] = w.it.x[j] + alpha * w.d.x[j];
  for (int i = 0; i < w.ni; ++i) w.st[i] = w.it.s[i] + alpha * w.d.s[i];
  w.nlp->constraints(w.xt.data(), w.gt.data());
  // Ipopt's "magic step" for slacks: a one-sided row's slack moves to the row's value
  // when that is further from the bound (less infeasibility and a lower barrier, x
  // unchanged). Without it the slacks of inactive nonlinear rows (v^2 - E(s) at -30)
  // lag their rows by the linearisation error of large steps, theta grows to 1e2 along
  // the watchdog's full steps, and the watchdog gives up where Ipopt's succeeds.
  for (int i = 0; i < w.ni; ++i) {
    if (w.has_sl[i] == w.has_su[i]) continue;
    const double gi = w.gt[w.ineq_row[i]];
    if (w.has_su[i] ? gi < w.st[i] : gi > w.st[i]) w.st[i] = gi;
  }
  theta_t = w.infeasibility(w.gt.data(), w.st.data());
  phi_t = w.barrier(w.xt.data(), w.st.data());
}

// Accepting a step that was not an Armijo step puts the current point into the filter
// (the oldest entry leaves a full filter: its capacity is fixed at construction).
void augment(StagewiseWork& w, const Point& p) {
  if (w.filter.size() == w.filter.capacity()) w.filter.erase(w.filter.begin());
  w.filter.emplace_back((1.0 - kGammaTheta) * p.theta, p.phi - kGammaPhi * p.theta);
}

// Backtracking from alpha_max against the point p (the iterate, or the watchdog's).
double backtrack(StagewiseWork& w, const Point& p, double alpha_max, double tau, bool allow_soc) {
  double theta_t = 0.0, phi_t = 0.0;
  for (double alpha = alpha_max; alpha >= kMinStep; alpha *= 0.5) {
    evaluate_trial(w, alpha, theta_t, phi_t);
    Verdict v = judge(w, p, theta_t, phi_t, alpha);
    double accepted = alpha;
    if (v == Verdict::Reject && allow_soc && alpha == alpha_max && theta_t >= p.theta) {  // second-order correction
      w.d_saved = w.d;
      for (int r = 0; r < w.m; ++r) w.c_resid[r] = alpha * w.c_resid[r] + (w.is_eq[r] ? w.gt[r] - w.gl[r] : 0.0);
      for (int i = 0; i < w.ni; ++i) w.c_resid[w.ineq_row[i]] += w.gt[w.ineq_row[i]] - w.st[i];
      w.direction();
      accepted = w.max_step_primal(tau);
      evaluate_trial(w, accepted, theta_t, phi_t);
      v = judge(w, p, theta_t, phi_t, accepted);
      if (v == Verdict::Reject) w.d = w.d_saved;
    }
    if (v == Verdict::Reject) continue;
    if (v == Verdict::Decrease) augment(w, p);
    return accepted;
  }
  return 0.0;
}

// Ipopt's watchdog_shortened_iter_trigger and watchdog_trial_iter_max.
constexpr int kWatchdogTrigger = 10, kWatchdogTrials = 3;

// One watchdog iteration: the full step, taken unless it is not finite; acceptable to
// the watchdog's point ends the watchdog; after kWatchdogTrials unacceptable ones the
// iterate and direction go back to the watchdog's point for an ordinary line search.
// (Ipopt's first steps on a softened start are cut to 1e-3 by the filter for a dozen
// iterations and then left by its watchdog; without one the solver crept on and failed.)
double watchdog_step(StagewiseWork& w, double alpha_max, double tau) {
  StagewiseWork::Watchdog& wd = w.watchdog;
  const Point ref{wd.theta, wd.phi, wd.slope};
  double theta_t = 0.0, phi_t = 0.0;
  evaluate_trial(w, alpha_max, theta_t, phi_t);
  const Verdict v = judge(w, ref, theta_t, phi_t, alpha_max);
  const bool finite = std::isfinite(theta_t) && std::isfinite(phi_t);
  if (v != Verdict::Reject || (finite && ++wd.trials <= kWatchdogTrials)) {
    if (v != Verdict::Reject) wd.active = false, wd.shortened = 0;
    return alpha_max;
  }
  wd.active = false;
  wd.shortened = 0;
  w.it = wd.start;
  w.d = wd.direction;
  w.mu = wd.mu;
  w.nlp->constraints(w.it.x.data(), w.g.data());
  return backtrack(w, ref, wd.alpha_max, tau, false);
}

}  // namespace

double StagewiseWork::filter_line_search(double alpha_max, double tau) {
  const Point p{infeasibility(g.data(), it.s.data()), barrier_at_iterate(), merit_slope()};
  double step_size = 0.0;
  for (int j = 0; j < n; ++j) step_size = std::max(step_size, std::abs(d.x[j]) / (1.0 + std::abs(it.x[j])));
  if (step_size < 10.0 * kEps) {  // nothing left to decide
    for (int i = 0; i < ni; ++i) st[i] = it.s[i] + alpha_max * d.s[i];
    return alpha_max;
  }
  const auto start_watchdog = [&] {
    watchdog.active = true;
    watchdog.trials = 0;
    watchdog.start = it;
    watchdog.direction = d;
    watchdog.theta = p.theta, watchdog.phi = p.phi, watchdog.slope = p.slope;
    watchdog.mu = mu, watchdog.alpha_max = alpha_max;
  };
  if (!watchdog.active && watchdog.shortened >= kWatchdogTrigger) start_watchdog();
  if (watchdog.active) return watchdog_step(*this, alpha_max, tau);
  const double alpha = backtrack(*this, p, alpha_max, tau, true);
  watchdog.shortened = alpha > 0.0 && alpha < alpha_max ? watchdog.shortened + 1 : 0;
  if (alpha > 0.0) return alpha;
  // No step is acceptable: where Ipopt would enter its restoration phase, the watchdog's
  // full steps are tried first (this point and direction are stored, so a failed
  // watchdog comes back here and fails the same way).
  start_watchdog();
  return watchdog_step(*this, alpha_max, tau);
}

}  // namespace inlane
