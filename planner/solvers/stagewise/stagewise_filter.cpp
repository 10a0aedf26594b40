#include "planner/solvers/stagewise/stagewise_filter.hpp"

#include <algorithm>
#include <cmath>

#include "planner/solvers/stagewise/stagewise_work.hpp"

namespace inlane {
namespace {

// Ipopt's defaults (its option names).
constexpr double kThetaMaxFactor = 1e4, kThetaMinFactor = 1e-4;  // theta_max_fact, theta_min_fact
constexpr double kGammaTheta = 1e-5, kGammaPhi = 1e-8;            // filter margins
constexpr double kDelta = 1.0, kSTheta = 1.1, kSPhi = 2.3;         // switching condition
constexpr double kEtaPhi = 1e-8;                                   // Armijo
constexpr double kAlphaMinFrac = 0.05;
constexpr double kMinStep = 1e-12;
constexpr double kEps = 2.2e-16;

// l1 norm of the rows' residuals at (x, s) with rows gx.
double violation(const StagewiseWork& w, const double* gx, const double* s) {
  double theta = 0.0;
  for (int i = 0; i < w.ni; ++i) theta += std::abs(gx[w.ineq_row[i]] - s[i]);
  for (int r = 0; r < w.m; ++r)
    if (w.is_eq[r]) theta += std::abs(gx[r] - w.gl[r]);
  return theta;
}

struct Point {
  double theta = 0.0, phi = 0.0;
};

// The trial point x + alpha d: its violation and barrier function (merit with nu = 0).
Point trial(StagewiseWork& w, double alpha) {
  for (int j = 0; j < w.n; ++j) w.xt[j] = w.it.x[j] + alpha * w.d.x[j];
  for (int i = 0; i < w.ni; ++i) w.st[i] = w.it.s[i] + alpha * w.d.s[i];
  w.nlp.constraints(w.xt.data(), w.gt.data());
  return {violation(w, w.gt.data(), w.st.data()), w.merit(w.xt.data(), w.st.data(), w.gt.data())};
}

bool in_filter(const StagewiseFilter& filter, Point p) {
  for (const auto& [theta, phi] : filter.entries)
    if (p.theta >= theta && p.phi >= phi) return true;
  return false;
}

// Algorithm A, steps 5.2-5.4: is trial t acceptable from the current point c with step
// alpha and slope gphi_d? f_type: accepted by the Armijo rule (no filter entry then).
bool acceptable(const StagewiseFilter& filter, Point c, Point t, double alpha, double gphi_d, bool& f_type) {
  f_type = false;
  if (!std::isfinite(t.phi) || !std::isfinite(t.theta) || t.theta > filter.theta_max || in_filter(filter, t))
    return false;
  const bool switching = gphi_d < 0.0 && alpha * std::pow(-gphi_d, kSPhi) > kDelta * std::pow(c.theta, kSTheta);
  if (c.theta <= filter.theta_min && switching) {
    f_type = t.phi <= c.phi + kEtaPhi * alpha * gphi_d + 10.0 * kEps * std::abs(c.phi);
    return f_type;
  }
  return t.theta <= (1.0 - kGammaTheta) * c.theta || t.phi <= c.phi - kGammaPhi * c.theta;
}

double alpha_min(const StagewiseFilter& filter, double theta, double gphi_d) {
  if (gphi_d >= 0.0) return kAlphaMinFrac * kGammaTheta;
  double a = std::min(kGammaTheta, -kGammaPhi * theta / gphi_d);
  if (theta <= filter.theta_min) a = std::min(a, kDelta * std::pow(theta, kSTheta) / std::pow(-gphi_d, kSPhi));
  return std::max(kMinStep, kAlphaMinFrac * a);
}

// Ipopt's second-order correction after a rejected first trial that did not reduce
// theta: the same factor with the residuals alpha c(x) + c(x + alpha d).
bool second_order_correction(StagewiseWork& w, const StagewiseFilter& filter, Point c, double alpha, double gphi_d,
                             double tau, double& alpha_soc, bool& f_type) {
  w.d_saved = w.d;
  for (int r = 0; r < w.m; ++r) w.c_resid[r] = alpha * w.c_resid[r] + (w.is_eq[r] ? w.gt[r] - w.gl[r] : 0.0);
  for (int i = 0; i < w.ni; ++i) w.c_resid[w.ineq_row[i]] += w.gt[w.ineq_row[i]] - w.st[i];
  w.direction();
  alpha_soc = w.max_step_primal(tau);
  if (acceptable(filter, c, trial(w, alpha_soc), alpha, gphi_d, f_type)) return true;
  w.d = w.d_saved;
  return false;
}

}  // namespace

double filter_line_search(StagewiseWork& w, StagewiseFilter& filter, double alpha_max, double tau) {
  w.nu = 0.0;  // merit() is the barrier function phi
  const Point c{violation(w, w.g.data(), w.it.s.data()), w.merit(w.it.x.data(), w.it.s.data(), w.g.data())};
  if (!filter.started) {
    filter.started = true;
    filter.theta_max = kThetaMaxFactor * std::max(1.0, c.theta);
    filter.theta_min = kThetaMinFactor * std::max(1.0, c.theta);
    filter.mu = w.mu;
  }
  if (filter.mu != w.mu) filter.entries.clear(), filter.mu = w.mu;  // a new barrier problem
  double step_size = 0.0;
  for (int j = 0; j < w.n; ++j) step_size = std::max(step_size, std::abs(w.d.x[j]) / (1.0 + std::abs(w.it.x[j])));
  if (step_size < 10.0 * kEps) return alpha_max;  // nothing left to decide
  const double gphi_d = w.merit_slope();
  const double a_min = alpha_min(filter, c.theta, gphi_d);
  bool f_type = false;
  double accepted = 0.0;
  for (double alpha = alpha_max; alpha >= a_min; alpha *= 0.5) {
    const Point t = trial(w, alpha);
    if (acceptable(filter, c, t, alpha, gphi_d, f_type)) {
      accepted = alpha;
      break;
    }
    double alpha_soc = 0.0;
    if (alpha == alpha_max && t.theta >= c.theta &&
        second_order_correction(w, filter, c, alpha, gphi_d, tau, alpha_soc, f_type)) {
      accepted = alpha_soc;
      break;
    }
  }
  if (accepted > 0.0 && !f_type) filter.entries.push_back({(1.0 - kGammaTheta) * c.theta, c.phi - kGammaPhi * c.theta});
  return accepted;
}

}  // namespace inlane
