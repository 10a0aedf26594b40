#include "planner/smoothing/smoother_initial_guess.hpp"

#include <cmath>

namespace inlane {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double wrapped_difference(double a, double b) {
  double d = std::remainder(a - b, 2.0 * kPi);
  if (d <= -kPi) d += 2.0 * kPi;
  return d;
}

SmootherGuess smoother_initial_guess(const std::vector<Point2>& points) {
  const int n = static_cast<int>(points.size());
  const int segments = n - 1;
  // Unwrapped chord headings: each differs from the previous by less than pi.
  std::vector<double> chord_heading(segments);
  std::vector<double> chord_length(segments);
  for (int i = 0; i < segments; ++i) {
    const double dx = points[i + 1].x - points[i].x;
    const double dy = points[i + 1].y - points[i].y;
    chord_length[i] = std::hypot(dx, dy);
    const double raw = std::atan2(dy, dx);
    chord_heading[i] = i == 0 ? raw : chord_heading[i - 1] + wrapped_difference(raw, chord_heading[i - 1]);
  }
  SmootherGuess guess;
  guess.knots.resize(n);
  for (int i = 0; i < n; ++i) {
    GuideKnot& knot = guess.knots[i];
    knot.x = points[i].x;
    knot.y = points[i].y;
    if (i == 0) {
      knot.theta = chord_heading[0];
    } else if (i == n - 1) {
      knot.theta = chord_heading[segments - 1];
    } else {
      const double turn = chord_heading[i] - chord_heading[i - 1];
      knot.theta = chord_heading[i - 1] + 0.5 * turn;
      // Circle through three points: kappa = 2 sin(turn) / |p_{i+1} - p_{i-1}|.
      const double span = std::hypot(points[i + 1].x - points[i - 1].x, points[i + 1].y - points[i - 1].y);
      knot.kappa = span > 0.0 ? 2.0 * std::sin(turn) / span : 0.0;
    }
  }
  if (n > 2) {
    guess.knots[0].kappa = guess.knots[1].kappa;
    guess.knots[n - 1].kappa = guess.knots[n - 2].kappa;
  }
  guess.segment_lengths.resize(segments);
  for (int i = 0; i < segments; ++i) {
    // Arc of a circle whose end headings differ by delta: length = chord * (delta/2) / sin(delta/2).
    const double half = 0.5 * (guess.knots[i + 1].theta - guess.knots[i].theta);
    const double ratio = std::abs(half) > 1e-6 ? half / std::sin(half) : 1.0;
    guess.segment_lengths[i] = chord_length[i] * ratio;
  }
  std::vector<double> knot_s(n, 0.0);
  for (int i = 0; i < segments; ++i) knot_s[i + 1] = knot_s[i] + guess.segment_lengths[i];
  for (int i = 0; i < n && n > 2; ++i) {
    const int a = i == 0 ? 0 : i - 1;
    const int b = i == n - 1 ? n - 1 : i + 1;
    guess.knots[i].dkappa = (guess.knots[b].kappa - guess.knots[a].kappa) / (knot_s[b] - knot_s[a]);
  }
  return guess;
}

}  // namespace inlane
