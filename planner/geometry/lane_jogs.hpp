#pragma once
// Lateral jogs in lane shapes, and their bridging. SUMO sometimes joins two edges whose
// lanes do not line up with a short lane that steps sideways: a10kw's internal lane
// :27474176_0_0 moves 4.1 m across in 3.2 m of travel, between two straights of the
// same heading. No car drives that as a curve (its vertices would read kappa ~ 0.5 1/m
// and stop the ego on a motorway); it is an offset between the two lanes' lines.
// Rule: a run of the polyline at most max_jog_length_m long whose chord leaves the
// incoming heading by more than min_deviation_rad while the heading after it is back
// within max_net_turn_rad of the incoming one, and whose sideways offset g (normal to
// the incoming heading) is at least min_offset_m, is a jog. It is bridged by shifting
// the polyline sideways by a cosine step that carries g over a length
//     L = max(min_length_m, pi v sqrt(|g| / (2 a_jog)))
// centred on the jog (v the speed limit there, a_jog = lateral_accel_mps2): a cosine
// S of offset g over L peaks at kappa = pi^2 |g| / (2 L^2), i.e. at a_jog when driven at
// v. The whole chord is spread that way (its part along the road too: kept as a short
// straight, it would be a kink in the middle of the S). Lane curvature (lane_curvature.hpp) and
// the Phase I knots are both taken on the bridged shape, so the guide line and the lanes
// "as SUMO draws them" agree there. L is cut so that bridges never overlap, and never
// reach the polyline's ends (its first point stays where it is).
#include <functional>
#include <vector>

#include "planner/geometry/lane_curvature.hpp"
#include "planner/geometry/point2.hpp"

namespace inlane {

struct JogBridgeOptions {
  double max_jog_length_m = 6.0;
  double min_deviation_rad = 0.52;  // 30 degrees
  double max_net_turn_rad = 0.2;
  double min_offset_m = 0.3;
  double lateral_accel_mps2 = 0.5;
  double min_length_m = 10.0;
  double sample_m = 2.0;  // points inside a bridge, so that the shift shows on long segments
};

struct BridgedPolyline {
  std::vector<Point2> points;
  std::vector<double> s;  // arc length along points
  // Arc length along the input polyline of each point's source (monotone).
  std::vector<double> source_s;
  int jogs = 0;
};

// The polyline with each jog bridged (unchanged, with its arc lengths, when there is
// none). speed_at_mps(s) gives the speed limit at input arc length s.
BridgedPolyline bridge_jogs(const std::vector<Point2>& points, const std::function<double(double)>& speed_at_mps,
                            const JogBridgeOptions& options = {});

// The lanes' curvature (lane_curvature.hpp's spans, unsimplified) with each jog read as
// its bridge: the polyline's turns with the jog taken out (the heading change across it
// stays at its start, spread over the real segments either side, not over the jog's few
// metres), plus the bridge's cosine S. In input arc length.
std::vector<CurvatureSpan> lane_curvature_across_jogs(const std::vector<Point2>& points,
                                                      const std::function<double(double)>& speed_at_mps,
                                                      const JogBridgeOptions& options = {});

// Input arc length at bridged arc length s (linear between points, held beyond the ends).
double source_s_at(const BridgedPolyline& bridged, double s);

}  // namespace inlane
