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
constexpr int kMaxBoundaryPoints = 4 * kMaxPiecesPerEdge;

double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;  // (-pi, pi]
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

LineProjector::LineProjector(const GuideLine& line, double spacing_m)
    : LineProjector(line.empty() ? std::vector<GuidePoint>{} : line.sample(spacing_m)) {}

LineProjector::LineProjector(std::vector<GuidePoint> samples) {
  if (samples.size() < 2) throw std::invalid_argument("LineProjector: the guide line is empty (need >= 2 samples)");
  samples_.reserve(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const GuidePoint& p = samples[k];
    if (!std::isfinite(p.s) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta) ||
        !std::isfinite(p.kappa))
      throw std::invalid_argument("LineProjector: sample " + std::to_string(k) + " is not finite");
    if (k > 0 && !(p.s > samples[k - 1].s))
      throw std::invalid_argument("LineProjector: sample s must increase strictly (sample " + std::to_string(k) + ")");
    if (k > 0) spacing_m_ = std::max(spacing_m_, p.s - samples[k - 1].s);
    max_abs_kappa_ = std::max(max_abs_kappa_, std::abs(p.kappa));
    samples_.push_back({p.s, p.x, p.y, std::cos(p.theta), std::sin(p.theta), p.theta, p.kappa});
  }
  start_s_ = samples_.front().s;
  length_ = samples_.back().s - start_s_;
}

LineFoot LineProjector::project(double x, double y, int& hint_index) const {
  const int n = static_cast<int>(samples_.size());
  int k = hint_index;
  auto along = [&](int i) { return (x - samples_[i].x) * samples_[i].cos_theta + (y - samples_[i].y) * samples_[i].sin_theta; };
  if (k < 0 || k >= n) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      const double dx = x - samples_[i].x;
      const double dy = y - samples_[i].y;
      const double d2 = dx * dx + dy * dy;
      if (d2 < best) {
        best = d2;
        k = i;
      }
    }
  }
  // Walk towards the sample whose half-gaps contain the foot, in one direction only.
  if (k + 1 < n && along(k) > 0.5 * (samples_[k + 1].s - samples_[k].s)) {
    while (k + 1 < n && along(k) > 0.5 * (samples_[k + 1].s - samples_[k].s)) ++k;
  } else {
    while (k > 0 && along(k) < -0.5 * (samples_[k].s - samples_[k - 1].s)) --k;
  }
  hint_index = k;
  const Sample& p = samples_[k];
  const double a = along(k);
  const double b = -(x - p.x) * p.sin_theta + (y - p.y) * p.cos_theta;
  LineFoot foot;
  const bool past_start = (k == 0 && a < 0.0);
  const bool past_end = (k == n - 1 && a > 0.0);
  if (past_start || past_end || std::abs(p.kappa) < 1e-12) {
    // Straight, or past an end: offset from the tangent line.
    foot.s = p.s - start_s_ + a;
    foot.d = b;
    foot.theta = p.theta;
    return foot;
  }
  // Osculating circle of radius R, centre on the inside of the bend.
  const double sign = p.kappa > 0.0 ? 1.0 : -1.0;
  const double radius = 1.0 / std::abs(p.kappa);
  const double b_inside = sign * b;
  const double phi = std::atan2(a, radius - b_inside);
  foot.s = p.s - start_s_ + radius * phi;
  foot.d = sign * (radius - std::hypot(a, radius - b_inside));
  foot.theta = p.theta + sign * phi;
  return foot;
}

std::optional<BlockedInterval> project_footprint(const LineProjector& projector,
                                                 const OrientedBox& box,
                                                 const FootprintProjectionOptions& options,
                                                 int& hint_index, BoxFoot* foot) {
  const LineFoot centre = projector.project(box.cx, box.cy, hint_index);
  const double relative = wrap_angle(box.heading - centre.theta);
  if (foot != nullptr) *foot = {centre, relative};

  const double half_w = options.corridor_half_width_m;
  const double cr = std::abs(std::cos(relative));
  const double sr = std::abs(std::sin(relative));
  const double extent_s = 0.5 * box.length * cr + 0.5 * box.width * sr;
  const double extent_d = 0.5 * box.length * sr + 0.5 * box.width * cr;
  // Early rejection from the centre alone: on a bend the line leaves its tangent by at
  // most kappa a^2 / 2 within the box's along-line extent a (valid while kappa a is small).
  const double kappa = projector.max_abs_kappa();
  const double bend = 0.5 * kappa * extent_s * extent_s;
  const double margin = 0.05 + 0.5 * bend;
  if (kappa * extent_s < 0.5 && std::abs(centre.d) - extent_d - bend - margin > half_w) return std::nullopt;
  if (centre.s + extent_s + margin < 0.0 || centre.s - extent_s - margin > projector.length()) return std::nullopt;

  // Boundary points, counter-clockwise, each projected from the centre's sample.
  const auto corners = box.corners();
  const int pieces_long = std::clamp(static_cast<int>(std::ceil(box.length / kMaxEdgeStepM)), 1, kMaxPiecesPerEdge);
  const int pieces_wide = std::clamp(static_cast<int>(std::ceil(box.width / kMaxEdgeStepM)), 1, kMaxPiecesPerEdge);
  std::array<double, kMaxBoundaryPoints> ps{};
  std::array<double, kMaxBoundaryPoints> pd{};
  int count = 0;
  const int centre_index = hint_index;
  for (int e = 0; e < 4; ++e) {
    const auto& from = corners[e];
    const auto& to = corners[(e + 1) % 4];
    const int pieces = (e % 2 == 0) ? pieces_long : pieces_wide;  // FL->RL is a long side
    for (int j = 0; j < pieces; ++j) {
      const double u = static_cast<double>(j) / pieces;
      int hint = centre_index;
      const LineFoot f = projector.project(from[0] + u * (to[0] - from[0]), from[1] + u * (to[1] - from[1]), hint);
      ps[count] = f.s;
      pd[count] = std::clamp(f.d, -options.max_lateral_m, options.max_lateral_m);
      ++count;
    }
  }

  // s range of (Frenet polygon) ∩ (|d| < half_w): each edge, linear in (s, d), is
  // clipped to the open strip; the clipped pieces' ends are the candidates. An edge that
  // only touches a border does not block; one from border to border crosses the strip.
  double s_lo = std::numeric_limits<double>::infinity();
  double s_hi = -std::numeric_limits<double>::infinity();
  for (int j = 0; j < count; ++j) {
    const int k = (j + 1) % count;
    const double slope = pd[k] - pd[j];
    double u_lo = 0.0;
    double u_hi = 1.0;
    if (slope == 0.0) {
      if (!(std::abs(pd[j]) < half_w)) continue;
    } else {
      double u1 = (-half_w - pd[j]) / slope;
      double u2 = (half_w - pd[j]) / slope;
      if (u1 > u2) std::swap(u1, u2);
      u_lo = std::max(u_lo, u1);
      u_hi = std::min(u_hi, u2);
      if (!(u_lo < u_hi)) continue;
    }
    const double a = ps[j] + u_lo * (ps[k] - ps[j]);
    const double b = ps[j] + u_hi * (ps[k] - ps[j]);
    s_lo = std::min(s_lo, std::min(a, b));
    s_hi = std::max(s_hi, std::max(a, b));
  }
  if (!(s_lo <= s_hi)) return std::nullopt;
  if (s_hi < 0.0 || s_lo > projector.length()) return std::nullopt;
  return BlockedInterval{std::max(0.0, s_lo), std::min(projector.length(), s_hi)};
}

}  // namespace inlane
