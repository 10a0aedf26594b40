#pragma once
// Where each Phase I variable and constraint lives. Variables are interleaved per knot
// (theta, kappa, dkappa, x, y, then the next segment's ds) so the KKT matrix is banded.
#include <array>

namespace inlane {

struct SmootherLayout {
  int knots = 0;

  static constexpr int kPerKnot = 6;  // theta, kappa, dkappa, x, y, ds (no ds after the last knot)
  int segments() const { return knots - 1; }
  int variables() const { return kPerKnot * knots - 1; }
  int theta(int i) const { return kPerKnot * i; }
  int kappa(int i) const { return kPerKnot * i + 1; }
  int dkappa(int i) const { return kPerKnot * i + 2; }
  int x(int i) const { return kPerKnot * i + 3; }
  int y(int i) const { return kPerKnot * i + 4; }
  int ds(int segment) const { return kPerKnot * segment + 5; }

  // Constraints: continuity in x and y per segment, then one deviation disc per knot.
  int constraints() const { return 2 * segments() + knots; }
  int continuity_x_row(int segment) const { return 2 * segment; }
  int continuity_y_row(int segment) const { return 2 * segment + 1; }
  int disc_row(int knot) const { return 2 * segments() + knot; }

  // The seven variables a segment's heading depends on, in SpiralJet order:
  // theta, kappa, dkappa at its start, the same at its end, then ds.
  static constexpr int kSegmentParams = 7;
  static constexpr int kDsParam = 6;
  std::array<int, kSegmentParams> segment_params(int segment) const {
    return {theta(segment), kappa(segment), dkappa(segment), theta(segment + 1), kappa(segment + 1),
            dkappa(segment + 1), ds(segment)};
  }
};

}  // namespace inlane
