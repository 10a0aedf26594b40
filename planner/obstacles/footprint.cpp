#include "planner/obstacles/footprint.hpp"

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
    // Clamped before the cast: a 1e308 m vehicle must not overflow int (UB).
    const int pieces = static_cast<int>(std::clamp(std::ceil(edge_length[e] / kMaxEdgeStepM), 1.0, double{kMaxPiecesPerEdge}));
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
