#include "planner/geometry/knots.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "planner/geometry/lane_curvature.hpp"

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

// Points at the increasing arc lengths `targets` (from p[first]) along p[first..last].
void points_at(const std::vector<Point2>& p, std::size_t first, std::size_t last, const std::vector<double>& targets,
               std::vector<Point2>& out) {
  std::size_t segment = first;
  double segment_start_s = 0.0;
  for (const double target : targets) {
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

double span_length(const std::vector<Point2>& p, std::size_t first, std::size_t last) {
  double span = 0.0;
  for (std::size_t i = first; i < last; ++i) span += distance(p[i], p[i + 1]);
  return span;
}

// Points evenly spaced in arc length along p[first..last], count pieces, excluding the
// last point (the next span starts there).
void resample_span(const std::vector<Point2>& p, std::size_t first, std::size_t last, int pieces,
                   std::vector<Point2>& out) {
  const double span = span_length(p, first, last);
  std::vector<double> targets;
  for (int k = 0; k < pieces; ++k) targets.push_back(span * k / pieces);
  points_at(p, first, last, targets, out);
}

// Arc lengths of p's points.
std::vector<double> arc_lengths(const std::vector<Point2>& p) {
  std::vector<double> s(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + distance(p[i - 1], p[i]);
  return s;
}

// x as an index within [lo, hi] (NaN: lo), clamped while still a double.
int grid_index(double x, int lo, int hi) {
  return std::isnan(x) ? lo : static_cast<int>(std::clamp(x, static_cast<double>(lo), static_cast<double>(hi)));
}

// Knots along p[first..last] (excluding the last point) with local spacing
// h(s) = clamp(max_turn / kappa_w(s), min_spacing, spacing), kappa_w the largest |kappa|
// of the polyline within spacing / 2: the density 1/h is integrated on a fine grid and
// the knots put at equal steps of it (an integer count). Constant h gives evenly spaced
// knots, as resample_span does.
void resample_by_curvature(const std::vector<Point2>& p, const std::vector<double>& s,
                           const std::vector<CurvatureSpan>& curvature, std::size_t first, std::size_t last,
                           const KnotSettings& settings, std::vector<Point2>& out) {
  const double spacing = *settings.spacing_m;
  const double span = s[last] - s[first];
  const int cells = std::max(1, static_cast<int>(std::ceil(span / 0.25)));
  const double g = span / cells;
  std::vector<double> kappa(cells + 1, 0.0);
  const double reach = 0.5 * spacing;
  for (const CurvatureSpan& c : curvature) {
    // Clamped before the cast: a span 1e20 m off this piece overflowed int (UBSan,
    // fuzz_phase_one's corpus replayed under ASan + UBSan).
    const int lo = grid_index(std::ceil((c.s_begin_m - reach - s[first]) / g), 0, cells + 1);
    const int hi = grid_index(std::floor((c.s_end_m + reach - s[first]) / g), -1, cells);
    for (int j = lo; j <= hi; ++j) kappa[j] = std::max(kappa[j], std::abs(c.kappa));
  }
  const auto density = [&](int j) {
    const double h = kappa[j] > 0.0 ? *settings.max_turn_per_knot_rad / kappa[j] : spacing;
    return 1.0 / std::clamp(h, std::min(settings.min_spacing_m, spacing), spacing);
  };
  std::vector<double> cumulative(cells + 1, 0.0);  // trapezoidal integral of 1/h
  for (int j = 1; j <= cells; ++j) cumulative[j] = cumulative[j - 1] + 0.5 * g * (density(j - 1) + density(j));
  const int pieces = std::max(1, static_cast<int>(std::lround(cumulative.back())));
  std::vector<double> targets;
  int j = 0;
  for (int k = 0; k < pieces; ++k) {
    const double want = cumulative.back() * k / pieces;
    while (j + 1 < cells && cumulative[j + 1] < want) ++j;
    const double step = cumulative[j + 1] - cumulative[j];
    const double f = step > 0.0 ? std::clamp((want - cumulative[j]) / step, 0.0, 1.0) : 0.0;
    targets.push_back((j + f) * g);
  }
  points_at(p, first, last, targets, out);
}

// Signed curvature of the circle through a, b, c (0 when they are colinear).
double circle_curvature(const Point2& a, const Point2& b, const Point2& c) {
  const double cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
  const double denominator = distance(a, b) * distance(b, c) * distance(a, c);
  return denominator > 0.0 ? 2.0 * cross / denominator : 0.0;
}

// The point at fraction t of the arc that leaves a at heading h0 and reaches the end of
// chord c_m after turning by 2 delta (a circle arc; the chord itself when delta = 0).
Point2 arc_point(const Point2& a, double h0, double delta, double chord_m, double t) {
  const double turn = 2.0 * delta * t;  // heading change up to t
  const double length = std::abs(delta) > 1e-12 ? chord_m * delta / std::sin(delta) : chord_m;
  const double run = length * t;
  const double half = 0.5 * turn;
  const double sinc = std::abs(half) > 1e-12 ? std::sin(half) / half : 1.0;
  return {a.x + run * sinc * std::cos(h0 + half), a.y + run * sinc * std::sin(h0 + half)};
}

}  // namespace

// Merged duplicates, then without backtracks (which can leave new duplicates).
static std::vector<Point2> distinct_points(const std::vector<Point2>& points, const KnotSettings& settings) {
  std::vector<Point2> p = merge_duplicates(points, settings.merge_distance_m);
  if (settings.max_backtrack_m <= 0.0) return p;
  return merge_duplicates(drop_backtracks(p, settings.max_backtrack_m), settings.merge_distance_m);
}

std::vector<Point2> refine_coarse_arcs(const std::vector<Point2>& p, double max_piece_turn_rad, double max_piece_m) {
  // A vertex "turns" above this; an arc's segment is refined only when it would leave the
  // chord by more than kMinSagitta_m, and when both ends agree it is an arc (their half
  // turns within a factor of 2) of at most kMaxHalfTurn_rad each side.
  constexpr double kTurnEps_rad = 0.01, kMinSagitta_m = 0.02, kMaxHalfTurn_rad = 0.8;
  const std::size_t n = p.size();
  if (n < 4 || !(max_piece_turn_rad > 0.0)) return p;
  const std::vector<double> turn = vertex_turns(p);
  const auto turning = [&](std::size_t i) { return i > 0 && i + 1 < n && std::abs(turn[i]) > kTurnEps_rad; };
  const auto heading = [&](std::size_t i) { return std::atan2(p[i + 1].y - p[i].y, p[i + 1].x - p[i].x); };
  // Tangent at each turning vertex: along a straight neighbour (the arc starts or ends
  // there), else the circle's through the vertex and its neighbours.
  std::vector<double> tangent(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (!turning(i)) continue;
    // (The polyline's own ends count as straight: lanes start and end at junctions.)
    const bool straight_before = !turning(i - 1);
    const bool straight_after = !turning(i + 1);
    if (straight_before) {
      tangent[i] = heading(i - 1);
    } else if (straight_after) {
      tangent[i] = heading(i);
    } else {
      const double k = circle_curvature(p[i - 1], p[i], p[i + 1]);
      tangent[i] = heading(i - 1) + std::asin(std::clamp(0.5 * k * distance(p[i - 1], p[i]), -1.0, 1.0));
    }
  }
  std::vector<Point2> out = {p.front()};
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double chord = distance(p[i], p[i + 1]);
    const double delta1 = std::remainder(heading(i) - tangent[i], 2.0 * kPi);      // at p[i]
    const double delta2 = std::remainder(tangent[i + 1] - heading(i), 2.0 * kPi);  // at p[i+1]
    const double big = std::max(std::abs(delta1), std::abs(delta2));
    const bool arc = turning(i) && turning(i + 1) && turn[i] * turn[i + 1] > 0.0 && delta1 * turn[i] > 0.0 &&
                     delta2 * turn[i] > 0.0 && big <= kMaxHalfTurn_rad &&
                     std::min(std::abs(delta1), std::abs(delta2)) >= 0.5 * big && 0.25 * chord * big > kMinSagitta_m;
    if (arc) {
      const double by_turn = std::ceil((std::abs(delta1) + std::abs(delta2)) / max_piece_turn_rad);
      const double by_length = max_piece_m > 0.0 ? std::ceil(chord / max_piece_m) : 1.0;
      const int pieces = static_cast<int>(std::min(1e4, std::max(by_turn, by_length)));
      for (int j = 1; j < pieces; ++j) {
        const double t = static_cast<double>(j) / pieces;
        const Point2 c1 = arc_point(p[i], tangent[i], delta1, chord, t);
        const Point2 c2 = arc_point(p[i], heading(i) - delta2, delta2, chord, t);
        const double w = std::pow(std::cos(0.5 * kPi * t), 2);
        out.push_back({w * c1.x + (1.0 - w) * c2.x, w * c1.y + (1.0 - w) * c2.y});
      }
    }
    out.push_back(p[i + 1]);
  }
  return out;
}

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

std::vector<Point2> drop_backtracks(const std::vector<Point2>& points, double max_backtrack_m) {
  std::vector<Point2> out;
  for (const Point2& q : points) {
    while (out.size() >= 2) {
      const Point2& a = out[out.size() - 2];
      const Point2& b = out.back();
      const double dot = (b.x - a.x) * (q.x - b.x) + (b.y - a.y) * (q.y - b.y);
      if (dot >= 0.0 || std::min(distance(a, b), distance(b, q)) >= max_backtrack_m) break;
      out.pop_back();  // b reverses the line next to a short segment
    }
    out.push_back(q);
  }
  return out;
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
  if (settings.max_turn_per_knot_rad &&
      (!(*settings.max_turn_per_knot_rad > 0.0) || !std::isfinite(*settings.max_turn_per_knot_rad))) {
    why << "max_turn_per_knot_rad must be finite and > 0, got " << *settings.max_turn_per_knot_rad;
    return why.str();
  }
  if (!(settings.min_spacing_m > 0.0) || !std::isfinite(settings.min_spacing_m)) {
    why << "min_spacing_m must be finite and > 0, got " << settings.min_spacing_m;
    return why.str();
  }
  if (!(settings.max_backtrack_m >= 0.0) || !std::isfinite(settings.max_backtrack_m)) {
    why << "max_backtrack_m must be finite and >= 0, got " << settings.max_backtrack_m;
    return why.str();
  }
  if (!(settings.corner_angle_rad > 0.0)) {
    why << "corner_angle_rad must be > 0, got " << settings.corner_angle_rad;
    return why.str();
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y) || std::abs(points[i].x) > kMaxCoordinateM ||
        std::abs(points[i].y) > kMaxCoordinateM) {
      why << "point " << i << ": x and y must be finite and at most " << kMaxCoordinateM << " m in magnitude, got ("
          << points[i].x << ", " << points[i].y << ")";
      return why.str();
    }
  }
  const std::vector<Point2> merged = distinct_points(points, settings);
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
  std::vector<Point2> p = distinct_points(points, settings);
  if (!settings.spacing_m) return p;
  if (settings.round_coarse_arcs) p = refine_coarse_arcs(p);
  std::vector<double> s;
  std::vector<CurvatureSpan> curvature;
  if (settings.max_turn_per_knot_rad) {
    s = arc_lengths(p);
    curvature = polyline_curvature(p);
  }

  // A corner closer than min_spacing_m to either end is chorded over, not kept: a path
  // cut 0.25 m past a lane joint that turns 36 degrees (a10kw pre578's third build at
  // P = 1) ended in a 0.25 m knot interval that Phase I (0.1 m discs, C2 spirals) could
  // only close with kappa of order 1/m; the stagewise solver and Ipopt stalled and the
  // retry's "acceptable" point looped all along the 940 m line (kappa 0.5 on straights).
  const std::vector<double> along = arc_lengths(p);
  const double end_margin = std::min(settings.min_spacing_m, *settings.spacing_m);
  std::vector<std::size_t> anchors = {0};
  for (std::size_t i = 1; i + 1 < p.size(); ++i)
    if (turn_at(p, i) > settings.corner_angle_rad && along[i] >= end_margin && along.back() - along[i] >= end_margin)
      anchors.push_back(i);
  anchors.push_back(p.size() - 1);

  std::vector<Point2> knots;
  for (std::size_t a = 0; a + 1 < anchors.size(); ++a) {
    if (settings.max_turn_per_knot_rad) {
      resample_by_curvature(p, s, curvature, anchors[a], anchors[a + 1], settings, knots);
      continue;
    }
    const double span = span_length(p, anchors[a], anchors[a + 1]);
    const int pieces = std::max(1, static_cast<int>(std::lround(span / *settings.spacing_m)));
    resample_span(p, anchors[a], anchors[a + 1], pieces, knots);
  }
  knots.push_back(p.back());
  return knots;
}

}  // namespace inlane
