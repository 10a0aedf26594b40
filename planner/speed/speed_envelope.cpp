#include "planner/speed/speed_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace inlane {

CurvatureFunction curvature_of(const GuideLine& line) {
  return [&line](double s) {
    const double end = line.length();
    if (s <= 0.0) return CurvatureJet{line.curvature(0.0).kappa, 0.0, 0.0};
    if (s >= end) return CurvatureJet{line.curvature(end).kappa, 0.0, 0.0};
    return line.curvature(s);
  };
}

SpeedEnvelope::SpeedEnvelope(const CurvatureFunction& curvature, double road_length_m,
                             const SpeedLimits& limits, const std::vector<SpeedLimitZone>& zones,
                             const SpeedEnvelopeOptions& options) {
  if (!(road_length_m > 0.0) || !std::isfinite(road_length_m))
    throw std::invalid_argument("speed envelope: road length must be finite and > 0");
  if (!(options.ds_m > 0.0) || !(options.decel_mps2 > 0.0))
    throw std::invalid_argument("speed envelope: ds_m and decel_mps2 must be > 0");
  ds_ = options.ds_m;
  road_length_m_ = road_length_m;
  const int count = static_cast<int>(std::ceil(road_length_m / ds_)) + 1;
  v_sq_.assign(count, limits.v_max_mps * limits.v_max_mps);
  for (int k = 0; k < count; ++k) {
    const double s = k * ds_;
    double& v_sq = v_sq_[k];
    for (const SpeedLimitZone& z : zones)
      // A zone limits every sample whose neighbouring interval touches it, so that the
      // linear interpolation between samples never exceeds the zone's limit.
      if (s + ds_ > z.s_begin_m - options.zone_extension_m && s - ds_ < z.s_end_m + options.zone_extension_m)
        v_sq = std::min(v_sq, z.v_max_mps * z.v_max_mps);
    if (options.include_curvature) {
      // The largest |kappa| near the sample, so the interpolant stays under the limit.
      double kappa_abs = 0.0;
      for (int q = -4; q <= 4; ++q) kappa_abs = std::max(kappa_abs, std::abs(curvature(s + 0.25 * q * ds_).kappa));
      if (kappa_abs > 0.0) v_sq = std::min(v_sq, limits.ac_max_mps2 / kappa_abs);
    }
  }
  // Backward braking pass: v^2(s) <= v^2(s + ds) + 2 b ds.
  for (int k = count - 2; k >= 0; --k) v_sq_[k] = std::min(v_sq_[k], v_sq_[k + 1] + 2.0 * options.decel_mps2 * ds_);
}

double SpeedEnvelope::speed_sq(double s, double* derivative, double* second) const {
  if (derivative) *derivative = 0.0;
  if (second) *second = 0.0;
  if (v_sq_.empty()) return 0.0;
  const int last = static_cast<int>(v_sq_.size()) - 1;
  // A solver's NaN iterate must not index the table (static_cast<int>(NaN) read out of bounds).
  if (std::isnan(s)) return s;
  if (s <= 0.0) return v_sq_.front();
  const double u = s / ds_;
  if (u >= last) return v_sq_.back();
  const double r = std::min(kKinkRadius_m, 0.25 * ds_);
  const int j = static_cast<int>(std::lround(u));  // the nearest sample
  const double from_j = s - j * ds_;
  if (j >= 1 && j < last && std::abs(from_j) < r) {
    // The parabola tangent to both pieces at j -+ r.
    const double m0 = (v_sq_[j] - v_sq_[j - 1]) / ds_, m1 = (v_sq_[j + 1] - v_sq_[j]) / ds_;
    const double x = from_j + r, c = (m1 - m0) / (4.0 * r);
    if (derivative) *derivative = m0 + 2.0 * c * x;
    if (second) *second = 2.0 * c;
    return v_sq_[j] + m0 * from_j + c * x * x;
  }
  const int k = static_cast<int>(u);
  const double f = u - k;
  if (derivative) *derivative = (v_sq_[k + 1] - v_sq_[k]) / ds_;
  return v_sq_[k] + f * (v_sq_[k + 1] - v_sq_[k]);
}

double SpeedEnvelope::speed(double s) const { return std::sqrt(std::max(0.0, speed_sq(s))); }

}  // namespace inlane
