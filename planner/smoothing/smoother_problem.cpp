#include "planner/smoothing/smoother_problem.hpp"

#include <algorithm>
#include <cmath>

namespace inlane {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBoxFactor = 1.5;  // half-width of a knot's box, in disc radii

// Curvature terms weighted by chord / mean chord: the sum over internal points then
// approximates the integral of kappa^2 (and friends) on unevenly spaced knots, while
// evenly spaced ones (the paper's case) keep weight 1.
std::vector<double> curvature_scale(const std::vector<Point2>& points) {
  std::vector<double> chords;
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    chords.push_back(std::hypot(points[i + 1].x - points[i].x, points[i + 1].y - points[i].y));
    total += chords.back();
  }
  const double mean = total / static_cast<double>(chords.size());
  for (double& chord : chords) chord /= mean;
  return chords;
}

std::vector<Point2> pinned(std::vector<Point2> points, const std::optional<SmootherStartPose>& start) {
  if (start) points.front() = {start->x, start->y};
  return points;
}

}  // namespace

SmootherProblem::SmootherProblem(std::vector<Point2> points, double max_deviation_m, const SmootherWeights& weights,
                                 const std::optional<SmootherStartPose>& start)
    : layout_{static_cast<int>(points.size())},
      points_(pinned(std::move(points), start)),
      max_deviation_m_(max_deviation_m),
      start_(start),
      guess_(smoother_initial_guess(points_)),
      objective_(layout_, weights, hessian_, curvature_scale(points_)),
      anchor_(layout_, points_, weights.anchor, hessian_),
      continuity_(layout_, jacobian_, hessian_),
      deviation_(layout_, points_, max_deviation_m, jacobian_, hessian_) {
  if (start_) {
    // Keep the unwrapped headings on the pose's branch of the angle.
    const double turns = std::round((start_->theta - guess_.knots.front().theta) / (2.0 * kPi));
    for (GuideKnot& knot : guess_.knots) knot.theta += 2.0 * kPi * turns;
    guess_.knots.front().theta = start_->theta;
    if (start_->kappa) guess_.knots.front().kappa = *start_->kappa;
    if (start_->dkappa) guess_.knots.front().dkappa = *start_->dkappa;
  }
  // A segment between moved knots is at least their distance and, for any sensible
  // line, at most a half circle over it.
  const double r = max_deviation_m_;
  for (int i = 0; i < layout_.segments(); ++i) {
    const double chord = std::hypot(points_[i + 1].x - points_[i].x, points_[i + 1].y - points_[i].y);
    ds_lower_.push_back(std::max(chord - 2.0 * r, 0.01 * chord));
    ds_upper_.push_back(0.5 * kPi * (chord + 2.0 * r));
    guess_.segment_lengths[i] = std::clamp(guess_.segment_lengths[i], ds_lower_[i], ds_upper_[i]);
  }
}

void SmootherProblem::variable_bounds(double* lower, double* upper) const {
  for (int v = 0; v < layout_.variables(); ++v) {
    lower[v] = -kNlpInfinity;
    upper[v] = kNlpInfinity;
  }
  // A box around each disc, half again as wide (the disc implies it): as bounds, Ipopt
  // keeps every step inside it, where the disc's linearisation holds, and the box's own
  // barrier does not push on knots at the disc's edge. Measured (phase_one_bench and six
  // more routes of 1 km through SUMO's OSM town): Ipopt iterations 181 -> 160 in all; the
  // disc's own box (factor 1) needs 152 there but 8 -> 14 on the paper's U-turn.
  for (int i = 0; i < layout_.knots; ++i) {
    lower[layout_.x(i)] = points_[i].x - kBoxFactor * max_deviation_m_;
    upper[layout_.x(i)] = points_[i].x + kBoxFactor * max_deviation_m_;
    lower[layout_.y(i)] = points_[i].y - kBoxFactor * max_deviation_m_;
    upper[layout_.y(i)] = points_[i].y + kBoxFactor * max_deviation_m_;
  }
  for (int i = 0; i < layout_.segments(); ++i) {
    lower[layout_.ds(i)] = ds_lower_[i];
    upper[layout_.ds(i)] = ds_upper_[i];
  }
  if (start_) {
    lower[layout_.x(0)] = upper[layout_.x(0)] = start_->x;
    lower[layout_.y(0)] = upper[layout_.y(0)] = start_->y;
    lower[layout_.theta(0)] = upper[layout_.theta(0)] = start_->theta;
    if (start_->kappa) lower[layout_.kappa(0)] = upper[layout_.kappa(0)] = *start_->kappa;
    if (start_->dkappa) lower[layout_.dkappa(0)] = upper[layout_.dkappa(0)] = *start_->dkappa;
  }
}

void SmootherProblem::constraint_bounds(double* lower, double* upper) const {
  for (int i = 0; i < layout_.segments(); ++i) {
    lower[layout_.continuity_x_row(i)] = upper[layout_.continuity_x_row(i)] = 0.0;
    lower[layout_.continuity_y_row(i)] = upper[layout_.continuity_y_row(i)] = 0.0;
  }
  for (int i = 0; i < layout_.knots; ++i) {
    lower[layout_.disc_row(i)] = -kNlpInfinity;
    upper[layout_.disc_row(i)] = 1.0;
  }
  if (start_) upper[layout_.disc_row(0)] = kNlpInfinity;  // knot 0 is pinned instead
}

void SmootherProblem::initial_point(double* x) const {
  for (int i = 0; i < layout_.knots; ++i) {
    const GuideKnot& knot = guess_.knots[i];
    x[layout_.theta(i)] = knot.theta;
    x[layout_.kappa(i)] = knot.kappa;
    x[layout_.dkappa(i)] = knot.dkappa;
    x[layout_.x(i)] = knot.x;
    x[layout_.y(i)] = knot.y;
  }
  for (int i = 0; i < layout_.segments(); ++i) x[layout_.ds(i)] = guess_.segment_lengths[i];
}

double SmootherProblem::objective(const double* x) const { return objective_.value(x) + anchor_.value(x); }

void SmootherProblem::objective_gradient(const double* x, double* gradient) const {
  objective_.gradient(x, gradient);
  anchor_.add_gradient(x, gradient);
}

void SmootherProblem::constraints(const double* x, double* g) const {
  continuity_.values(x, g);
  deviation_.values(x, g);
}

void SmootherProblem::jacobian_values(const double* x, double* values) const {
  continuity_.jacobian_values(x, values);
  deviation_.jacobian_values(x, values);
}

void SmootherProblem::hessian_values(const double* x, double sigma, const double* lambda, double* values) const {
  std::fill(values, values + hessian_.pattern().nonzeros(), 0.0);
  objective_.add_hessian(x, sigma, values);
  anchor_.add_hessian(sigma, values);
  continuity_.add_hessian(x, lambda, values);
  deviation_.add_hessian(lambda, values);
}

SmootherGuess SmootherProblem::unpack(const std::vector<double>& x) const {
  SmootherGuess out;
  for (int i = 0; i < layout_.knots; ++i)
    out.knots.push_back({x[layout_.x(i)], x[layout_.y(i)], x[layout_.theta(i)], x[layout_.kappa(i)], x[layout_.dkappa(i)]});
  for (int i = 0; i < layout_.segments(); ++i) out.segment_lengths.push_back(x[layout_.ds(i)]);
  return out;
}

double SmootherProblem::max_deviation(const std::vector<double>& x) const {
  double worst = 0.0;
  for (int i = 0; i < layout_.knots; ++i)
    worst = std::max(worst, std::hypot(x[layout_.x(i)] - points_[i].x, x[layout_.y(i)] - points_[i].y));
  return worst;
}

}  // namespace inlane
