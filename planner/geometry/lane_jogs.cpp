#include "planner/geometry/lane_jogs.hpp"

#include <algorithm>
#include <cmath>

#include "planner/geometry/lane_curvature.hpp"

namespace inlane {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMerge_m = 0.05;  // lane joints repeat a point to within centimetres

double distance(const Point2& a, const Point2& b) { return std::hypot(b.x - a.x, b.y - a.y); }
double heading(const Point2& a, const Point2& b) { return std::atan2(b.y - a.y, b.x - a.x); }
double turn(double from, double to) { return std::remainder(to - from, 2.0 * kPi); }

struct Jog {
  std::size_t first = 0, last = 0;  // the jog runs from point first to point last
  double gx = 0.0, gy = 0.0;        // its chord, carried across the bridge
  double across_m = 0.0;            // the chord's part normal to the incoming heading (left > 0)
  double half_m = 0.0;              // bridge half length on either side
};

// Jogs of p (arc lengths s), in order, not overlapping.
std::vector<Jog> find_jogs(const std::vector<Point2>& p, const std::vector<double>& s, const JogBridgeOptions& o) {
  std::vector<Jog> jogs;
  for (std::size_t i = 1; i + 2 < p.size(); ++i) {
    const double in = heading(p[i - 1], p[i]);
    for (std::size_t j = i + 1; j + 1 < p.size() && j <= i + 3 && s[j] - s[i] <= o.max_jog_length_m; ++j) {
      if (std::abs(turn(in, heading(p[i], p[j]))) <= o.min_deviation_rad) continue;
      if (std::abs(turn(in, heading(p[j], p[j + 1]))) > o.max_net_turn_rad) continue;
      const double dx = p[j].x - p[i].x, dy = p[j].y - p[i].y;
      const double c = std::cos(in), sn = std::sin(in);
      const double across = -dx * sn + dy * c;
      if (std::abs(across) < o.min_offset_m) continue;
      jogs.push_back({i, j, dx, dy, across, 0.0});
      i = j;  // the outgoing heading starts at j
      break;
    }
  }
  return jogs;
}


struct Distinct {
  std::vector<Point2> p;
  std::vector<double> s;  // arc length along the input
};

Distinct distinct_points(const std::vector<Point2>& points) {
  Distinct d;
  double along = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) along += distance(points[i - 1], points[i]);
    if (!d.p.empty() && distance(d.p.back(), points[i]) < kMerge_m) {
      if (i + 1 == points.size() && d.p.size() >= 2) {  // keep the true end point
        d.p.back() = points[i];
        d.s.back() = along;
      }
      continue;
    }
    d.p.push_back(points[i]);
    d.s.push_back(along);
  }
  return d;
}

// The jogs with their bridge half lengths.
std::vector<Jog> jogs_of(const Distinct& d, const std::function<double(double)>& speed_at_mps,
                         const JogBridgeOptions& o) {
  const std::vector<double>& s = d.s;
  std::vector<Jog> jogs = find_jogs(d.p, s, o);
  for (std::size_t k = 0; k < jogs.size(); ++k) {
    Jog& jog = jogs[k];
    const double v = speed_at_mps ? std::max(0.0, speed_at_mps(0.5 * (s[jog.first] + s[jog.last]))) : 0.0;
    const double offset = std::abs(jog.across_m);
    const double length = std::max(o.min_length_m, kPi * v * std::sqrt(offset / (2.0 * o.lateral_accel_mps2)));
    // Room before and after: up to the neighbouring jogs' middles and short of the ends.
    const double before = k == 0 ? s[jog.first] - 1e-3 : 0.5 * (s[jog.first] - s[jogs[k - 1].last]);
    const double after =
        k + 1 == jogs.size() ? s.back() - s[jog.last] - 1e-3 : 0.5 * (s[jogs[k + 1].first] - s[jog.last]);
    jog.half_m = std::max(0.0, std::min({0.5 * length, before, after}));
  }
  return jogs;
}

// Spans of a and b on the union of their boundaries, kappa summed (0 outside a list).
std::vector<CurvatureSpan> add_spans(const std::vector<CurvatureSpan>& a, const std::vector<CurvatureSpan>& b) {
  if (b.empty()) return a;
  std::vector<double> cuts;
  for (const auto* list : {&a, &b})
    for (const CurvatureSpan& c : *list) {
      cuts.push_back(c.s_begin_m);
      cuts.push_back(c.s_end_m);
    }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<CurvatureSpan> out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double mid = 0.5 * (cuts[i] + cuts[i + 1]);
    const double kappa = curvature_at(a, mid) + curvature_at(b, mid);
    if (kappa != 0.0) out.push_back({cuts[i], cuts[i + 1], kappa});
  }
  return out;
}

// The polyline's curvature with each jog taken out (what follows moved back by its
// chord): the heading change across a jog stays at its first point, spread over the
// real segments either side; s' (collapsed) -> s (input) adds the jogs' lengths back.
std::vector<CurvatureSpan> collapsed_curvature(const Distinct& d, const std::vector<Jog>& jogs) {
  std::vector<Point2> collapsed;
  std::vector<double> joint_s, jog_length;  // collapsed s of each jog, its length
  double gx = 0.0, gy = 0.0, removed = 0.0;
  std::size_t k = 0;
  for (std::size_t i = 0; i < d.p.size(); ++i) {
    if (k < jogs.size() && i > jogs[k].first && i <= jogs[k].last) {
      if (i == jogs[k].last) {
        joint_s.push_back(d.s[jogs[k].first] - removed);
        jog_length.push_back(d.s[jogs[k].last] - d.s[jogs[k].first]);
        removed += jog_length.back();
        gx += jogs[k].gx;
        gy += jogs[k].gy;
        ++k;
      }
      continue;
    }
    collapsed.push_back({d.p[i].x - gx, d.p[i].y - gy});
  }
  const auto to_input = [&](double s_collapsed) {
    double s = s_collapsed;
    for (std::size_t j = 0; j < joint_s.size() && joint_s[j] < s_collapsed; ++j) s += jog_length[j];
    return s;
  };
  std::vector<CurvatureSpan> spans = polyline_curvature(collapsed, kMerge_m, 0.0);
  for (CurvatureSpan& c : spans) {
    c.s_begin_m = to_input(c.s_begin_m);
    c.s_end_m = to_input(c.s_end_m);
  }
  return spans;
}

// The cosine S of each bridge: y = g sigma(x), kappa = g (pi / L)^2 / 2 cos(pi x / L),
// L = 2h, x over h before the jog and h after it, in pieces of about 1 m.
std::vector<CurvatureSpan> bridge_curvature(const Distinct& d, const std::vector<Jog>& jogs) {
  std::vector<CurvatureSpan> spans;
  for (const Jog& jog : jogs) {
    const double h = jog.half_m;
    if (h <= 0.0) continue;
    const int pieces = std::max(2, static_cast<int>(std::ceil(h)));
    const double length = 2.0 * h;
    for (int side = 0; side < 2; ++side)
      for (int q = 0; q < pieces; ++q) {
        const double x0 = side * h + h * q / pieces, x1 = side * h + h * (q + 1) / pieces;
        const double kappa =
            jog.across_m * 0.5 * (kPi / length) * (kPi / length) * std::cos(kPi * 0.5 * (x0 + x1) / length);
        const double s0 = side == 0 ? d.s[jog.first] - h : d.s[jog.last] - h;
        spans.push_back({s0 + x0, s0 + x1, kappa});
      }
  }
  return spans;
}

}  // namespace

std::vector<CurvatureSpan> lane_curvature_across_jogs(const std::vector<Point2>& points,
                                                      const std::function<double(double)>& speed_at_mps,
                                                      const JogBridgeOptions& o) {
  const Distinct d = distinct_points(points);
  const std::vector<Jog> jogs = jogs_of(d, speed_at_mps, o);
  if (jogs.empty()) return polyline_curvature(points, kMerge_m, 0.0);
  return add_spans(collapsed_curvature(d, jogs), bridge_curvature(d, jogs));
}

BridgedPolyline bridge_jogs(const std::vector<Point2>& points, const std::function<double(double)>& speed_at_mps,
                            const JogBridgeOptions& o) {
  const Distinct d = distinct_points(points);
  const std::vector<Point2>& p = d.p;
  const std::vector<double>& s = d.s;
  const std::vector<Jog> jogs = jogs_of(d, speed_at_mps, o);

  BridgedPolyline out;
  out.jogs = static_cast<int>(jogs.size());
  const auto emit = [&](const Point2& q, double source) {
    if (!out.points.empty() && source <= out.source_s.back()) return;
    out.s.push_back(out.points.empty() ? 0.0 : out.s.back() + distance(out.points.back(), q));
    out.points.push_back(q);
    out.source_s.push_back(source);
  };
  // The input's point at arc length t (on a jog's ends exactly its end points).
  const auto at = [&](double t) {
    std::size_t i = std::upper_bound(s.begin(), s.end(), t) - s.begin();
    i = std::clamp<std::size_t>(i, 1, p.size() - 1) - 1;
    const double l = s[i + 1] - s[i];
    const double f = l > 0.0 ? std::clamp((t - s[i]) / l, 0.0, 1.0) : 0.0;
    return Point2{p[i].x + f * (p[i + 1].x - p[i].x), p[i].y + f * (p[i + 1].y - p[i].y)};
  };
  // Arc lengths in [from, to]: every sample_m or less, and the input's vertices.
  const auto targets = [&](double from, double to) {
    std::vector<double> t;
    const int pieces = std::max(2, static_cast<int>(std::ceil((to - from) / o.sample_m)));
    for (int k = 0; k <= pieces; ++k) t.push_back(from + (to - from) * k / pieces);
    for (const double v : s)
      if (v > from && v < to) t.push_back(v);
    std::sort(t.begin(), t.end());
    return t;
  };
  std::size_t i = 0;
  for (const Jog& jog : jogs) {
    const double h = jog.half_m;
    for (; i < p.size() && s[i] < s[jog.first] - h; ++i) emit(p[i], s[i]);
    if (h <= 0.0) continue;
    // The cosine step sigma(x), x over [0, 2h]: h before the jog, h after it (the jog
    // itself takes no length); the points before move by sigma g, those after by
    // (sigma - 1) g, so both meet halfway across the jog.
    const auto sigma = [&](double x) { return 0.5 * (1.0 - std::cos(kPi * x / (2.0 * h))); };
    for (const double t : targets(s[jog.first] - h, s[jog.first])) {
      const Point2 q = at(t);
      const double w = sigma(t - (s[jog.first] - h));
      emit({q.x + w * jog.gx, q.y + w * jog.gy}, t);
    }
    for (const double t : targets(s[jog.last], s[jog.last] + h)) {
      const Point2 q = at(t);
      const double w = sigma(h + t - s[jog.last]) - 1.0;
      emit({q.x + w * jog.gx, q.y + w * jog.gy}, t);
    }
    while (i < p.size() && s[i] <= s[jog.last] + h) ++i;
  }
  for (; i < p.size(); ++i) emit(p[i], s[i]);
  return out;
}

double source_s_at(const BridgedPolyline& bridged, double s) {
  const std::vector<double>& b = bridged.s;
  if (b.empty()) return s;
  if (s <= b.front()) return bridged.source_s.front() + (s - b.front());
  if (s >= b.back()) return bridged.source_s.back() + (s - b.back());
  const std::size_t k = std::upper_bound(b.begin(), b.end(), s) - b.begin();
  const double f = b[k] > b[k - 1] ? (s - b[k - 1]) / (b[k] - b[k - 1]) : 0.0;
  return bridged.source_s[k - 1] + f * (bridged.source_s[k] - bridged.source_s[k - 1]);
}

}  // namespace inlane
