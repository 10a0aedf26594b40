#pragma once
// A polyline with cumulative arc length: point and heading at an arc length.
#include <vector>

#include "sim/sumo/world_snapshot.hpp"

namespace inlane::sim {

class Polyline {
 public:
  Polyline() = default;
  explicit Polyline(std::vector<Point2> points);  // consecutive duplicates are dropped

  const std::vector<Point2>& points() const { return points_; }
  const std::vector<double>& arc_lengths() const { return s_; }
  double length() const { return s_.empty() ? 0.0 : s_.back(); }
  bool empty() const { return points_.size() < 2; }

  // s is clamped to [0, length()].
  Point2 point_at(double s) const;
  double heading_at(double s) const;  // of the segment holding s, rad CCW from +x

 private:
  int segment_at(double s) const;
  std::vector<Point2> points_;
  std::vector<double> s_;
};

}  // namespace inlane::sim
