#include "planner/geometry/lane_curvature.hpp"

#include <algorithm>
#include <cmath>

namespace inlane {
namespace {

constexpr double kPi = 3.14159265358979323846;

double distance(const Point2& a, const Point2& b) { return std::hypot(b.x - a.x, b.y - a.y); }

double heading(const Point2& a, const Point2& b) { return std::atan2(b.y - a.y, b.x - a.x); }

// Douglas-Peucker: marks in keep the points of p[first..last] farther than tolerance_m
// from the chord of the points kept around them.
void simplify(const std::vector<Point2>& p, size_t first, size_t last, double tolerance_m, std::vector<char>& keep) {
  if (last <= first + 1) return;
  const double dx = p[last].x - p[first].x, dy = p[last].y - p[first].y;
  const double chord = std::hypot(dx, dy);
  double worst = -1.0;
  size_t at = first;
  for (size_t i = first + 1; i < last; ++i) {
    const double off = chord > 0.0 ? std::abs(dx * (p[i].y - p[first].y) - dy * (p[i].x - p[first].x)) / chord
                                   : distance(p[first], p[i]);
    if (off > worst) {
      worst = off;
      at = i;
    }
  }
  if (worst <= tolerance_m) return;
  keep[at] = 1;
  simplify(p, first, at, tolerance_m, keep);
  simplify(p, at, last, tolerance_m, keep);
}

}  // namespace

std::vector<Point2> simplify_polyline(const std::vector<Point2>& points, double tolerance_m) {
  if (points.size() < 3) return points;
  std::vector<char> keep(points.size(), 0);
  keep.front() = keep.back() = 1;
  simplify(points, 0, points.size() - 1, tolerance_m, keep);
  std::vector<Point2> out;
  for (size_t i = 0; i < points.size(); ++i)
    if (keep[i]) out.push_back(points[i]);
  return out;
}

std::vector<double> vertex_turns(const std::vector<Point2>& p) {
  std::vector<double> turns(p.size(), 0.0);
  for (size_t i = 1; i + 1 < p.size(); ++i)
    turns[i] = std::remainder(heading(p[i], p[i + 1]) - heading(p[i - 1], p[i]), 2.0 * kPi);
  return turns;
}

std::vector<CurvatureSpan> polyline_curvature(const std::vector<Point2>& points, double merge_distance_m,
                                              double tolerance_m) {
  // Distinct points and their arc length along the original polyline.
  std::vector<Point2> p;
  std::vector<double> s;
  double along = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (i > 0) along += distance(points[i - 1], points[i]);
    if (!p.empty() && distance(p.back(), points[i]) < merge_distance_m) {
      if (i + 1 == points.size() && p.size() >= 2) {  // keep the true end point
        p.back() = points[i];
        s.back() = along;
      }
      continue;
    }
    p.push_back(points[i]);
    s.push_back(along);
  }
  if (p.size() >= 3) {
    std::vector<char> keep(p.size(), 0);
    keep.front() = keep.back() = 1;
    simplify(p, 0, p.size() - 1, tolerance_m, keep);
    std::vector<Point2> q;
    std::vector<double> qs;
    for (size_t i = 0; i < p.size(); ++i)
      if (keep[i]) {
        q.push_back(p[i]);
        qs.push_back(s[i]);
      }
    p.swap(q);
    s.swap(qs);
  }
  std::vector<CurvatureSpan> spans;
  if (p.size() < 3) return spans;
  const std::vector<double> turns = vertex_turns(p);
  spans.reserve(p.size() - 2);
  for (size_t i = 1; i + 1 < p.size(); ++i) {
    const double before = s[i] - s[i - 1];
    const double after = s[i + 1] - s[i];
    spans.push_back({s[i] - 0.5 * before, s[i] + 0.5 * after, turns[i] / (0.5 * (before + after))});
  }
  return spans;
}

double curvature_at(const std::vector<CurvatureSpan>& spans, double s) {
  // First span ending after s.
  const auto it = std::upper_bound(spans.begin(), spans.end(), s,
                                   [](double value, const CurvatureSpan& span) { return value < span.s_end_m; });
  if (it == spans.end() || s < it->s_begin_m) return 0.0;
  return it->kappa;
}

}  // namespace inlane
