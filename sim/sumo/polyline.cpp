#include "sim/sumo/polyline.hpp"

#include <algorithm>
#include <cmath>

namespace inlane::sim {
namespace {
constexpr double kDuplicateTolerance_m = 1e-6;
}

Polyline::Polyline(std::vector<Point2> points) {
  for (const auto& p : points) {
    if (!points_.empty()) {
      const double ds = std::hypot(p.x - points_.back().x, p.y - points_.back().y);
      if (ds <= kDuplicateTolerance_m) continue;
      s_.push_back(s_.back() + ds);
    } else {
      s_.push_back(0.0);
    }
    points_.push_back(p);
  }
}

int Polyline::segment_at(double s) const {
  if (points_.size() < 2) return -1;
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  const int i = static_cast<int>(it - s_.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(points_.size()) - 2);
}

Point2 Polyline::point_at(double s) const {
  if (points_.empty()) return {};
  if (points_.size() == 1) return points_.front();
  s = std::clamp(s, 0.0, length());
  const int i = segment_at(s);
  const double u = (s - s_[i]) / (s_[i + 1] - s_[i]);
  return {points_[i].x + u * (points_[i + 1].x - points_[i].x),
          points_[i].y + u * (points_[i + 1].y - points_[i].y)};
}

double Polyline::heading_at(double s) const {
  if (points_.size() < 2) return 0.0;
  const int i = segment_at(std::clamp(s, 0.0, length()));
  return std::atan2(points_[i + 1].y - points_[i].y, points_[i + 1].x - points_[i].x);
}

}  // namespace inlane::sim
