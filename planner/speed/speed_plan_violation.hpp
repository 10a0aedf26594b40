#pragma once
// How far a Phase II plan breaks what it promises, in three parts measured apart
// (issue 15, the randomised batch):
//  - limits: every inequality after the start point: v in [0, v_max], a, jerk, |a_c|,
//    progress, the speed-limit and end envelopes, the stop line, the path-time bounds
//    s_min <= s <= s_max (both sides as given, also where they cross);
//  - start: the start point's own excess (v0^2 kappa(s0) > a_c,max, v0 > v_max, s0
//    beyond s_min(0) / s_max(0)): the point is fixed, no plan can undo it, but a plan
//    from there does not keep its limits and must say so;
//  - equalities: the constant-jerk continuity rows and fixed values (start state, rest
//    at the end), which the solvers meet only to their tolerance (about 1e-5).
// A plan is flagged least-violation by limits and start, never by equality residuals
// (flagging by the sum of all made about a tenth of the batch's clean plans
// least-violation: README, Reliability).
#include <algorithm>
#include <vector>

#include "planner/speed/speed_problem.hpp"

namespace inlane {

struct PlanViolation {
  double limits = 0.0;
  double start = 0.0;
  double equalities = 0.0;
  double worst() const { return std::max({limits, start, equalities}); }
};

// `problem` is the hard problem of the real limits (no softening, no between-grid
// margins); states are [s.., v.., a..] of its grid. NaN counts as infinitely far.
// Throws std::invalid_argument for a softened problem or states of the wrong size.
PlanViolation plan_violation(const SpeedProblem& problem, const std::vector<double>& states);

}  // namespace inlane
