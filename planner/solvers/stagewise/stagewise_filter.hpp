#pragma once
// Ipopt's filter line search (Wachter & Biegler 2006, Algorithm A, sections 2.3-2.4)
// for the stagewise solver, beside its l1-merit backtracking: a trial point is taken
// when it reduces the constraint violation theta or the barrier function phi enough
// and no earlier iterate of this barrier problem was better in both; once theta is
// small and the step a descent direction for phi, only an Armijo decrease of phi
// counts. Phase I's smoother takes long h-type steps through larger theta that an l1
// merit rejects (1 km of OSM lanes, monotone mu from 1e-3: 20 iterations with it, as
// Ipopt; more than 300 with the l1 merit, steps cut to 1e-3..1e-2).
// No feasibility restoration: when the step falls below alpha_min it returns 0 (the
// caller then goes monotone or fails, and Ipopt behind it takes over).
#include <utility>
#include <vector>

namespace inlane {

struct StagewiseWork;  // stagewise_work.hpp

struct StagewiseFilter {
  StagewiseFilter() { entries.reserve(64); }  // allocated with the workspace
  void clear() { entries.clear(), started = false; }

  std::vector<std::pair<double, double>> entries;  // (theta, phi) pairs, each forbidding what it dominates
  bool started = false;                            // theta_max / theta_min set in this solve
  double theta_max = 0.0, theta_min = 0.0, mu = 0.0;
};

// The accepted step in (0, alpha_max] (d may be replaced by a second-order correction),
// or 0. tau: the fraction-to-boundary parameter.
double filter_line_search(StagewiseWork& w, StagewiseFilter& filter, double alpha_max, double tau);

}  // namespace inlane
