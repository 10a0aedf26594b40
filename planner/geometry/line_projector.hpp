#pragma once
// Fast Frenet projection of many points onto one guide line (the path-time hot path).
#include <vector>

#include "planner/geometry/guide_line.hpp"

namespace inlane {

// Foot of a point on the line: arc length, signed lateral offset (left > 0) and the
// line's heading there. s is extrapolated past the ends (s < 0 or s > length).
struct LineFoot {
  double s = 0.0;
  double d = 0.0;
  double theta = 0.0;
  double cos_theta = 1.0;  // of theta, without another sincos
  double sin_theta = 0.0;
};

// Fast Frenet projection for the path-time hot path: the line sampled once, each query
// walks from a hint sample and solves on that sample's osculating circle (exact on arcs,
// within millimetres of GuideLine::project on spirals sampled every metre). It does no
// allocation per query; GuideLine::project (a window search plus Newton) is too slow to
// call for every corner of every obstacle at every grid time.
class LineProjector {
 public:
  static constexpr double kDefaultSpacingM = 1.0;
  explicit LineProjector(const GuideLine& line, double spacing_m = kDefaultSpacingM);
  // Samples in increasing s (at least two), e.g. from GuideLine::sample().
  explicit LineProjector(std::vector<GuidePoint> samples);

  double length() const { return length_; }
  double max_abs_kappa() const { return max_abs_kappa_; }
  double spacing_m() const { return spacing_m_; }
  // hint_index < 0: a global start (the nearest of samples kCoarseSearchStrideM apart,
  // refined locally); it is updated to the sample used. With a hint, the search walks
  // from it along the line: continuous tracking that never jumps to a U-turn's other leg.
  static constexpr double kCoarseSearchStrideM = 4.0;
  LineFoot project(double x, double y, int& hint_index) const;
  // A hint ds_m further along the line than hint_index (a shorter walk for a nearby point).
  int hint_near(int hint_index, double ds_m) const;

 private:
  struct Sample {
    double s, x, y, cos_theta, sin_theta, theta, kappa, radius;  // radius 0: straight
  };
  void add_sample(const GuidePoint& p);
  void finish();

  std::vector<Sample> samples_;
  double length_ = 0.0;
  double max_abs_kappa_ = 0.0;
  double spacing_m_ = 0.0;
  double start_s_ = 0.0;
};

}  // namespace inlane
