#include "planner/speed/speed_problem_envelope.hpp"

#include <utility>

#include "planner/solvers/nlp.hpp"

namespace inlane {

EnvelopeConstraints::EnvelopeConstraints(const char* name, SpeedLayout layout, const SpeedEnvelope& envelope,
                                         std::vector<int> points, int slack_begin, double v_margin_mps)
    : name_(name), layout_(layout), envelope_(envelope), points_(std::move(points)), v_margin_(v_margin_mps) {
  build_rows(slack_begin);
}

void EnvelopeConstraints::logical_bounds(int, double& lower, double& upper) const {
  lower = -kNlpInfinity;
  upper = 0.0;
}

double EnvelopeConstraints::logical_value(const double* x, int k) const {
  const int i = points_[k];
  const double v = x[layout_.v(i)] + v_margin_;
  return v * v - envelope_.speed_sq(x[layout_.s(i)]);
}

void EnvelopeConstraints::logical_columns(int k, std::vector<int>& cols) const {
  cols.push_back(layout_.s(points_[k]));
  cols.push_back(layout_.v(points_[k]));
}

void EnvelopeConstraints::logical_gradient(const double* x, int k, double* values) const {
  const int i = points_[k];
  double slope = 0.0;
  envelope_.speed_sq(x[layout_.s(i)], &slope);
  values[0] = -slope;
  values[1] = 2.0 * (x[layout_.v(i)] + v_margin_);
}

void EnvelopeConstraints::logical_hessian_structure(int k, Triplets& out) const {
  out.add(layout_.s(points_[k]), layout_.s(points_[k]));
  out.add(layout_.v(points_[k]), layout_.v(points_[k]));
}

// E's rounded kinks (speed_envelope.hpp) have a second derivative: it enters too.
void EnvelopeConstraints::logical_hessian_values(const double* x, int k, double weight, double* values) const {
  double curvature = 0.0;
  envelope_.speed_sq(x[layout_.s(points_[k])], nullptr, &curvature);
  values[0] = -curvature * weight;
  values[1] = 2.0 * weight;
}

StopLineConstraint::StopLineConstraint(SpeedLayout layout, double stop_s, double decel_mps2, int slack_begin)
    : layout_(layout), stop_s_(stop_s), decel_(decel_mps2) {
  build_rows(slack_begin);
}

void StopLineConstraint::logical_bounds(int, double& lower, double& upper) const {
  lower = -kNlpInfinity;
  upper = 2.0 * decel_ * stop_s_;
}

double StopLineConstraint::logical_value(const double* x, int) const {
  const int e = layout_.n - 1;
  return x[layout_.v(e)] * x[layout_.v(e)] + 2.0 * decel_ * x[layout_.s(e)];
}

void StopLineConstraint::logical_columns(int, std::vector<int>& cols) const {
  cols.push_back(layout_.s(layout_.n - 1));
  cols.push_back(layout_.v(layout_.n - 1));
}

void StopLineConstraint::logical_gradient(const double* x, int, double* values) const {
  values[0] = 2.0 * decel_;
  values[1] = 2.0 * x[layout_.v(layout_.n - 1)];
}

void StopLineConstraint::logical_hessian_structure(int, Triplets& out) const {
  out.add(layout_.v(layout_.n - 1), layout_.v(layout_.n - 1));
}

void StopLineConstraint::logical_hessian_values(const double*, int, double weight, double* values) const {
  values[0] = 2.0 * weight;
}

}  // namespace inlane
