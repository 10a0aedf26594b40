#pragma once
// A plain planar point (map frame, metres): the input knots of Phase I.

namespace inlane {

// Map coordinates beyond this are refused by the knot and smoother validation: arc lengths
// and sample counts from them overflow (a 1e308 m segment cast its sample count to int).
constexpr double kMaxCoordinateM = 1e8;

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

}  // namespace inlane
