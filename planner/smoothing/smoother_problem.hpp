#pragma once
// The Phase I nonlinear program (paper, Phase I; DESIGN.md decisions), assembled from
// pieces that each know their derivatives: SmootherObjective, SmootherContinuity,
// SmootherDeviation. One definition for every solver adapter.
#include <optional>
#include <vector>

#include "planner/solvers/nlp.hpp"
#include "planner/geometry/point2.hpp"
#include "planner/smoothing/smoother_anchor.hpp"
#include "planner/smoothing/smoother_continuity.hpp"
#include "planner/smoothing/smoother_deviation.hpp"
#include "planner/smoothing/smoother_initial_guess.hpp"
#include "planner/smoothing/smoother_layout.hpp"
#include "planner/smoothing/smoother_objective.hpp"

namespace inlane {

// Replanning from the car: the first knot is pinned to this pose (kappa and dkappa
// optionally; all three pinned joins a line C2 to the one before it).
struct SmootherStartPose {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  std::optional<double> kappa;
  std::optional<double> dkappa;
};

class SmootherProblem : public NlpProblem {
 public:
  // points: the knots (at least 2, consecutive ones distinct, all finite), best given
  // near the origin (the caller shifts them); max_deviation_m > 0.
  SmootherProblem(std::vector<Point2> points, double max_deviation_m, const SmootherWeights& weights,
                  const std::optional<SmootherStartPose>& start = std::nullopt);

  int num_variables() const override { return layout_.variables(); }
  int num_constraints() const override { return layout_.constraints(); }
  void variable_bounds(double* lower, double* upper) const override;
  void constraint_bounds(double* lower, double* upper) const override;
  void initial_point(double* x) const override;

  double objective(const double* x) const override;
  void objective_gradient(const double* x, double* gradient) const override;
  void constraints(const double* x, double* g) const override;

  const SparsityPattern& jacobian_pattern() const override { return jacobian_; }
  void jacobian_values(const double* x, double* values) const override;
  const SparsityPattern& hessian_pattern() const override { return hessian_.pattern(); }
  void hessian_values(const double* x, double sigma, const double* lambda, double* values) const override;

  const SmootherLayout& layout() const { return layout_; }
  // A solution vector as guide-line knots and segment lengths (same frame as points).
  SmootherGuess unpack(const std::vector<double>& x) const;
  // The largest distance of a knot of x from its input point.
  double max_deviation(const std::vector<double>& x) const;

 private:
  SmootherLayout layout_;
  std::vector<Point2> points_;
  double max_deviation_m_;
  std::optional<SmootherStartPose> start_;
  SmootherGuess guess_;
  std::vector<double> ds_lower_;
  std::vector<double> ds_upper_;
  SparsityPattern jacobian_;
  HessianPatternBuilder hessian_;
  SmootherObjective objective_;
  SmootherAnchor anchor_;
  SmootherContinuity continuity_;
  SmootherDeviation deviation_;
};

}  // namespace inlane
