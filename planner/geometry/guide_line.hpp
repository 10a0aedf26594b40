#pragma once
// The driving guide line: a chain of quintic spirals joined C2 in heading at the knots.
// theta, kappa, dkappa are closed form in s (Phase II differentiates kappa(s));
// x, y come from Gauss-Legendre quadrature of cos/sin theta from the knot positions.
#include <optional>
#include <vector>

#include "planner/geometry/spiral.hpp"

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
  // Without a hint: global nearest over a dense sampling, refined by safeguarded Newton.
  // s is in [0, length()]; d is the offset along the normal at s (left > 0), so past an
  // end it is the lateral offset from the end's tangent.
  FrenetPoint project(double x, double y, std::optional<double> hint_s = std::nullopt) const;
  // With a hint, only arc lengths in [hint_s - window_s, hint_s + window_s] are searched.
  static constexpr double kDefaultProjectionWindowS = 20.0;
  FrenetPoint project(double x, double y, double hint_s, double window_s) const;

  // Points every step_m from s = 0, the last one exactly at length(); step_m > 0.
  std::vector<GuidePoint> sample(double step_m) const;

  // Largest distance between the end of segment i and knot i + 1 (0 for an exact line);
  // evaluate() starts each segment at its own knot, so this is its jump at the knots.
  double max_joint_gap() const;

  const std::vector<GuideKnot>& knots() const { return knots_; }
  const std::vector<double>& knot_s() const { return knot_s_; }  // arc length at each knot
  const std::vector<QuinticSpiral>& segments() const { return segments_; }

 private:
  std::vector<GuideKnot> knots_;
  std::vector<double> knot_s_;
  std::vector<QuinticSpiral> segments_;
  // Dense (s, x, y) samples for the coarse stage of project().
  std::vector<double> sample_s_;
  std::vector<double> sample_x_;
  std::vector<double> sample_y_;

  int segment_index(double s) const;
  FrenetPoint project_in_range(double x, double y, double s_min, double s_max) const;
};

}  // namespace inlane
