#pragma once
// Phase I as the loop runs it: the lanes ahead resampled to knots (planner/geometry/knots.hpp)
// and smoothed into the guide line both controllers share.
#include "planner/geometry/knots.hpp"
#include "planner/smoothing/guide_line_smoother.hpp"
#include "sim/control/guide_line_tracker.hpp"

namespace inlane::sim {

struct PhaseOneOptions {
  double knot_spacing_m = 8.0;    // knots along the lanes (corners stay knots)
  double max_deviation_m = 0.1;   // each knot moves at most this far
  // Denser knots where the lanes turn fast (planner/geometry/knots.hpp): at most this heading
  // change per knot interval, knots no closer than knot_min_spacing_m; coarse arcs refined.
  double knot_max_turn_rad = 0.15;
  double knot_min_spacing_m = 1.0;
};

// The guide-line builder both controllers share (Phase I on the lanes ahead), and the
// knot and smoother settings it runs with (phase_one_bench reports on the same).
GuideLineBuilder phase_one_builder(const PhaseOneOptions& options = {});
KnotSettings phase_one_knot_settings(const PhaseOneOptions& options = {});
SmootherSettings phase_one_smoother_settings(const PhaseOneOptions& options = {});

}  // namespace inlane::sim
