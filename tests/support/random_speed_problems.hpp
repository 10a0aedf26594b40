#pragma once
// Seeded random Phase II problems for comparing solvers on the same SpeedProblem: roads
// of chained quintic spirals with knot radii 8-500 m (or straight), random starts,
// comfort/sport, stop tasks, path-time bounds from a random lead (and follower), speed
// limit zones. The definition is the planner's own (SpeedPlanner::last_definition after
// a plan with both solvers off), so envelopes, margins and softening are as in use; an
// infeasible start comes out softened.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "planner/geometry/guide_line.hpp"
#include "planner/speed/speed_planner.hpp"
#include "tests/support/guide_lines.hpp"

namespace inlane::test_problems {

struct RandomCase {
  std::unique_ptr<GuideLine> line;
  std::unique_ptr<SpeedPlanner> planner;  // owns the envelopes the definition points to
  SpeedPlannerInput input;
  SpeedProblemDefinition definition;
  std::string describe;  // seed and the main choices, for a failing test's message
};

inline GuideLine random_road(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int segments = 3 + static_cast<int>(unit(rng) * 4);
  std::vector<GuideKnot> knots{{0, 0, 0, 0, 0}};
  std::vector<double> lengths;
  for (int k = 0; k < segments; ++k) {
    const double radius = 8.0 * std::pow(500.0 / 8.0, unit(rng));
    const double kappa = unit(rng) < 0.25 ? 0.0 : (unit(rng) < 0.5 ? -1.0 : 1.0) / radius;
    // At least 1.5 rad of turn per tight arc would fold the road on itself: cap the length.
    const double length = std::min(20.0 + 80.0 * unit(rng), kappa == 0.0 ? 1e9 : 2.5 / std::abs(kappa) + 5.0);
    const GuideKnot& prev = knots.back();
    knots.push_back({0, 0, prev.theta + 0.5 * (prev.kappa + kappa) * length, kappa, 0.0});
    lengths.push_back(length);
  }
  const GuideKnot& last = knots.back();  // a straight tail so every horizon stays on the road
  knots.push_back({0, 0, last.theta + 0.5 * last.kappa * 30.0, 0.0, 0.0});
  lengths.push_back(30.0);
  knots.push_back({0, 0, knots.back().theta, 0.0, 0.0});
  lengths.push_back(300.0);
  return test_lines::chained_line(knots, lengths);
}

inline void random_path_time(std::mt19937_64& rng, SpeedPlannerInput& in, std::string& describe) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = in.num_points();
  if (unit(rng) < 0.35) {  // a lead: its rear minus a buffer bounds s from above
    const double gap = 5.0 + 60.0 * unit(rng), v_lead = 15.0 * unit(rng), from = 3.0 * unit(rng);
    in.s_max.assign(n, kNlpInfinity);
    for (int i = 0; i < n; ++i) {
      const double t = i * in.dt_s;
      if (t >= from) in.s_max[i] = in.start.s + gap + v_lead * t - 5.0;
    }
    describe += " lead gap " + std::to_string(gap) + " v " + std::to_string(v_lead);
  }
  if (unit(rng) < 0.1) {  // a follower: s from below
    const double gap = 10.0 + 20.0 * unit(rng), v_follow = in.start.v * unit(rng);
    in.s_min.assign(n, -kNlpInfinity);
    for (int i = 1; i < n; ++i) in.s_min[i] = in.start.s - gap + v_follow * i * in.dt_s;
    describe += " follower";
  }
}

inline RandomCase random_case(std::uint64_t seed, int num_points = 81) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  RandomCase c;
  c.describe = "seed " + std::to_string(seed);
  c.line = std::make_unique<GuideLine>(random_road(rng));
  std::vector<SpeedLimitZone> zones;
  if (unit(rng) < 0.2) zones.push_back({40.0 + 60.0 * unit(rng), 1e4, 8.0 + 8.0 * unit(rng)});
  SpeedPlannerSettings settings;
  settings.use_ipopt = settings.use_slsqp = false;  // only the definition is wanted
  c.planner = std::make_unique<SpeedPlanner>(*c.line, settings, zones);
  SpeedPlannerInput& in = c.input;
  const bool sport = unit(rng) < 0.5;
  in.weights = preset_weights(sport ? SpeedPreset::Sport : SpeedPreset::Comfort);
  in.dt_s = 0.1;
  in.horizon_s = (num_points - 1) * in.dt_s;
  in.start = {30.0 * unit(rng), 25.0 * unit(rng), -1.0 + 2.0 * unit(rng)};
  in.v_ref_mps = 5.0 + 20.0 * unit(rng);
  c.describe += sport ? " sport" : " comfort";
  c.describe += " v0 " + std::to_string(in.start.v);
  if (unit(rng) < 0.25) {
    in.task = SpeedTask::Stop;
    in.stop_s = in.start.s + 15.0 + 150.0 * unit(rng);
    c.describe += " stop at " + std::to_string(in.stop_s);
  }
  random_path_time(rng, in, c.describe);
  if (!c.planner->validate_input(in).empty()) in.s_min.clear(), in.s_max.clear();
  c.planner->plan(in);
  c.definition = *c.planner->last_definition();
  if (c.definition.soft) c.describe += " soft";
  return c;
}

}  // namespace inlane::test_problems
