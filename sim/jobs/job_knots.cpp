#include "sim/jobs/job_knots.hpp"

#include <stdexcept>

#include "sim/io/knots_csv.hpp"
#include "sim/io/number_text.hpp"

namespace inlane::sim {

std::vector<Point2> read_job_knots(const std::string& path, const KnotSettings& settings) {
  const std::vector<Point2> points = read_knots_csv(path);
  if (const std::string problem = validate_polyline(points, settings); !problem.empty())
    throw std::runtime_error(path + ": " + problem);
  const double length = polyline_length(points);
  if (!(length <= kMaxJobLength_m))
    throw std::runtime_error(path + ": the polyline is " + number_text(length) + " m long, expected at most " +
                             number_text(kMaxJobLength_m) + " m");
  std::vector<Point2> knots = prepare_knots(points, settings);
  if (knots.size() > static_cast<std::size_t>(kMaxJobKnots))
    throw std::runtime_error(path + ": " + std::to_string(knots.size()) + " knots, expected at most " +
                             std::to_string(kMaxJobKnots) + " (resample with a larger spacing, or split the road)");
  return knots;
}

}  // namespace inlane::sim
