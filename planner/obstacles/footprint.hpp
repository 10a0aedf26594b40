#pragma once
// Vehicle footprints as oriented rectangles, and their projection onto the guide line:
// which arc-length interval of the line a footprint blocks for a car of a given width.
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "planner/geometry/guide_line.hpp"
#include "planner/geometry/line_projector.hpp"
#include "planner/obstacles/prediction.hpp"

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

// A predicted vehicle at one instant: its box and its velocity (m/s, map frame).
struct VehicleSnapshot {
  OrientedBox box;
  double vx = 0.0;
  double vy = 0.0;
};

// Linear interpolation between poses (heading along the shorter arc; velocity of the
// bracketing pair); nullopt when the vehicle is absent at t_s (outside its poses' span).
// cursor remembers the bracketing pose between calls with increasing t_s (start at 0).
std::optional<VehicleSnapshot> snapshot_at(const PredictedVehicle& vehicle, double t_s,
                                           std::size_t& cursor);
std::optional<VehicleSnapshot> snapshot_at(const PredictedVehicle& vehicle, double t_s);

struct FootprintProjectionOptions {
  // Half of the corridor the ego sweeps: ego_width / 2 (+ any lateral margin).
  double corridor_half_width_m = 0.9;
  // Footprint points farther than this from the line (e.g. projected across the inside
  // of a hairpin) are clamped to this offset: they are outside the corridor either way.
  double max_lateral_m = 6.0;
};

// Part of the guide line covered by the footprint within the corridor.
struct BlockedInterval {
  double s_lo = 0.0;
  double s_hi = 0.0;
};

// Where the box's centre projects (always computed, also for boxes that do not block).
struct BoxFoot {
  LineFoot centre;
  // cos and sin of the box's heading minus the line's heading at the centre's foot.
  double cos_relative_heading = 1.0;
  double sin_relative_heading = 0.0;
};

// Projects the box's boundary (corners, and edge points at most 1 m apart) onto the
// line, starting at hint_index (updated), and returns the s range of the part of its
// Frenet image inside |d| <= corridor_half_width_m, clamped to [0, length]; nullopt when
// it does not overlap the corridor or lies wholly beyond the line's ends. Boxes clearly
// clear of the corridor are rejected from the centre's projection alone.
std::optional<BlockedInterval> project_footprint(const LineProjector& projector,
                                                 const OrientedBox& box,
                                                 const FootprintProjectionOptions& options,
                                                 int& hint_index, BoxFoot* foot = nullptr);

}  // namespace inlane
