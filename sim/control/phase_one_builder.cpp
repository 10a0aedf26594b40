// Phase I for the loop: lane polyline -> knots (planner/geometry/knots.hpp) -> smoothed guide line.
#include <sstream>
#include <stdexcept>

#include "planner/smoothing/guide_line_smoother.hpp"
#include "planner/geometry/knots.hpp"
#include "sim/control/phase_one_builder.hpp"

namespace inlane::sim {
namespace {
// A guide line through knots 0.1 m discs wide is no longer than its lanes but for the
// spirals' bulge between knots (centimetres); 3384 builds of the a10kw study at P = 1
// were at most 3.9 m (0.44 %) longer than their lanes (knots.csv), the looping one
// 167 m (18 %).
constexpr double kMaxLengthRatio = 1.02;
constexpr double kMaxExtra_m = 5.0;
}  // namespace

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

std::string line_loops(const GuideLine& line, const std::vector<Point2>& knots) {
  const double lanes_m = polyline_length(knots);
  if (line.length() <= kMaxLengthRatio * lanes_m + kMaxExtra_m) return "";
  std::ostringstream message;
  message << "the line is " << line.length() << " m long on " << lanes_m << " m of lanes: it loops";
  return message.str();
}

GuideLineBuilder phase_one_builder(const PhaseOneOptions& options) {
  return [knot_settings = phase_one_knot_settings(options), settings = phase_one_smoother_settings(options)](
             const std::vector<Point2>& polyline, const std::optional<SmootherStartPose>& start) {
    const std::vector<Point2> knots = prepare_knots(polyline, knot_settings);
    const SmoothResult result = smooth_guide_line(knots, settings, start);
    // NotConverged still gives the least-violating line (flagged by the smoother); only
    // an input the smoother refuses leaves us without a line.
    if (result.status == SmoothStatus::ErrorInvalidInput || result.line.empty())
      throw std::runtime_error("Phase I on the lanes ahead: " + result.message);
    // ... or a line that loops between its knots (line_loops).
    const std::string loops = line_loops(result.line, knots);
    if (!loops.empty())
      throw std::runtime_error("Phase I on the lanes ahead: " + loops + " (" + to_string(result.status) + ", " +
                               result.solver_status + ")");
    return result.line;
  };
}

}  // namespace inlane::sim
