#include "planner/geometry/guide_line.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace inlane {

namespace {

// Coarse projection samples at most this far apart (a 10 m U-turn stays unambiguous).
constexpr double kProjectionSampleSpacing = 1.0;

void require_finite(double value, const std::string& field) {
  if (!std::isfinite(value)) throw std::invalid_argument("GuideLine: " + field + " is not finite");
}

}  // namespace

GuideLine::GuideLine(std::vector<GuideKnot> knots, std::vector<double> segment_lengths)
    : knots_(std::move(knots)) {
  if (knots_.size() < 2)
    throw std::invalid_argument("GuideLine: need at least 2 knots, got " + std::to_string(knots_.size()));
  if (segment_lengths.size() + 1 != knots_.size())
    throw std::invalid_argument("GuideLine: segment_lengths has " + std::to_string(segment_lengths.size()) +
                                " entries, expected knots - 1 = " + std::to_string(knots_.size() - 1));
  for (std::size_t i = 0; i < knots_.size(); ++i) {
    const std::string name = "knot " + std::to_string(i) + " ";
    require_finite(knots_[i].x, name + "x");
    require_finite(knots_[i].y, name + "y");
    require_finite(knots_[i].theta, name + "theta");
    require_finite(knots_[i].kappa, name + "kappa");
    require_finite(knots_[i].dkappa, name + "dkappa");
  }
  knot_s_.assign(1, 0.0);
  for (std::size_t i = 0; i < segment_lengths.size(); ++i) {
    const double ds = segment_lengths[i];
    if (!std::isfinite(ds) || !(ds > 0.0))
      throw std::invalid_argument("GuideLine: segment_lengths[" + std::to_string(i) + "] must be finite and > 0, got " +
                                  std::to_string(ds));
    const GuideKnot& a = knots_[i];
    const GuideKnot& b = knots_[i + 1];
    segments_.emplace_back(SpiralEnd{a.theta, a.kappa, a.dkappa}, SpiralEnd{b.theta, b.kappa, b.dkappa}, ds);
    knot_s_.push_back(knot_s_.back() + ds);
  }
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const double ds = segments_[i].length();
    const int pieces = std::max(2, static_cast<int>(std::ceil(ds / kProjectionSampleSpacing)));
    for (int k = 0; k < pieces; ++k) {
      const double local = ds * k / pieces;
      const auto [dx, dy] = segments_[i].displacement(local);
      sample_s_.push_back(knot_s_[i] + local);
      sample_x_.push_back(knots_[i].x + dx);
      sample_y_.push_back(knots_[i].y + dy);
    }
  }
  const auto [dx, dy] = segments_.back().displacement(segments_.back().length());
  sample_s_.push_back(knot_s_.back());
  sample_x_.push_back(knots_[segments_.size() - 1].x + dx);
  sample_y_.push_back(knots_[segments_.size() - 1].y + dy);
}

double GuideLine::length() const { return knot_s_.empty() ? 0.0 : knot_s_.back(); }

int GuideLine::segment_index(double s) const {
  // The segment that starts at or before s; a knot belongs to the segment it starts.
  const auto it = std::upper_bound(knot_s_.begin(), knot_s_.end(), s);
  const int index = static_cast<int>(it - knot_s_.begin()) - 1;
  return std::clamp(index, 0, static_cast<int>(segments_.size()) - 1);
}

GuidePoint GuideLine::evaluate(double s) const {
  if (segments_.empty()) throw std::logic_error("GuideLine::evaluate on an empty guide line");
  s = std::clamp(s, 0.0, length());
  const int i = segment_index(s);
  const QuinticSpiral& spiral = segments_[i];
  const double local = s - knot_s_[i];
  const auto [dx, dy] = spiral.displacement(local);
  GuidePoint point;
  point.s = s;
  point.x = knots_[i].x + dx;
  point.y = knots_[i].y + dy;
  point.theta = spiral.theta(local);
  point.kappa = spiral.kappa(local);
  point.dkappa = spiral.dkappa(local);
  return point;
}

CurvatureJet GuideLine::curvature(double s) const {
  if (segments_.empty()) throw std::logic_error("GuideLine::curvature on an empty guide line");
  s = std::clamp(s, 0.0, length());
  const int i = segment_index(s);
  const double local = s - knot_s_[i];
  const QuinticSpiral& spiral = segments_[i];
  return {spiral.kappa(local), spiral.dkappa(local), spiral.d2kappa(local)};
}

FrenetPoint GuideLine::project(double x, double y, std::optional<double> hint_s) const {
  if (hint_s) return project(x, y, *hint_s, kDefaultProjectionWindowS);
  if (segments_.empty()) throw std::logic_error("GuideLine::project on an empty guide line");
  return project_in_range(x, y, 0.0, length());
}

FrenetPoint GuideLine::project(double x, double y, double hint_s, double window_s) const {
  if (segments_.empty()) throw std::logic_error("GuideLine::project on an empty guide line");
  if (!std::isfinite(hint_s) || !(window_s >= 0.0))
    throw std::invalid_argument("GuideLine::project: hint_s must be finite and window_s >= 0");
  const double centre = std::clamp(hint_s, 0.0, length());
  return project_in_range(x, y, std::max(0.0, centre - window_s), std::min(length(), centre + window_s));
}

FrenetPoint GuideLine::project_in_range(double x, double y, double s_min, double s_max) const {
  if (!std::isfinite(x) || !std::isfinite(y)) throw std::invalid_argument("GuideLine::project: x, y must be finite");
  // Coarse stage: nearest sample in range, plus the range's own ends.
  const auto first = std::lower_bound(sample_s_.begin(), sample_s_.end(), s_min) - sample_s_.begin();
  const auto last = std::upper_bound(sample_s_.begin(), sample_s_.end(), s_max) - sample_s_.begin();
  auto distance2 = [&](double s) {
    const GuidePoint p = evaluate(s);
    return (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y);
  };
  double best_s = s_min;
  double best_d2 = distance2(s_min);
  const double end_d2 = distance2(s_max);
  if (end_d2 < best_d2) {
    best_s = s_max;
    best_d2 = end_d2;
  }
  for (auto k = first; k < last; ++k) {
    const double d2 = (sample_x_[k] - x) * (sample_x_[k] - x) + (sample_y_[k] - y) * (sample_y_[k] - y);
    if (d2 < best_d2) {
      best_d2 = d2;
      best_s = sample_s_[k];
    }
  }
  // Fine stage: safeguarded Newton on the tangential offset g(s) = (q - p(s)) . t(s),
  // whose root is the foot point; g'(s) = -(1 - kappa d). Bracket: neighbouring samples.
  const auto at = std::lower_bound(sample_s_.begin(), sample_s_.end(), best_s) - sample_s_.begin();
  double lo = std::max(s_min, at > 0 ? sample_s_[at - 1] : 0.0);
  double hi = std::min(s_max, at + 1 < static_cast<long>(sample_s_.size()) ? sample_s_[at + 1] : length());
  lo = std::min(lo, best_s);
  hi = std::max(hi, best_s);
  double s = best_s;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const GuidePoint p = evaluate(s);
    const double ex = x - p.x;
    const double ey = y - p.y;
    const double c = std::cos(p.theta);
    const double sn = std::sin(p.theta);
    const double g = ex * c + ey * sn;
    const double d = -ex * sn + ey * c;
    if (g > 0.0) lo = s; else hi = s;
    const double slope = 1.0 - p.kappa * d;
    double next = slope > 0.1 ? s + g / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - s) < 1e-10 || hi - lo < 1e-10) {
      s = next;
      break;
    }
    s = next;
  }
  s = std::clamp(s, s_min, s_max);
  if (distance2(s) > best_d2) s = best_s;  // never worse than the coarse stage
  const GuidePoint p = evaluate(s);
  return {s, -(x - p.x) * std::sin(p.theta) + (y - p.y) * std::cos(p.theta)};
}

std::vector<GuidePoint> GuideLine::sample(double step_m) const {
  if (!(step_m > 0.0) || !std::isfinite(step_m))
    throw std::invalid_argument("GuideLine::sample: step_m must be finite and > 0");
  std::vector<GuidePoint> points;
  const double total = length();
  const long count = static_cast<long>(std::floor(total / step_m + 1e-9));
  for (long k = 0; k <= count; ++k) points.push_back(evaluate(std::min(total, k * step_m)));
  if (total - points.back().s > 1e-9) points.push_back(evaluate(total));
  return points;
}

double GuideLine::max_joint_gap() const {
  double gap = 0.0;
  for (std::size_t i = 0; i + 1 < knots_.size(); ++i) {
    const auto [dx, dy] = segments_[i].displacement(segments_[i].length());
    gap = std::max(gap, std::hypot(knots_[i].x + dx - knots_[i + 1].x, knots_[i].y + dy - knots_[i + 1].y));
  }
  return gap;
}

}  // namespace inlane
