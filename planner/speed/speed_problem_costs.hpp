#pragma once
// The paper's objective, term by term (discrete sums over the grid), plus the L1 slack
// penalty of softened constraints. Term 3 is squared: (v^2 kappa)^2 (DESIGN.md).
#include <utility>

#include "planner/speed/speed_envelope.hpp"
#include "planner/speed/speed_grid_curvature.hpp"
#include "planner/speed/speed_problem_piece.hpp"

namespace inlane {

// w * sum_i a_i^2
class AccelerationCost : public SpeedCostTerm {
 public:
  AccelerationCost(SpeedLayout layout, double weight) : layout_(layout), w_(weight) {}
  const char* name() const override { return "accel"; }
  double value(const double* x) const override;
  void add_gradient(const double* x, double* gradient) const override;
  void hessian_structure(Triplets& out) const override;
  void hessian_values(const double* x, double sigma, double* values) const override;

 private:
  SpeedLayout layout_;
  double w_;
};

// w * sum_{i<n-1} ((a_{i+1} - a_i) / dt)^2
class JerkCost : public SpeedCostTerm {
 public:
  JerkCost(SpeedLayout layout, double weight, double dt_s) : layout_(layout), w_(weight), dt_(dt_s) {}
  const char* name() const override { return "jerk"; }
  double value(const double* x) const override;
  void add_gradient(const double* x, double* gradient) const override;
  void hessian_structure(Triplets& out) const override;
  void hessian_values(const double* x, double sigma, double* values) const override;

 private:
  SpeedLayout layout_;
  double w_, dt_;
};

// w * sum_i (v_i^2 kappa(s_i))^2
class CentripetalCost : public SpeedCostTerm {
 public:
  // curvature: the problem's, outliving this term.
  CentripetalCost(SpeedLayout layout, const GridCurvature& curvature, double weight)
      : layout_(layout), curvature_(curvature), w_(weight) {}
  const char* name() const override { return "centripetal"; }
  double value(const double* x) const override;
  void add_gradient(const double* x, double* gradient) const override;
  void hessian_structure(Triplets& out) const override;
  void hessian_values(const double* x, double sigma, double* values) const override;

 private:
  SpeedLayout layout_;
  const GridCurvature& curvature_;
  double w_;
};

// w * sum_i (v_i - v_ref)^2
class ReferenceSpeedCost : public SpeedCostTerm {
 public:
  ReferenceSpeedCost(SpeedLayout layout, double weight, double v_ref) : layout_(layout), w_(weight), v_ref_(v_ref) {}
  const char* name() const override { return "ref_speed"; }
  double value(const double* x) const override;
  void add_gradient(const double* x, double* gradient) const override;
  void hessian_structure(Triplets& out) const override;
  void hessian_values(const double* x, double sigma, double* values) const override;

 private:
  SpeedLayout layout_;
  double w_, v_ref_;
};

// w_s (s_end - s_task)^2 + w_v (v_end - v_task)^2 + w_a (a_end - a_task)^2
struct TerminalTarget {
  double s = 0.0, v = 0.0, a = 0.0;
  double w_s = 0.0, w_v = 0.0, w_a = 0.0;
};

class TerminalCost : public SpeedCostTerm {
 public:
  TerminalCost(SpeedLayout layout, TerminalTarget target) : layout_(layout), t_(target) {}
  const char* name() const override { return "terminal"; }
  double value(const double* x) const override;
  void add_gradient(const double* x, double* gradient) const override;
  void hessian_structure(Triplets& out) const override;
  void hessian_values(const double* x, double sigma, double* values) const override;

 private:
  SpeedLayout layout_;
  TerminalTarget t_;
};

// w * sum_k sigma_k over the slack variables [begin, begin + count).
class SlackPenalty : public SpeedCostTerm {
 public:
  SlackPenalty(int begin, int count, double weight) : begin_(begin), count_(count), w_(weight) {}
  const char* name() const override { return "slack"; }
  double value(const double* x) const override;
  void add_gradient(const double* x, double* gradient) const override;
  void hessian_structure(Triplets&) const override {}
  void hessian_values(const double*, double, double*) const override {}

 private:
  int begin_, count_;
  double w_;
};

}  // namespace inlane
