#include "planner/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace inlane {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Boundary points of a footprint are at most this far apart along its edges, so that
// its Frenet image stays close to a polygon on bends of a few metres' radius.
constexpr double kMaxEdgeStepM = 1.0;
constexpr int kMaxPiecesPerEdge = 16;
constexpr double kCoarseStrideM = LineProjector::kCoarseSearchStrideM;

double wrap_angle(double a) {  // to (-pi, pi]
  if (a > -kPi && a <= kPi) return a;  // the usual case, without fmod
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

}  // namespace

std::array<std::array<double, 2>, 4> OrientedBox::corners() const {
  const double c = std::cos(heading);
  const double s = std::sin(heading);
  const double hl = 0.5 * length;
  const double hw = 0.5 * width;
  auto at = [&](double along, double left) {
    return std::array<double, 2>{cx + along * c - left * s, cy + along * s + left * c};
  };
  return {at(hl, hw), at(-hl, hw), at(-hl, -hw), at(hl, -hw)};
}

std::optional<VehicleSnapshot> snapshot_at(const PredictedVehicle& vehicle, double t_s,
                                           std::size_t& cursor) {
  const auto& poses = vehicle.poses;
  if (poses.empty() || !std::isfinite(t_s)) return std::nullopt;
  constexpr double kTimeEpsS = 1e-9;
  if (t_s < poses.front().t_s - kTimeEpsS || t_s > poses.back().t_s + kTimeEpsS) return std::nullopt;
  VehicleSnapshot out;
  out.box.length = vehicle.length;
  out.box.width = vehicle.width;
  if (poses.size() == 1) {
    out.box.cx = poses[0].x;
    out.box.cy = poses[0].y;
    out.box.heading = poses[0].heading;
    return out;
  }
  if (cursor + 1 >= poses.size() || poses[cursor].t_s > t_s) {
    auto it = std::upper_bound(poses.begin(), poses.end(), t_s,
                               [](double t, const PredictedPose& p) { return t < p.t_s; });
    cursor = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - poses.begin()) - 1));
  }
  while (cursor + 2 < poses.size() && poses[cursor + 1].t_s <= t_s) ++cursor;
  if (cursor + 1 >= poses.size()) cursor = poses.size() - 2;
  const PredictedPose& a = poses[cursor];
  const PredictedPose& b = poses[cursor + 1];
  const double dt = b.t_s - a.t_s;
  const double alpha = std::clamp((t_s - a.t_s) / dt, 0.0, 1.0);
  out.box.cx = a.x + alpha * (b.x - a.x);
  out.box.cy = a.y + alpha * (b.y - a.y);
  out.box.heading = wrap_angle(a.heading + alpha * wrap_angle(b.heading - a.heading));
  out.vx = (b.x - a.x) / dt;
  out.vy = (b.y - a.y) / dt;
  return out;
}

std::optional<VehicleSnapshot> snapshot_at(const PredictedVehicle& vehicle, double t_s) {
  std::size_t cursor = 0;
  return snapshot_at(vehicle, t_s, cursor);
}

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
  const int k = hint_index + static_cast<int>(steps + (steps >= 0.0 ? 0.5 : -0.5));  // inline rounding
  return std::clamp(k, 0, n - 1);
}

LineFoot LineProjector::project(double x, double y, int& hint_index) const {
  const int n = static_cast<int>(samples_.size());
  int k = hint_index;
  auto along = [&](int i) { return (x - samples_[i].x) * samples_[i].cos_theta + (y - samples_[i].y) * samples_[i].sin_theta; };
  if (k < 0 || k >= n) {
    // Global start: nearest of the samples kCoarseStrideM apart (and the last), then the
    // walk below refines it.
    const int stride = std::max(1, static_cast<int>(kCoarseStrideM / spacing_m_));
    double best = std::numeric_limits<double>::infinity();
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

std::optional<BlockedInterval> project_footprint(const LineProjector& projector,
                                                 const OrientedBox& box,
                                                 const FootprintProjectionOptions& options,
                                                 int& hint_index, BoxFoot* foot) {
  const LineFoot centre = projector.project(box.cx, box.cy, hint_index);
  const double ch = std::cos(box.heading);
  const double sh = std::sin(box.heading);
  // Relative heading (box minus line) by the angle-difference identities.
  const double cos_rel = ch * centre.cos_theta + sh * centre.sin_theta;
  const double sin_rel = sh * centre.cos_theta - ch * centre.sin_theta;
  if (foot != nullptr) *foot = {centre, cos_rel, sin_rel};

  const double half_w = options.corridor_half_width_m;
  const double cr = std::abs(cos_rel);
  const double sr = std::abs(sin_rel);
  const double extent_s = 0.5 * box.length * cr + 0.5 * box.width * sr;
  const double extent_d = 0.5 * box.length * sr + 0.5 * box.width * cr;
  // Early rejection from the centre alone: on a bend the line leaves its tangent by at
  // most kappa a^2 / 2 within the box's along-line extent a (valid while kappa a is small).
  const double kappa = projector.max_abs_kappa();
  const double bend = 0.5 * kappa * extent_s * extent_s;
  const double margin = 0.05 + 0.5 * bend;
  if (kappa * extent_s < 0.5 && std::abs(centre.d) - extent_d - bend - margin > half_w) return std::nullopt;
  if (centre.s + extent_s + margin < 0.0 || centre.s - extent_s - margin > projector.length()) return std::nullopt;

  const double hl = 0.5 * box.length;
  const double hw = 0.5 * box.width;
  const std::array<std::array<double, 2>, 4> corners{{{box.cx + hl * ch - hw * sh, box.cy + hl * sh + hw * ch},
                                                      {box.cx - hl * ch - hw * sh, box.cy - hl * sh + hw * ch},
                                                      {box.cx - hl * ch + hw * sh, box.cy - hl * sh - hw * ch},
                                                      {box.cx + hl * ch + hw * sh, box.cy + hl * sh - hw * ch}}};
  const int centre_index = hint_index;
  std::array<LineFoot, 4> corner_feet;
  // Each corner's walk starts where its offset along the line puts it.
  const double along_l = hl * cos_rel;
  const double along_w = hw * sin_rel;
  const std::array<double, 4> corner_along{along_l - along_w, -along_l - along_w, -along_l + along_w, along_l + along_w};
  for (int e = 0; e < 4; ++e) {
    int hint = projector.hint_near(centre_index, corner_along[e]);
    corner_feet[e] = projector.project(corners[e][0], corners[e][1], hint);
    corner_feet[e].d = std::clamp(corner_feet[e].d, -options.max_lateral_m, options.max_lateral_m);
  }

  // s range of (Frenet image) ∩ (|d| < half_w), edge by edge: each edge, taken as linear
  // in (s, d), is clipped to the open strip and its clipped ends are the candidates (an
  // edge only touching a border does not block; one from border to border crosses it).
  double s_lo = std::numeric_limits<double>::infinity();
  double s_hi = -std::numeric_limits<double>::infinity();
  auto clip = [&](double sj, double dj, double sk, double dk) {
    const double slope = dk - dj;
    double u_lo = 0.0;
    double u_hi = 1.0;
    if (slope == 0.0) {
      if (!(std::abs(dj) < half_w)) return;
    } else {
      double u1 = (-half_w - dj) / slope;
      double u2 = (half_w - dj) / slope;
      if (u1 > u2) std::swap(u1, u2);
      u_lo = std::max(u_lo, u1);
      u_hi = std::min(u_hi, u2);
      if (!(u_lo < u_hi)) return;
    }
    const double a = sj + u_lo * (sk - sj);
    const double b = sj + u_hi * (sk - sj);
    s_lo = std::min(s_lo, std::min(a, b));
    s_hi = std::max(s_hi, std::max(a, b));
  };
  // A straight edge of length l maps to a curve bowing about kappa l^2 / 8 off its
  // chord. Short edges, and long ones that cannot reach the strip or whose s span lies
  // within what the others already block, are taken as chords; only the rest are
  // subdivided (mainly edges crossing a border at a slant: cut-ins and crossings).
  const std::array<double, 4> edge_length{box.length, box.width, box.length, box.width};
  std::array<bool, 4> refine{};
  for (int e = 0; e < 4; ++e) {
    const double bow = 0.125 * kappa * edge_length[e] * edge_length[e];
    refine[e] = bow > 0.02 || kappa * edge_length[e] > 0.5;
    if (!refine[e]) clip(corner_feet[e].s, corner_feet[e].d, corner_feet[(e + 1) % 4].s, corner_feet[(e + 1) % 4].d);
  }
  for (int e = 0; e < 4; ++e) {
    if (!refine[e]) continue;
    const LineFoot& from_foot = corner_feet[e];
    const LineFoot& to_foot = corner_feet[(e + 1) % 4];
    const double bow = 0.125 * kappa * edge_length[e] * edge_length[e] + 0.01;
    if (std::min(from_foot.d, to_foot.d) - bow >= half_w || std::max(from_foot.d, to_foot.d) + bow <= -half_w) continue;
    // Within 2 cm of the range already blocked: refining could move it by no more.
    constexpr double kSpanToleranceM = 0.02;
    if (std::min(from_foot.s, to_foot.s) >= s_lo - kSpanToleranceM && std::max(from_foot.s, to_foot.s) <= s_hi + kSpanToleranceM)
      continue;
    const int pieces = std::clamp(static_cast<int>(std::ceil(edge_length[e] / kMaxEdgeStepM)), 1, kMaxPiecesPerEdge);
    const auto& from = corners[e];
    const auto& to = corners[(e + 1) % 4];
    double prev_s = from_foot.s;
    double prev_d = from_foot.d;
    for (int j = 1; j <= pieces; ++j) {
      double next_s = to_foot.s;
      double next_d = to_foot.d;
      if (j < pieces) {
        const double u = static_cast<double>(j) / pieces;
        int hint = centre_index;
        const LineFoot f = projector.project(from[0] + u * (to[0] - from[0]), from[1] + u * (to[1] - from[1]), hint);
        next_s = f.s;
        next_d = std::clamp(f.d, -options.max_lateral_m, options.max_lateral_m);
      }
      clip(prev_s, prev_d, next_s, next_d);
      prev_s = next_s;
      prev_d = next_d;
    }
  }
  if (!(s_lo <= s_hi)) return std::nullopt;
  if (s_hi < 0.0 || s_lo > projector.length()) return std::nullopt;
  return BlockedInterval{std::max(0.0, s_lo), std::min(projector.length(), s_hi)};
}

}  // namespace inlane
