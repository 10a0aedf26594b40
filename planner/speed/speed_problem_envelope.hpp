#pragma once
// (v_i + margin)^2 <= E(s_i) with E a speed envelope's v_max^2 (piecewise linear in s,
// its kinks rounded: C1);
// the margin keeps the constant-jerk motion under it between grid points too. Used at the
// last grid point with the full envelope (recursive feasibility: the end of the horizon
// can still make the bends beyond it) and at every free point with the speed-limit-only
// envelope (the road's speed-limit zones, made continuous by their braking pass).
#include <vector>

#include "planner/speed/speed_envelope.hpp"
#include "planner/speed/speed_problem_soft_rows.hpp"

namespace inlane {

class EnvelopeConstraints : public SoftenableConstraintSet {
 public:
  EnvelopeConstraints(const char* name, SpeedLayout layout, const SpeedEnvelope& envelope,
                      std::vector<int> points, int slack_begin = -1, double v_margin_mps = 0.0);
  const char* name() const override { return name_; }

 protected:
  int logical_count() const override { return static_cast<int>(points_.size()); }
  void logical_bounds(int k, double& lower, double& upper) const override;
  double logical_value(const double* x, int k) const override;
  void logical_columns(int k, std::vector<int>& cols) const override;
  void logical_gradient(const double* x, int k, double* values) const override;
  void logical_hessian_structure(int k, Triplets& out) const override;
  void logical_hessian_values(const double* x, int k, double weight, double* values) const override;

 private:
  const char* name_;
  SpeedLayout layout_;
  const SpeedEnvelope& envelope_;
  std::vector<int> points_;
  double v_margin_;
};

// Stop task beyond the horizon: v_end^2 + 2 b s_end <= 2 b s_stop, the end of the
// horizon can still brake (at b, kept below the limit as for the envelope) before the line.
class StopLineConstraint : public SoftenableConstraintSet {
 public:
  StopLineConstraint(SpeedLayout layout, double stop_s, double decel_mps2, int slack_begin = -1);
  const char* name() const override { return "stop_line"; }

 protected:
  int logical_count() const override { return 1; }
  void logical_bounds(int k, double& lower, double& upper) const override;
  double logical_value(const double* x, int k) const override;
  void logical_columns(int k, std::vector<int>& cols) const override;
  void logical_gradient(const double* x, int k, double* values) const override;
  void logical_hessian_structure(int k, Triplets& out) const override;
  void logical_hessian_values(const double* x, int k, double weight, double* values) const override;

 private:
  SpeedLayout layout_;
  double stop_s_, decel_;
};

}  // namespace inlane
