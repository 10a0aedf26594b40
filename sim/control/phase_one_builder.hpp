#pragma once
// Phase I as the loop runs it: the lanes ahead resampled to knots (planner/geometry/knots.hpp)
// and smoothed into the guide line both controllers share.
#include <string>
#include <vector>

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

// Empty when line follows its knots; else why not: it is far longer than they are, i.e.
// it loops between them. Feasible (every knot within its disc), such a point can still
// be what a solver returns (a10kw pre578: an Ipopt retry's "acceptable" point, 1142 m
// on 942 m of lanes, kappa 0.2-0.5 1/m on straights). phase_one_builder() throws on it:
// a failed build, after which the tracker keeps its old line and builds again at the
// next step, on lanes moved on with the ego.
std::string line_loops(const GuideLine& line, const std::vector<Point2>& knots);

// The guide-line builder both controllers share (Phase I on the lanes ahead), and the
// knot and smoother settings it runs with (phase_one_bench reports on the same).
GuideLineBuilder phase_one_builder(const PhaseOneOptions& options = {});
KnotSettings phase_one_knot_settings(const PhaseOneOptions& options = {});
SmootherSettings phase_one_smoother_settings(const PhaseOneOptions& options = {});

}  // namespace inlane::sim
