#pragma once
// Seeded random roads for the randomised batch (Ruckig-style): chained pieces, each a
// quintic spiral between knots of given heading and curvature (tests/support/guide_lines.hpp
// chained_line), so that a_c = v^2 kappa(s) is checked on the exact curvature Phase II sees:
//   straight   0-500 m;
//   arc        radius 5-1000 m (log-uniform), turning up to 120 degrees, with transition
//              spirals of 2-40 m in and out;
//   hairpin    radius 5-20 m, turning 150-200 degrees;
//   S-bend     an arc one way, then one the other way, spiral to spiral.
// Every road ends in 400 m of straight, so a horizon of 18 s at 30 m/s stays on it.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "planner/geometry/guide_line.hpp"
#include "tests/support/guide_lines.hpp"

namespace inlane::reliability {

struct RandomRoad {
  GuideLine line;
  std::string describe;  // the pieces, e.g. "straight 120, arc r 35 turn 1.2, hairpin r 8"
  double min_radius_m = 1e9;
};

class RoadBuilder {
 public:
  void straight(double length_m) {
    if (length_m < 1.0) return;
    to(0.0, length_m);
    to(0.0, 0.0);  // a straight is a zero-curvature knot after it
  }
  // From the current curvature to 1/radius (signed), held for turn_rad, back to 0.
  void arc(double radius_m, double turn_rad, double spiral_m) {
    const double kappa = std::copysign(1.0 / radius_m, turn_rad);
    const double spiral_turn = 0.5 * kappa * spiral_m;  // a linear ramp's heading change
    const double arc_turn = turn_rad - 2.0 * spiral_turn;
    const double arc_m = std::max(1.0, arc_turn / kappa);
    to(kappa, spiral_m);
    to(kappa, arc_m);
    to(0.0, spiral_m);
  }

  GuideLine finish(double tail_m) {
    straight(tail_m);
    return test_lines::chained_line(knots_, lengths_);
  }

 private:
  // A segment of length_m from the last knot to a knot of curvature kappa, its heading
  // advanced by the segment's mean curvature (the spiral is C2 with dkappa = 0 at knots).
  void to(double kappa, double length_m) {
    if (length_m <= 0.0) return;
    const GuideKnot& last = knots_.back();
    knots_.push_back({0.0, 0.0, last.theta + 0.5 * (last.kappa + kappa) * length_m, kappa, 0.0});
    lengths_.push_back(length_m);
  }
  std::vector<GuideKnot> knots_{{0.0, 0.0, 0.0, 0.0, 0.0}};
  std::vector<double> lengths_;
};

inline RandomRoad random_road(std::mt19937_64& rng, double length_before_tail_m = 600.0) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  const auto side = [&] { return unit(rng) < 0.5 ? -1.0 : 1.0; };
  RandomRoad road;
  RoadBuilder b;
  double length = 0.0;
  const auto note = [&](const std::string& piece) { road.describe += (road.describe.empty() ? "" : ", ") + piece; };
  while (length < length_before_tail_m) {
    const double pick = unit(rng);
    if (pick < 0.3) {
      const double l = 500.0 * unit(rng) * unit(rng);  // short straights more often
      b.straight(l);
      length += l;
      note("straight " + std::to_string(static_cast<int>(l)));
    } else if (pick < 0.65) {
      const double r = log_uniform(5.0, 1000.0), turn = side() * (0.1 + 2.0 * unit(rng)), spiral = 2.0 + 38.0 * unit(rng);
      const double sp = std::min(spiral, 0.45 * std::abs(turn) * r);  // the spirals turn less than the arc
      b.arc(r, turn, sp);
      length += std::abs(turn) * r + sp;
      road.min_radius_m = std::min(road.min_radius_m, r);
      note("arc r " + std::to_string(static_cast<int>(r)) + " turn " + std::to_string(turn).substr(0, 5));
    } else if (pick < 0.82) {
      const double r = 5.0 + 15.0 * unit(rng), turn = side() * (2.6 + 0.9 * unit(rng)), sp = std::min(2.0 + 10.0 * unit(rng), 0.4 * std::abs(turn) * r);
      b.arc(r, turn, sp);
      length += std::abs(turn) * r + sp;
      road.min_radius_m = std::min(road.min_radius_m, r);
      note("hairpin r " + std::to_string(static_cast<int>(r)));
    } else {
      const double r1 = log_uniform(8.0, 300.0), r2 = log_uniform(8.0, 300.0), t = side() * (0.3 + 1.0 * unit(rng));
      const double sp1 = std::min(2.0 + 20.0 * unit(rng), 0.45 * std::abs(t) * r1);
      const double sp2 = std::min(2.0 + 20.0 * unit(rng), 0.45 * std::abs(t) * r2);
      b.arc(r1, t, sp1);
      b.arc(r2, -t, sp2);
      length += std::abs(t) * (r1 + r2) + sp1 + sp2;
      road.min_radius_m = std::min({road.min_radius_m, r1, r2});
      note("S-bend r " + std::to_string(static_cast<int>(r1)) + "/" + std::to_string(static_cast<int>(r2)));
    }
  }
  road.line = b.finish(400.0);
  return road;
}

}  // namespace inlane::reliability
