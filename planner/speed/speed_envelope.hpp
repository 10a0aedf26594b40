#pragma once
// The speed envelope v_max(s) over the whole known road: the lowest of the speed limit,
// the road's speed-limit zones and the centripetal limit sqrt(ac_max / |kappa(s)|),
// lowered by a backward braking pass so that from any point under the envelope the car
// can still make every bend beyond it. Phase II bounds the end of every horizon by it
// (recursive feasibility) and follows it for its initial guess.
#include <functional>
#include <vector>

#include "planner/geometry/guide_line.hpp"
#include "planner/speed/speed_limits.hpp"

namespace inlane {

// kappa(s) and its s-derivatives, closed form (Phase II differentiates through it).
using CurvatureFunction = std::function<CurvatureJet(double s)>;

// The guide line's curvature. Beyond its ends the end curvature is held and its
// derivatives are zero (the clamp's exact derivative), so the road is assumed to go on
// as it ends.
CurvatureFunction curvature_of(const GuideLine& line);

struct SpeedEnvelopeOptions {
  double ds_m = 0.5;  // sample spacing in s
  // Deceleration of the backward pass. Below |a_min| on purpose: the rest is the margin
  // that lets a jerk-limited car (which needs time to build up braking) stay under it.
  double decel_mps2 = 2.0;
  bool include_curvature = true;  // false: speed limits only (the per-point limit rows)
  // Zones act this much before their start and after their end: a car at a grid point
  // just outside a zone may be inside it by the next one, so with one step's largest
  // travel here the limit holds at every instant inside the zone, not only at grid points.
  double zone_extension_m = 0.0;
};

class SpeedEnvelope {
 public:
  SpeedEnvelope() = default;
  SpeedEnvelope(const CurvatureFunction& curvature, double road_length_m, const SpeedLimits& limits,
                const std::vector<SpeedLimitZone>& zones, const SpeedEnvelopeOptions& options = {});

  bool empty() const { return v_sq_.empty(); }
  double road_length_m() const { return road_length_m_; }
  // v_max(s)^2, linear between samples (a constant-deceleration braking curve is linear
  // in v^2); held beyond the road's ends. derivative (optional) gets d(v_max^2)/ds.
  double speed_sq(double s, double* derivative = nullptr) const;
  double speed(double s) const;

 private:
  double ds_ = 0.5;
  double road_length_m_ = 0.0;
  std::vector<double> v_sq_;
};

}  // namespace inlane
