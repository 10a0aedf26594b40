#include "planner/geometry/curvature_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace inlane {

CurvatureEnvelope::CurvatureEnvelope(const CurvatureFunction& guide, double length_m,
                                     const std::vector<CurvatureSpan>& lane_spans,
                                     const CurvatureEnvelopeOptions& options) {
  if (!guide) throw std::invalid_argument("curvature envelope: guide curvature missing");
  if (!(length_m > 0.0) || !std::isfinite(length_m))
    throw std::invalid_argument("curvature envelope: length must be finite and > 0");
  if (!(options.step_m > 0.0) || !(options.window_m >= options.step_m) || !(options.guide_sample_m > 0.0) ||
      !std::isfinite(options.window_m))
    throw std::invalid_argument("curvature envelope: need step_m > 0, window_m >= step_m, guide_sample_m > 0");
  step_ = options.step_m;
  const double w = options.window_m;
  const int count = static_cast<int>(std::ceil(length_m / step_)) + 1;
  nodes_.assign(count, 0.0);

  // |kappa_guide| sampled from -w to the last node + w, then a windowed maximum per node.
  const double h = options.guide_sample_m;
  const int per_window = static_cast<int>(std::ceil(w / h));
  const double first_s = -per_window * h;
  const int samples = static_cast<int>(std::ceil(((count - 1) * step_ + w - first_s) / h)) + 1;
  std::vector<double> guide_abs(samples);
  for (int j = 0; j < samples; ++j) guide_abs[j] = std::abs(guide(first_s + j * h).kappa);
  for (int k = 0; k < count; ++k) {
    const double s = k * step_;
    const int lo = std::max(0, static_cast<int>(std::ceil((s - w - first_s) / h - 1e-9)));
    const int hi = std::min(samples - 1, static_cast<int>(std::floor((s + w - first_s) / h + 1e-9)));
    double m = 0.0;
    for (int j = lo; j <= hi; ++j) m = std::max(m, guide_abs[j]);
    nodes_[k] = m;
  }
  // Each lane span raises every node whose window it overlaps.
  for (const CurvatureSpan& span : lane_spans) {
    if (!std::isfinite(span.kappa) || !std::isfinite(span.s_begin_m) || !std::isfinite(span.s_end_m))
      throw std::invalid_argument("curvature envelope: lane spans must be finite");
    const int lo = std::max(0, static_cast<int>(std::ceil((span.s_begin_m - w) / step_)));
    const int hi = std::min(count - 1, static_cast<int>(std::floor((span.s_end_m + w) / step_)));
    for (int k = lo; k <= hi; ++k) nodes_[k] = std::max(nodes_[k], std::abs(span.kappa));
  }
}

CurvatureEnvelope::CurvatureEnvelope(std::vector<double> node_values, double step_m)
    : step_(step_m), nodes_(std::move(node_values)) {
  if (!(step_ > 0.0) || !std::isfinite(step_) || nodes_.empty())
    throw std::invalid_argument("curvature envelope: need step_m > 0 and at least one node");
  for (double k : nodes_)
    if (!(k >= 0.0) || !std::isfinite(k))
      throw std::invalid_argument("curvature envelope: node values must be finite and >= 0");
}

CurvatureJet CurvatureEnvelope::operator()(double s) const {
  const int last = static_cast<int>(nodes_.size()) - 1;
  if (!(s > 0.0)) return {nodes_.front(), 0.0, 0.0};
  const double u = s / step_;
  if (u >= last) return {nodes_.back(), 0.0, 0.0};
  const int k = static_cast<int>(u);
  const double t = u - k;
  const double d = nodes_[k + 1] - nodes_[k];
  const double t2 = t * t;
  const double q = t2 * t * (10.0 + t * (-15.0 + 6.0 * t));
  const double dq = 30.0 * t2 * (1.0 - t) * (1.0 - t);
  const double d2q = 60.0 * t * (1.0 - t) * (1.0 - 2.0 * t);
  return {nodes_[k] + d * q, d * dq / step_, d * d2q / (step_ * step_)};
}

CurvatureFunction curvature_function(std::shared_ptr<const CurvatureEnvelope> envelope) {
  return [envelope](double s) { return (*envelope)(s); };
}

}  // namespace inlane
