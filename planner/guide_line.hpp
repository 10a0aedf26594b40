#pragma once
// The driving guide line: a chain of quintic spirals joined C2 in heading at the knots.
// theta, kappa, dkappa are closed form in s (Phase II differentiates kappa(s));
// x, y come from Gauss-Legendre quadrature of cos/sin theta from the knot positions.
#include <optional>
#include <vector>

#include "planner/spiral.hpp"

namespace inlane {

struct GuideKnot {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  double kappa = 0.0;
  double dkappa = 0.0;
};

struct GuidePoint {
  double s = 0.0;
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  double kappa = 0.0;
  double dkappa = 0.0;
};

// Curvature and its first two derivatives in s, for exact Phase II derivatives.
struct CurvatureJet {
  double kappa = 0.0;
  double dkappa = 0.0;
  double d2kappa = 0.0;
};

// Frenet coordinates: arc length along the line and signed lateral offset (left > 0).
struct FrenetPoint {
  double s = 0.0;
  double d = 0.0;
};

class GuideLine {
 public:
  GuideLine() = default;
  // knots.size() == segment_lengths.size() + 1 >= 2, every length > 0, all finite;
  // throws std::invalid_argument naming the problem otherwise.
  GuideLine(std::vector<GuideKnot> knots, std::vector<double> segment_lengths);

  double length() const;
  bool empty() const { return segments_.empty(); }

  // s is clamped to [0, length()].
  GuidePoint evaluate(double s) const;
  CurvatureJet curvature(double s) const;
  double kappa(double s) const { return curvature(s).kappa; }

  // Nearest point on the line. With a hint, the search stays near the hint's arc
  // length so that a U-turn's other leg is never chosen.
  FrenetPoint project(double x, double y, std::optional<double> hint_s = std::nullopt) const;

  const std::vector<GuideKnot>& knots() const { return knots_; }
  const std::vector<double>& knot_s() const { return knot_s_; }  // arc length at each knot
  const std::vector<QuinticSpiral>& segments() const { return segments_; }

 private:
  std::vector<GuideKnot> knots_;
  std::vector<double> knot_s_;
  std::vector<QuinticSpiral> segments_;
};

}  // namespace inlane
