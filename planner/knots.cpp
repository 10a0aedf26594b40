#include "planner/knots.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace inlane {

namespace {

constexpr double kPi = 3.14159265358979323846;

double distance(const Point2& a, const Point2& b) { return std::hypot(b.x - a.x, b.y - a.y); }

// Absolute heading change at vertex i (between segments i-1 -> i and i -> i+1).
double turn_at(const std::vector<Point2>& p, std::size_t i) {
  const double in = std::atan2(p[i].y - p[i - 1].y, p[i].x - p[i - 1].x);
  const double out = std::atan2(p[i + 1].y - p[i].y, p[i + 1].x - p[i].x);
  return std::abs(std::remainder(out - in, 2.0 * kPi));
}

// Points evenly spaced in arc length along p[first..last], count pieces, excluding the
// last point (the next span starts there).
void resample_span(const std::vector<Point2>& p, std::size_t first, std::size_t last, int pieces,
                   std::vector<Point2>& out) {
  double span = 0.0;
  for (std::size_t i = first; i < last; ++i) span += distance(p[i], p[i + 1]);
  std::size_t segment = first;
  double segment_start_s = 0.0;
  for (int k = 0; k < pieces; ++k) {
    const double target = span * k / pieces;
    while (segment + 1 < last && segment_start_s + distance(p[segment], p[segment + 1]) < target) {
      segment_start_s += distance(p[segment], p[segment + 1]);
      ++segment;
    }
    const double length = distance(p[segment], p[segment + 1]);
    const double t = length > 0.0 ? std::min(1.0, (target - segment_start_s) / length) : 0.0;
    out.push_back({p[segment].x + t * (p[segment + 1].x - p[segment].x),
                   p[segment].y + t * (p[segment + 1].y - p[segment].y)});
  }
}

}  // namespace

double polyline_length(const std::vector<Point2>& points) {
  double total = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) total += distance(points[i - 1], points[i]);
  return total;
}

std::vector<Point2> merge_duplicates(const std::vector<Point2>& points, double merge_distance_m) {
  std::vector<Point2> merged;
  for (const Point2& p : points)
    if (merged.empty() || distance(merged.back(), p) >= merge_distance_m) merged.push_back(p);
  // Keep the true end point when the last ones were merged into their predecessor.
  if (merged.size() >= 2 && !points.empty() && distance(merged.back(), points.back()) > 0.0 &&
      distance(merged[merged.size() - 2], points.back()) >= merge_distance_m)
    merged.back() = points.back();
  return merged;
}

std::string validate_polyline(const std::vector<Point2>& points, const KnotSettings& settings) {
  std::ostringstream why;
  if (settings.spacing_m && (!std::isfinite(*settings.spacing_m) || !(*settings.spacing_m > 0.0))) {
    why << "spacing must be finite and > 0, got " << *settings.spacing_m;
    return why.str();
  }
  if (!(settings.merge_distance_m >= 0.0) || !std::isfinite(settings.merge_distance_m)) {
    why << "merge_distance_m must be finite and >= 0, got " << settings.merge_distance_m;
    return why.str();
  }
  if (!(settings.corner_angle_rad > 0.0)) {
    why << "corner_angle_rad must be > 0, got " << settings.corner_angle_rad;
    return why.str();
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y)) {
      why << "point " << i << ": x and y must be finite, got (" << points[i].x << ", " << points[i].y << ")";
      return why.str();
    }
  }
  const std::vector<Point2> merged = merge_duplicates(points, settings.merge_distance_m);
  if (merged.size() < 2) {
    why << "need at least 2 distinct points, got " << merged.size() << " (of " << points.size()
        << " given; the line has zero length)";
    return why.str();
  }
  return {};
}

std::vector<Point2> prepare_knots(const std::vector<Point2>& points, const KnotSettings& settings) {
  const std::string problem = validate_polyline(points, settings);
  if (!problem.empty()) throw std::invalid_argument(problem);
  const std::vector<Point2> p = merge_duplicates(points, settings.merge_distance_m);
  if (!settings.spacing_m) return p;

  std::vector<std::size_t> anchors = {0};
  for (std::size_t i = 1; i + 1 < p.size(); ++i)
    if (turn_at(p, i) > settings.corner_angle_rad) anchors.push_back(i);
  anchors.push_back(p.size() - 1);

  std::vector<Point2> knots;
  for (std::size_t a = 0; a + 1 < anchors.size(); ++a) {
    double span = 0.0;
    for (std::size_t i = anchors[a]; i < anchors[a + 1]; ++i) span += distance(p[i], p[i + 1]);
    const int pieces = std::max(1, static_cast<int>(std::lround(span / *settings.spacing_m)));
    resample_span(p, anchors[a], anchors[a + 1], pieces, knots);
  }
  knots.push_back(p.back());
  return knots;
}

}  // namespace inlane
