// Phase I for the loop: lane polyline -> knots (planner/geometry/knots.hpp) -> smoothed guide line.
#include <stdexcept>

#include "planner/smoothing/guide_line_smoother.hpp"
#include "planner/geometry/knots.hpp"
#include "sim/control/phase_one_builder.hpp"

namespace inlane::sim {

KnotSettings phase_one_knot_settings(const PhaseOneOptions& options) {
  KnotSettings knots;
  knots.spacing_m = options.knot_spacing_m;
  knots.max_turn_per_knot_rad = options.knot_max_turn_rad;
  knots.min_spacing_m = options.knot_min_spacing_m;
  knots.round_coarse_arcs = true;
  return knots;
}

SmootherSettings phase_one_smoother_settings(const PhaseOneOptions& options) {
  SmootherSettings settings;
  settings.max_deviation_m = options.max_deviation_m;
  // The banded interior point first (Ipopt's algorithm, a banded factorisation instead of
  // MUMPS: phase_one_bench), Ipopt behind it when it fails.
  settings.solver = SmootherSolver::Stagewise;
  return settings;
}

GuideLineBuilder phase_one_builder(const PhaseOneOptions& options) {
  return [knot_settings = phase_one_knot_settings(options), settings = phase_one_smoother_settings(options)](
             const std::vector<Point2>& polyline, const std::optional<SmootherStartPose>& start) {
    const SmoothResult result = smooth_guide_line(prepare_knots(polyline, knot_settings), settings, start);
    // NotConverged still gives the least-violating line (flagged by the smoother); only
    // an input the smoother refuses leaves us without a line.
    if (result.status == SmoothStatus::ErrorInvalidInput || result.line.empty())
      throw std::runtime_error("Phase I on the lanes ahead: " + result.message);
    return result.line;
  };
}

}  // namespace inlane::sim
