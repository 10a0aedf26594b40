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
  // in v^2) with each sample's kink rounded over +-kKinkRadius_m by the parabola tangent
  // to both pieces: C1, so that the end row v_end^2 <= E(s_end) has no kinks for
  // Newton's method to cycle on (with sharp kinks, Ipopt's warm solve cycled 150
  // iterations at an end on the steep approach to a10kw's turnaround: town37 t = 119.8 s,
  // tests/fixtures/replans/). The rounding lies below the linear interpolant at a kink
  // where the slope falls and above it by at most |slope change| kKinkRadius_m / 4 where
  // it rises (0.05 m^2/s^2 for a braking line at 2 m/s^2 meeting a flat stretch); held
  // beyond the road's ends. derivative / second (optional) get d(v_max^2)/ds, d2/ds2.
  double speed_sq(double s, double* derivative = nullptr, double* second = nullptr) const;
  double speed(double s) const;
  // Half width of the rounding at each sample (a tenth of the default spacing: a wider
  // one took the sport U-turn's cold plan from 43 to 63-75 Ipopt iterations, a narrower
  // one 0.02 m left town37's replan at 28 stagewise iterations instead of 12).
  static constexpr double kKinkRadius_m = 0.05;

 private:
  double ds_ = 0.5;
  double road_length_m_ = 0.0;
  std::vector<double> v_sq_;
};

}  // namespace inlane
