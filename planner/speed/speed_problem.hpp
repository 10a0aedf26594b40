#pragma once
// The Phase II NLP on a time grid t_i = i dt (paper, "Complete Optimization
// Formulation"), assembled from pieces that each know their derivatives:
// continuity, jerk, progress, centripetal, s_free, speed-limit and end-envelope
// constraints, and the objective terms. Optionally softened (slacks with an L1 penalty)
// for infeasible starts. One definition serves Ipopt directly and SLSQP condensed.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/speed/braking_profile.hpp"
#include "planner/solvers/nlp.hpp"
#include "planner/speed/plan_result.hpp"
#include "planner/speed/speed_envelope.hpp"
#include "planner/speed/speed_grid_curvature.hpp"
#include "planner/speed/speed_limits.hpp"
#include "planner/speed/speed_presets.hpp"
#include "planner/speed/speed_problem_costs.hpp"
#include "planner/speed/speed_problem_piece.hpp"
#include "planner/speed/speed_problem_soft_rows.hpp"

namespace inlane {

struct SpeedProblemDefinition {
  int num_points = 181;
  double dt_s = 0.1;
  MotionState start;  // fixed: the car's state (s is guide-line s of the front bumper)
  double v_ref_mps = 20.0;
  SpeedLimits limits;
  SpeedWeights weights;
  TerminalTarget terminal;      // targets; weights copied from `weights.end_*` by the planner
  bool rest_at_end = false;     // v = a = 0 at the last point (stop task), as bounds
  // Stop task with the line beyond reach: the end can still brake at stop_decel before it.
  std::optional<double> stop_line_s;
  double stop_decel_mps2 = 2.0;
  // s_free(t_i): empty, or num_points entries; +-kNlpInfinity where a side is free.
  std::vector<double> s_min, s_max;
  CurvatureFunction curvature;
  const SpeedEnvelope* end_envelope = nullptr;    // v_end^2 <= E(s_end)
  const SpeedEnvelope* limit_envelope = nullptr;  // v_i^2 <= L(s_i), i >= 1 (speed-limit zones)
  // Margins that keep the constant-jerk motion inside the bounds BETWEEN grid points too:
  // the centripetal rows use ac_max - ac_margin, v <= v_max - v_margin, and s_free shrinks
  // by s_margin on each finite side (a quantity with both ends inside a bound bulges past
  // it by at most max|second derivative| dt^2 / 8).
  double ac_margin_mps2 = 0.0;
  double v_margin_mps = 0.0;
  double s_margin_m = 0.0;
  bool soft = false;            // slacks on centripetal, s_free and envelope rows
  double slack_weight = 1e4;    // L1 penalty per unit of violation
  // States [s.., v.., a..] to start from (3 n values); empty: the start state held.
  std::vector<double> initial_states;
};

class SpeedProblem : public NlpProblem {
 public:
  explicit SpeedProblem(SpeedProblemDefinition definition);

  int num_variables() const override { return num_variables_; }
  int num_constraints() const override { return num_constraints_; }
  void variable_bounds(double* lower, double* upper) const override;
  void constraint_bounds(double* lower, double* upper) const override;
  void initial_point(double* x) const override;
  double objective(const double* x) const override;
  void objective_gradient(const double* x, double* gradient) const override;
  void constraints(const double* x, double* g) const override;
  const SparsityPattern& jacobian_pattern() const override { return jacobian_; }
  void jacobian_values(const double* x, double* values) const override;
  const SparsityPattern& hessian_pattern() const override { return hessian_; }
  void hessian_values(const double* x, double sigma, const double* lambda, double* values) const override;

  const SpeedProblemDefinition& definition() const { return def_; }
  const SpeedLayout& layout() const { return layout_; }
  int slack_begin() const { return layout_.state_count(); }
  int slack_count() const { return num_variables_ - layout_.state_count(); }

  // The pieces, in row order, with the first row of each.
  const std::vector<std::unique_ptr<SpeedConstraintSet>>& constraint_sets() const { return sets_; }
  const std::vector<int>& set_row_offsets() const { return set_rows_; }
  const std::vector<std::unique_ptr<SpeedCostTerm>>& cost_terms() const { return costs_; }

  double objective_without_slack(const double* x) const;
  double slack_sum(const double* x) const;
  // Slack values that make the soft rows hold at the states of x (for a starting point).
  void fit_slacks(double* x) const;
  std::vector<TrajectoryPoint> trajectory(const double* x) const;

 private:
  SpeedProblemDefinition def_;
  SpeedLayout layout_;
  std::unique_ptr<GridCurvature> curvature_;  // before the pieces that refer to it
  int num_variables_ = 0;
  int num_constraints_ = 0;
  std::vector<std::unique_ptr<SpeedConstraintSet>> sets_;
  std::vector<int> set_rows_;
  std::vector<int> set_jac_offsets_;
  std::vector<std::unique_ptr<SpeedCostTerm>> costs_;
  SparsityPattern jacobian_;
  SparsityPattern hessian_;  // unique (row, col) pairs
  // Every piece's Hessian entries, in piece order, and the unique slot each adds to.
  std::vector<int> hessian_slot_;
  std::vector<int> cost_hess_offsets_, set_hess_offsets_;
  int piece_hessian_entries_ = 0;
  mutable std::vector<double> hessian_scratch_;
};

}  // namespace inlane
