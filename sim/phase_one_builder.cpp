// Phase I for the loop: lane polyline -> knots -> smoothed guide line.
#include <stdexcept>

#include "planner/guide_line_smoother.hpp"
#include "sim/closed_loop.hpp"

namespace inlane::sim {

GuideLineBuilder phase_one_builder() {
  return [](const std::vector<Point2>& polyline) {
    const std::vector<Point2>& knots = polyline;  // TODO(knots.hpp): resample
    const SmoothResult result = smooth_guide_line(knots);
    // NotConverged still gives the least-violating line (flagged by the smoother); only
    // an input the smoother refuses leaves us without a line.
    if (result.status == SmoothStatus::ErrorInvalidInput || result.line.empty())
      throw std::runtime_error("Phase I on the lanes ahead: " + result.message);
    return result.line;
  };
}

}  // namespace inlane::sim
