#include "planner/speed/speed_problem_costs.hpp"

namespace inlane {

double AccelerationCost::value(const double* x) const {
  double sum = 0.0;
  for (int i = 0; i < layout_.n; ++i) sum += x[layout_.a(i)] * x[layout_.a(i)];
  return w_ * sum;
}

void AccelerationCost::add_gradient(const double* x, double* g) const {
  for (int i = 0; i < layout_.n; ++i) g[layout_.a(i)] += 2.0 * w_ * x[layout_.a(i)];
}

void AccelerationCost::hessian_structure(Triplets& out) const {
  for (int i = 0; i < layout_.n; ++i) out.add(layout_.a(i), layout_.a(i));
}

void AccelerationCost::hessian_values(const double*, double sigma, double* values) const {
  for (int i = 0; i < layout_.n; ++i) values[i] = 2.0 * w_ * sigma;
}

double JerkCost::value(const double* x) const {
  double sum = 0.0;
  for (int i = 0; i + 1 < layout_.n; ++i) {
    const double j = (x[layout_.a(i + 1)] - x[layout_.a(i)]) / dt_;
    sum += j * j;
  }
  return w_ * sum;
}

void JerkCost::add_gradient(const double* x, double* g) const {
  for (int i = 0; i + 1 < layout_.n; ++i) {
    const double j = (x[layout_.a(i + 1)] - x[layout_.a(i)]) / dt_;
    g[layout_.a(i + 1)] += 2.0 * w_ * j / dt_;
    g[layout_.a(i)] -= 2.0 * w_ * j / dt_;
  }
}

// Diagonal a_i for every i, then the sub-diagonal (a_{i+1}, a_i).
void JerkCost::hessian_structure(Triplets& out) const {
  for (int i = 0; i < layout_.n; ++i) out.add(layout_.a(i), layout_.a(i));
  for (int i = 0; i + 1 < layout_.n; ++i) out.add(layout_.a(i + 1), layout_.a(i));
}

void JerkCost::hessian_values(const double*, double sigma, double* values) const {
  const int n = layout_.n;
  const double h = 2.0 * w_ * sigma / (dt_ * dt_);
  for (int i = 0; i < n; ++i) values[i] = (i == 0 || i == n - 1) ? h : 2.0 * h;
  if (n == 1) values[0] = 0.0;
  for (int i = 0; i + 1 < n; ++i) values[n + i] = -h;
}

double CentripetalCost::value(const double* x) const {
  double sum = 0.0;
  for (int i = 0; i < layout_.n; ++i) {
    const double v = x[layout_.v(i)];
    const double ac = v * v * curvature_.at(i, x[layout_.s(i)]).kappa;
    sum += ac * ac;
  }
  return w_ * sum;
}

// c = v^4 kappa^2: dc/ds = 2 v^4 kappa kappa', dc/dv = 4 v^3 kappa^2.
void CentripetalCost::add_gradient(const double* x, double* g) const {
  for (int i = 0; i < layout_.n; ++i) {
    const double v = x[layout_.v(i)];
    const CurvatureJet c = curvature_.at(i, x[layout_.s(i)]);
    const double v2 = v * v;
    g[layout_.s(i)] += w_ * 2.0 * v2 * v2 * c.kappa * c.dkappa;
    g[layout_.v(i)] += w_ * 4.0 * v2 * v * c.kappa * c.kappa;
  }
}

void CentripetalCost::hessian_structure(Triplets& out) const {
  for (int i = 0; i < layout_.n; ++i) {
    out.add(layout_.s(i), layout_.s(i));
    out.add(layout_.v(i), layout_.s(i));
    out.add(layout_.v(i), layout_.v(i));
  }
}

void CentripetalCost::hessian_values(const double* x, double sigma, double* values) const {
  const double w = w_ * sigma;
  for (int i = 0; i < layout_.n; ++i) {
    const double v = x[layout_.v(i)];
    const CurvatureJet c = curvature_.at(i, x[layout_.s(i)]);
    const double v2 = v * v;
    values[3 * i] = w * 2.0 * v2 * v2 * (c.dkappa * c.dkappa + c.kappa * c.d2kappa);
    values[3 * i + 1] = w * 8.0 * v2 * v * c.kappa * c.dkappa;
    values[3 * i + 2] = w * 12.0 * v2 * c.kappa * c.kappa;
  }
}

double ReferenceSpeedCost::value(const double* x) const {
  double sum = 0.0;
  for (int i = 0; i < layout_.n; ++i) {
    const double e = x[layout_.v(i)] - v_ref_;
    sum += e * e;
  }
  return w_ * sum;
}

void ReferenceSpeedCost::add_gradient(const double* x, double* g) const {
  for (int i = 0; i < layout_.n; ++i) g[layout_.v(i)] += 2.0 * w_ * (x[layout_.v(i)] - v_ref_);
}

void ReferenceSpeedCost::hessian_structure(Triplets& out) const {
  for (int i = 0; i < layout_.n; ++i) out.add(layout_.v(i), layout_.v(i));
}

void ReferenceSpeedCost::hessian_values(const double*, double sigma, double* values) const {
  for (int i = 0; i < layout_.n; ++i) values[i] = 2.0 * w_ * sigma;
}

double TerminalCost::value(const double* x) const {
  const int e = layout_.n - 1;
  const double ds = x[layout_.s(e)] - t_.s, dv = x[layout_.v(e)] - t_.v, da = x[layout_.a(e)] - t_.a;
  return t_.w_s * ds * ds + t_.w_v * dv * dv + t_.w_a * da * da;
}

void TerminalCost::add_gradient(const double* x, double* g) const {
  const int e = layout_.n - 1;
  g[layout_.s(e)] += 2.0 * t_.w_s * (x[layout_.s(e)] - t_.s);
  g[layout_.v(e)] += 2.0 * t_.w_v * (x[layout_.v(e)] - t_.v);
  g[layout_.a(e)] += 2.0 * t_.w_a * (x[layout_.a(e)] - t_.a);
}

void TerminalCost::hessian_structure(Triplets& out) const {
  const int e = layout_.n - 1;
  out.add(layout_.s(e), layout_.s(e));
  out.add(layout_.v(e), layout_.v(e));
  out.add(layout_.a(e), layout_.a(e));
}

void TerminalCost::hessian_values(const double*, double sigma, double* values) const {
  values[0] = 2.0 * t_.w_s * sigma;
  values[1] = 2.0 * t_.w_v * sigma;
  values[2] = 2.0 * t_.w_a * sigma;
}

double SlackPenalty::value(const double* x) const {
  double sum = 0.0;
  for (int k = 0; k < count_; ++k) sum += x[begin_ + k];
  return w_ * sum;
}

void SlackPenalty::add_gradient(const double*, double* g) const {
  for (int k = 0; k < count_; ++k) g[begin_ + k] += w_;
}

}  // namespace inlane
