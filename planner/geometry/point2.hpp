#pragma once
// A plain planar point (map frame, metres): the input knots of Phase I.

namespace inlane {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

}  // namespace inlane
