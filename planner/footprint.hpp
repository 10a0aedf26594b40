#pragma once
// Vehicle footprints as oriented rectangles, and their projection onto the guide line:
// which arc-length interval of the line a footprint blocks for a car of a given width.
#include <array>
#include <optional>

#include "planner/guide_line.hpp"
#include "planner/prediction.hpp"

namespace inlane {

struct OrientedBox {
  double cx = 0.0;  // centre
  double cy = 0.0;
  double heading = 0.0;  // rad, along the box's length
  double length = 0.0;
  double width = 0.0;

  // Counter-clockwise from the front-left corner: front-left, rear-left, rear-right,
  // front-right.
  std::array<std::array<double, 2>, 4> corners() const;
};

// The box of a predicted vehicle at time t_s, linearly interpolated between poses
// (heading along the shorter arc); nullopt when the vehicle is absent at t_s.
std::optional<OrientedBox> footprint_at(const PredictedVehicle& vehicle, double t_s);

struct FootprintProjectionOptions {
  // Half of the corridor the ego sweeps: ego_width / 2 (+ any lateral margin).
  double corridor_half_width_m = 0.9;
  // Points of the footprint farther than this from the line are not trusted to project
  // onto the right part of it (e.g. the other leg of a U-turn) and are dropped.
  double max_lateral_m = 6.0;
};

// Blocked interval of the guide line, in arc length, and the footprint's lateral span
// there (both from the part of the footprint that overlaps the corridor).
struct BlockedInterval {
  double s_lo = 0.0;
  double s_hi = 0.0;
  double d_min = 0.0;  // lateral span of the whole projected footprint
  double d_max = 0.0;
  double s_centre = 0.0;  // arc length of the box's centre (a hint for the next time)
};

// Projects the box's corners and edge points onto the line (searching near hint_s when
// given), clips the Frenet image to |d| <= corridor_half_width_m and returns its s range;
// nullopt when the box does not overlap the corridor or lies beyond the line's ends.
std::optional<BlockedInterval> project_footprint(const GuideLine& line, const OrientedBox& box,
                                                 const FootprintProjectionOptions& options,
                                                 std::optional<double> hint_s = std::nullopt);

}  // namespace inlane
