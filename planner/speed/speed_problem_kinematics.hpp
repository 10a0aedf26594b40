#pragma once
// The linear pieces of Phase II: the paper's constant-jerk continuity equalities, the
// jerk bounds jerk_i = (a_{i+1} - a_i) / dt, and s non-decreasing.
#include "planner/speed/speed_problem_piece.hpp"

namespace inlane {

// Rows 2i, 2i+1 (i = 0..n-2):
//   v_{i+1} - v_i - (a_i + a_{i+1}) dt / 2                  = 0
//   s_{i+1} - s_i - v_i dt - a_i dt^2 / 3 - a_{i+1} dt^2 / 6 = 0
class ContinuityConstraints : public SpeedConstraintSet {
 public:
  ContinuityConstraints(SpeedLayout layout, double dt_s) : layout_(layout), dt_(dt_s) {}
  const char* name() const override { return "continuity"; }
  Role role() const override { return Role::Continuity; }
  int rows() const override { return 2 * (layout_.n - 1); }
  void bounds(double* lower, double* upper) const override;
  void values(const double* x, double* g) const override;
  void jacobian_structure(Triplets& out) const override;
  void jacobian_values(const double* x, double* values) const override;

 private:
  SpeedLayout layout_;
  double dt_;
};

// Row i (i = 0..n-2): (a_{i+1} - a_i) / dt in [jerk_min, jerk_max].
class JerkRateConstraints : public SpeedConstraintSet {
 public:
  JerkRateConstraints(SpeedLayout layout, double dt_s, double jerk_min, double jerk_max)
      : layout_(layout), dt_(dt_s), jerk_min_(jerk_min), jerk_max_(jerk_max) {}
  const char* name() const override { return "jerk"; }
  Role role() const override { return Role::JerkRate; }
  int rows() const override { return layout_.n - 1; }
  void bounds(double* lower, double* upper) const override;
  void values(const double* x, double* g) const override;
  void jacobian_structure(Triplets& out) const override;
  void jacobian_values(const double* x, double* values) const override;

 private:
  SpeedLayout layout_;
  double dt_, jerk_min_, jerk_max_;
};

// Row i (i = 0..n-2): s_{i+1} - s_i >= 0 (the car only moves forward).
class ProgressConstraints : public SpeedConstraintSet {
 public:
  explicit ProgressConstraints(SpeedLayout layout) : layout_(layout) {}
  const char* name() const override { return "progress"; }
  int rows() const override { return layout_.n - 1; }
  void bounds(double* lower, double* upper) const override;
  void values(const double* x, double* g) const override;
  void jacobian_structure(Triplets& out) const override;
  void jacobian_values(const double* x, double* values) const override;

 private:
  SpeedLayout layout_;
};

}  // namespace inlane
