#include "planner/speed/speed_problem_kinematics.hpp"

#include "planner/solvers/nlp.hpp"

namespace inlane {

void ContinuityConstraints::bounds(double* lower, double* upper) const {
  for (int r = 0; r < rows(); ++r) lower[r] = upper[r] = 0.0;
}

void ContinuityConstraints::values(const double* x, double* g) const {
  const SpeedLayout& L = layout_;
  const double dt = dt_;
  for (int i = 0; i + 1 < L.n; ++i) {
    g[2 * i] = x[L.v(i + 1)] - x[L.v(i)] - 0.5 * (x[L.a(i)] + x[L.a(i + 1)]) * dt;
    g[2 * i + 1] = x[L.s(i + 1)] - x[L.s(i)] - x[L.v(i)] * dt - x[L.a(i)] * dt * dt / 3.0 -
                   x[L.a(i + 1)] * dt * dt / 6.0;
  }
}

void ContinuityConstraints::jacobian_structure(Triplets& out) const {
  const SpeedLayout& L = layout_;
  for (int i = 0; i + 1 < L.n; ++i) {
    out.add(2 * i, L.v(i + 1));
    out.add(2 * i, L.v(i));
    out.add(2 * i, L.a(i));
    out.add(2 * i, L.a(i + 1));
    out.add(2 * i + 1, L.s(i + 1));
    out.add(2 * i + 1, L.s(i));
    out.add(2 * i + 1, L.v(i));
    out.add(2 * i + 1, L.a(i));
    out.add(2 * i + 1, L.a(i + 1));
  }
}

void ContinuityConstraints::jacobian_values(const double*, double* values) const {
  const double dt = dt_;
  int k = 0;
  for (int i = 0; i + 1 < layout_.n; ++i) {
    values[k++] = 1.0;
    values[k++] = -1.0;
    values[k++] = -0.5 * dt;
    values[k++] = -0.5 * dt;
    values[k++] = 1.0;
    values[k++] = -1.0;
    values[k++] = -dt;
    values[k++] = -dt * dt / 3.0;
    values[k++] = -dt * dt / 6.0;
  }
}

void JerkRateConstraints::bounds(double* lower, double* upper) const {
  for (int r = 0; r < rows(); ++r) {
    lower[r] = jerk_min_;
    upper[r] = jerk_max_;
  }
}

void JerkRateConstraints::values(const double* x, double* g) const {
  for (int i = 0; i + 1 < layout_.n; ++i) g[i] = (x[layout_.a(i + 1)] - x[layout_.a(i)]) / dt_;
}

void JerkRateConstraints::jacobian_structure(Triplets& out) const {
  for (int i = 0; i + 1 < layout_.n; ++i) {
    out.add(i, layout_.a(i + 1));
    out.add(i, layout_.a(i));
  }
}

void JerkRateConstraints::jacobian_values(const double*, double* values) const {
  for (int i = 0; i + 1 < layout_.n; ++i) {
    values[2 * i] = 1.0 / dt_;
    values[2 * i + 1] = -1.0 / dt_;
  }
}

void ProgressConstraints::bounds(double* lower, double* upper) const {
  for (int r = 0; r < rows(); ++r) {
    lower[r] = 0.0;
    upper[r] = kNlpInfinity;
  }
}

void ProgressConstraints::values(const double* x, double* g) const {
  for (int i = 0; i + 1 < layout_.n; ++i) g[i] = x[layout_.s(i + 1)] - x[layout_.s(i)];
}

void ProgressConstraints::jacobian_structure(Triplets& out) const {
  for (int i = 0; i + 1 < layout_.n; ++i) {
    out.add(i, layout_.s(i + 1));
    out.add(i, layout_.s(i));
  }
}

void ProgressConstraints::jacobian_values(const double*, double* values) const {
  for (int i = 0; i + 1 < layout_.n; ++i) {
    values[2 * i] = 1.0;
    values[2 * i + 1] = -1.0;
  }
}

}  // namespace inlane
