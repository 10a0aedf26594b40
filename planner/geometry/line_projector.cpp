#include "planner/geometry/line_projector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace inlane {

LineProjector::LineProjector(const GuideLine& line, double spacing_m) {
  if (line.empty()) throw std::invalid_argument("LineProjector: the guide line is empty");
  if (!(spacing_m > 0.0) || !std::isfinite(spacing_m))
    throw std::invalid_argument("LineProjector: spacing_m must be finite and > 0");
  // The same points as GuideLine::sample(spacing_m), straight into samples_.
  const double total = line.length();
  const long count = static_cast<long>(std::floor(total / spacing_m + 1e-9));
  samples_.reserve(static_cast<std::size_t>(count) + 2);
  for (long k = 0; k <= count; ++k) add_sample(line.evaluate(std::min(total, k * spacing_m)));
  if (total - samples_.back().s > 1e-9) add_sample(line.evaluate(total));
  finish();
}

LineProjector::LineProjector(std::vector<GuidePoint> samples) {
  if (samples.size() < 2) throw std::invalid_argument("LineProjector: the guide line is empty (need >= 2 samples)");
  samples_.reserve(samples.size());
  for (const GuidePoint& p : samples) add_sample(p);
  finish();
}

void LineProjector::add_sample(const GuidePoint& p) {
  const std::size_t k = samples_.size();
  if (!std::isfinite(p.s) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta) ||
      !std::isfinite(p.kappa))
    throw std::invalid_argument("LineProjector: sample " + std::to_string(k) + " is not finite");
  if (k > 0 && !(p.s > samples_.back().s))
    throw std::invalid_argument("LineProjector: sample s must increase strictly (sample " + std::to_string(k) + ")");
  if (k > 0) spacing_m_ = std::max(spacing_m_, p.s - samples_.back().s);
  max_abs_kappa_ = std::max(max_abs_kappa_, std::abs(p.kappa));
  const double radius = std::abs(p.kappa) < 1e-12 ? 0.0 : 1.0 / std::abs(p.kappa);
  samples_.push_back({p.s, p.x, p.y, std::cos(p.theta), std::sin(p.theta), p.theta, p.kappa, radius});
}

void LineProjector::finish() {
  start_s_ = samples_.front().s;
  length_ = samples_.back().s - start_s_;
}

int LineProjector::hint_near(int hint_index, double ds_m) const {
  const int n = static_cast<int>(samples_.size());
  if (hint_index < 0 || hint_index >= n) return hint_index;
  const double steps = ds_m / spacing_m_;
  // Clamped before the cast: a hint 1e307 m away must not overflow int (UB).
  const double k = std::clamp(hint_index + steps + (steps >= 0.0 ? 0.5 : -0.5), 0.0, n - 1.0);  // inline rounding
  return static_cast<int>(k);
}

LineFoot LineProjector::project(double x, double y, int& hint_index) const {
  const int n = static_cast<int>(samples_.size());
  int k = hint_index;
  auto along = [&](int i) { return (x - samples_[i].x) * samples_[i].cos_theta + (y - samples_[i].y) * samples_[i].sin_theta; };
  if (k < 0 || k >= n) {
    // Global start: nearest of the samples kCoarseSearchStrideM apart (and the last), then the
    // walk below refines it.
    const int stride = std::max(1, static_cast<int>(kCoarseSearchStrideM / spacing_m_));
    double best = std::numeric_limits<double>::infinity();
    k = 0;  // a NaN point is never nearer than infinity: without this, samples_[-1]
    for (int i = 0;; i = std::min(i + stride, n - 1)) {
      const double dx = x - samples_[i].x;
      const double dy = y - samples_[i].y;
      const double d2 = dx * dx + dy * dy;
      if (d2 < best) {
        best = d2;
        k = i;
      }
      if (i == n - 1) break;
    }
  }
  // Walk towards the sample whose half-gaps contain the foot, in one direction only.
  double a = along(k);
  if (k + 1 < n && a > 0.5 * (samples_[k + 1].s - samples_[k].s)) {
    do {
      ++k;
      a = along(k);
    } while (k + 1 < n && a > 0.5 * (samples_[k + 1].s - samples_[k].s));
  } else {
    while (k > 0 && a < -0.5 * (samples_[k].s - samples_[k - 1].s)) {
      --k;
      a = along(k);
    }
  }
  hint_index = k;
  const Sample& p = samples_[k];
  const double b = -(x - p.x) * p.sin_theta + (y - p.y) * p.cos_theta;
  LineFoot foot;
  const bool past_start = (k == 0 && a < 0.0);
  const bool past_end = (k == n - 1 && a > 0.0);
  if (past_start || past_end || p.radius == 0.0) {
    // Straight, or past an end: offset from the tangent line.
    foot.s = p.s - start_s_ + a;
    foot.d = b;
    foot.theta = p.theta;
    foot.cos_theta = p.cos_theta;
    foot.sin_theta = p.sin_theta;
    return foot;
  }
  // Osculating circle of radius R, centre on the inside of the bend.
  const double sign = p.kappa > 0.0 ? 1.0 : -1.0;
  const double radius = p.radius;
  const double b_inside = sign * b;
  const double q = radius - b_inside;  // distance from the centre along the normal
  const double dist = std::sqrt(a * a + q * q);
  double phi = 0.0;
  double cos_phi = 0.0;
  double sin_phi = 0.0;
  if (q > 0.0 && std::abs(a) < 0.2 * q) {
    // atan series (error below x^7 / 7 < 2e-6 rad): atan2 dominated the hot path.
    const double x = a / q;
    const double x2 = x * x;
    phi = x * (1.0 - x2 * (1.0 / 3.0 - x2 * 0.2));
    const double inv = 1.0 / dist;
    cos_phi = q * inv;
    sin_phi = a * inv;
  } else {
    phi = std::atan2(a, q);
    cos_phi = std::cos(phi);
    sin_phi = std::sin(phi);
  }
  foot.s = p.s - start_s_ + radius * phi;
  foot.d = sign * (radius - dist);
  foot.theta = p.theta + sign * phi;
  // Tangent at the foot: the sample's tangent turned by sign * phi.
  foot.cos_theta = p.cos_theta * cos_phi - sign * p.sin_theta * sin_phi;
  foot.sin_theta = p.sin_theta * cos_phi + sign * p.cos_theta * sin_phi;
  return foot;
}

}  // namespace inlane
