// Phase I for the loop: lane polyline -> knots -> smoothed guide line.
#include <stdexcept>

#include <cmath>
#include <cstdlib>

#include "planner/guide_line_smoother.hpp"
#include "sim/closed_loop.hpp"
#include "sim/polyline.hpp"

namespace inlane::sim {
namespace {

// Bridge until planner/knots.hpp lands: knots evenly spaced in arc length.
std::vector<Point2> even_knots(const std::vector<Point2>& polyline, double spacing_m) {
  const Polyline line(polyline);
  std::vector<Point2> knots;
  const int n = std::max(1, static_cast<int>(std::ceil(line.length() / spacing_m)));
  for (int i = 0; i <= n; ++i) knots.push_back(line.point_at(line.length() * i / n));
  return knots;
}

}  // namespace

GuideLineBuilder phase_one_builder() {
  return [](const std::vector<Point2>& polyline) {
    const char* spacing = std::getenv("INLANE_KNOT_SPACING");
    const std::vector<Point2> knots = even_knots(polyline, spacing ? std::atof(spacing) : 4.0);
    const SmoothResult result = smooth_guide_line(knots);
    // NotConverged still gives the least-violating line (flagged by the smoother); only
    // an input the smoother refuses leaves us without a line.
    if (result.status == SmoothStatus::ErrorInvalidInput || result.line.empty())
      throw std::runtime_error("Phase I on the lanes ahead: " + result.message);
    return result.line;
  };
}

}  // namespace inlane::sim
