#pragma once
// The curvature Phase II plans with when the lanes are known: a smooth upper envelope
//     kappa_env(s) >= max(|kappa_guide(s')|, |kappa_lane(s')|) for |s' - s| <= window - step
// of the guide line's curvature and the lane shapes' (planner/geometry/lane_curvature.hpp, mapped
// to guide-line s). SUMO moves the car along the lane polylines, whose turns can be
// sharper than the smoothed guide line's, and the two reach and leave a curve at slightly
// different s; the window also covers the travel between two grid points of the plan.
// Construction: node values M_k = the maximum of both over [s_k - window, s_k + window]
// on nodes step_m apart (the guide line sampled every guide_sample_m, each lane span
// exactly); between nodes M_k + (M_(k+1) - M_k) q(t) with the quintic smoothstep
// q = 6t^5 - 15t^4 + 10t^3: monotone between nodes (never below the smaller node value,
// hence the bound above) and C2 (q' = q'' = 0 at the nodes), with closed-form dkappa and
// d2kappa, so the centripetal rows keep exact derivatives for both solvers.
// kappa_env >= 0: the constraint |v^2 kappa| <= ac_max is then v^2 kappa_env <= ac_max.
#include <memory>
#include <vector>

#include "planner/geometry/lane_curvature.hpp"
#include "planner/speed/speed_envelope.hpp"

namespace inlane {

struct CurvatureEnvelopeOptions {
  double window_m = 2.0;        // half width of the window (> step_m)
  double step_m = 0.5;          // node spacing
  double guide_sample_m = 0.1;  // sampling of the guide line's |kappa| inside the window
};

class CurvatureEnvelope {
 public:
  // guide over [0, length_m] (held beyond its ends, as curvature_of does); lane_spans
  // in the same arc length. Throws std::invalid_argument on bad sizes or options.
  CurvatureEnvelope(const CurvatureFunction& guide, double length_m, const std::vector<CurvatureSpan>& lane_spans,
                    const CurvatureEnvelopeOptions& options = {});
  // From node values step_m apart (e.g. node_values() saved with a replan's snapshot).
  // Throws std::invalid_argument on no nodes, a non-finite or negative value or step_m <= 0.
  CurvatureEnvelope(std::vector<double> node_values, double step_m);

  // kappa_env and its exact s-derivatives; held (zero derivatives) beyond the nodes.
  CurvatureJet operator()(double s) const;
  const std::vector<double>& node_values() const { return nodes_; }
  double step_m() const { return step_; }

 private:
  double step_ = 0.5;
  std::vector<double> nodes_;
};

// A CurvatureFunction for SpeedPlanner that shares the envelope.
CurvatureFunction curvature_function(std::shared_ptr<const CurvatureEnvelope> envelope);

}  // namespace inlane
