#pragma once
// The randomised batch: seeded cases (a random road, start, task, limits, path-time
// bounds), each planned cold and then replanned warm 0.1 s later under the closed loop's
// iteration budget, every plan judged by plan_checker.hpp; the tally says how many kept
// every limit, how many were flagged and by how much they broke them, and the worst
// unflagged violation (there must be none). Run by random_batch_test (1 000 cases) and
// tests/bench/random_batch_bench (>= 100 000).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "planner/speed/speed_planner.hpp"
#include "tests/reliability/plan_checker.hpp"
#include "tests/reliability/random_roads.hpp"

namespace inlane::reliability {

enum class FirstRung { Ipopt, Stagewise };

struct BatchCase {
  RandomRoad road;
  SpeedPlannerInput input;
  std::string describe;
};

// A lead ahead (upper bound), a follower or a vehicle to pass ahead of (lower bound), or both.
inline void random_bounds(std::mt19937_64& rng, SpeedPlannerInput& in, std::string& describe) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = in.num_points();
  if (unit(rng) < 0.4) {
    const double gap = -5.0 + 100.0 * unit(rng), v = 25.0 * unit(rng), from = 4.0 * unit(rng) * unit(rng);
    const double until = unit(rng) < 0.3 ? from + 6.0 * unit(rng) : 1e9;
    in.s_max.assign(n, kNlpInfinity);
    for (int i = 0; i < n; ++i) {
      const double t = i * in.dt_s;
      if (t >= from && t <= until) in.s_max[i] = in.start.s + gap + v * t;
    }
    describe += " lead " + std::to_string(gap).substr(0, 5) + " m at " + std::to_string(v).substr(0, 4) + " m/s";
  }
  if (unit(rng) < 0.2) {
    const double gap = -30.0 + 40.0 * unit(rng), v = 30.0 * unit(rng), from = 3.0 * unit(rng), until = from + 4.0 * unit(rng);
    in.s_min.assign(n, -kNlpInfinity);
    for (int i = 0; i < n; ++i) {
      const double t = i * in.dt_s;
      if (t >= from && t <= until) in.s_min[i] = in.start.s + gap + v * t;
    }
    for (int i = 0; i < n && !in.s_max.empty(); ++i) in.s_min[i] = std::min(in.s_min[i], in.s_max[i]);  // as the graph does
    describe += " lower bound " + std::to_string(gap).substr(0, 5) + " m at " + std::to_string(v).substr(0, 4) + " m/s";
  }
}

inline BatchCase random_batch_case(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  BatchCase c;
  c.road = random_road(rng);
  c.describe = "seed " + std::to_string(seed) + ": " + c.road.describe + ";";
  SpeedPlannerInput& in = c.input;
  const bool sport = unit(rng) < 0.5;
  in.weights = preset_weights(sport ? SpeedPreset::Sport : SpeedPreset::Comfort);
  if (unit(rng) < 0.2) {  // other limits than the paper's
    in.limits.ac_max_mps2 = 1.0 + 3.0 * unit(rng);
    in.limits.a_min_mps2 = -2.0 - 6.0 * unit(rng);
    in.limits.jerk_max_mps3 = 1.0 + 9.0 * unit(rng);
    in.limits.jerk_min_mps3 = -in.limits.jerk_max_mps3;
    c.describe += " limits ac " + std::to_string(in.limits.ac_max_mps2).substr(0, 4);
  }
  in.dt_s = 0.1;
  in.horizon_s = unit(rng) < 0.8 ? 8.0 : 18.0;
  const double road_s = c.road.line.length() - 400.0;  // before the final straight
  in.start.s = road_s * unit(rng);
  in.start.v = 30.0 * unit(rng);
  in.start.a = in.limits.a_min_mps2 + (2.0 - in.limits.a_min_mps2) * unit(rng);  // -4..2 with the paper's limits
  in.start.a = std::clamp(in.start.a, std::max(-4.0, in.limits.a_min_mps2), in.limits.a_max_mps2);
  in.v_ref_mps = 30.0 * unit(rng);
  std::ostringstream d;
  d.precision(3);
  d << (sport ? " sport" : " comfort") << " horizon " << in.horizon_s << " start s " << in.start.s << " v " << in.start.v
    << " a " << in.start.a << " vref " << in.v_ref_mps;
  c.describe += d.str();
  if (unit(rng) < 0.3) {
    in.task = SpeedTask::Stop;
    in.stop_s = in.start.s + 200.0 * unit(rng);
    c.describe += " stop at " + std::to_string(in.stop_s - in.start.s).substr(0, 5) + " m";
  } else {
    c.describe += " cruise";
  }
  random_bounds(rng, in, c.describe);
  return c;
}

struct BatchTally {
  long cases = 0, plans = 0, kept_limits = 0, flagged = 0, flagged_violating = 0;
  long unflagged_violations = 0, non_finite = 0, wrong_size = 0, invalid = 0, under_reported = 0;
  long between_over_tolerance = 0;  // unflagged plans whose constant-jerk motion breaks v or a_c between grid points
  double worst_unflagged = 0.0, worst_flagged = 0.0, worst_between = 0.0;
  std::string worst_unflagged_case, worst_between_case;
  std::map<std::string, long> by_status, by_rung, unflagged_by_limit, under_reported_by_limit, start_only_by_limit;
  long continuity_over_1e6 = 0, unflagged_only_at_start = 0;
  std::vector<std::string> under_reported_examples;
  double worst_continuity = 0.0;
  std::vector<std::string> failures;  // every non-finite, wrong-size or unflagged-violation plan, described
  double seconds = 0.0;

  void add(const PlanCheck& check, const PlanResult& plan, const std::string& what) {
    ++plans;
    ++by_status[to_string(plan.status)];
    ++by_rung[to_string(plan.rung)];
    if (!check.finite) ++non_finite;
    if (!check.sized) ++wrong_size;
    if (check.flagged) {
      ++flagged;
      if (check.grid_violation > kLimitTolerance) ++flagged_violating;
      worst_flagged = std::max(worst_flagged, check.grid_violation);
      // Beyond points 1..n-1: the start point's own violation is given, and not in the plan's figure.
      if (check.reported_violation < check.later_violation - 1e-3) {
        ++under_reported;
        ++under_reported_by_limit[check.grid_worst_limit];
        if (under_reported_examples.size() < 5) under_reported_examples.push_back(what + ": " + check.describe());
      }
    } else if (check.grid_violation <= kLimitTolerance) {
      ++kept_limits;
    }
    if (check.unflagged_violation()) {
      ++unflagged_violations;
      ++unflagged_by_limit[check.grid_worst_limit];
      if (check.grid_violation > worst_unflagged) worst_unflagged = check.grid_violation, worst_unflagged_case = what;
    }
    if (!check.flagged && check.between_violation > kLimitTolerance) {
      ++between_over_tolerance;
      if (check.between_violation > worst_between) worst_between = check.between_violation, worst_between_case = what;
    }
    if (!check.flagged && check.grid_violation > kLimitTolerance && check.only_at_start()) {
      ++unflagged_only_at_start;
      ++start_only_by_limit[check.grid_worst_limit];
    }
    if (check.continuity > 1e-6) ++continuity_over_1e6;
    worst_continuity = std::max(worst_continuity, check.continuity);
    if (!check.ok() && failures.size() < 20) failures.push_back(what + ": " + check.describe() + " [" + plan.message + "]");
  }

  std::string summary() const {
    std::ostringstream out;
    out << cases << " cases, " << plans << " plans in " << seconds << " s: " << kept_limits << " kept every limit, "
        << flagged << " flagged (" << flagged_violating << " breaking a limit, worst " << worst_flagged << "; "
        << under_reported << " reporting less than they break after the start), " << unflagged_violations
        << " unflagged violations (worst " << worst_unflagged << "), " << non_finite << " non-finite, " << wrong_size
        << " wrong size, " << invalid << " refused; between grid points " << between_over_tolerance
        << " unflagged plans over 1e-6 after the first interval (worst " << worst_between << ")\n  status:";
    for (const auto& [k, v] : by_status) out << ' ' << k << ' ' << v;
    out << "\n  rung:";
    for (const auto& [k, v] : by_rung) out << ' ' << k << ' ' << v;
    out << "\n  unflagged violations by limit:";
    for (const auto& [k, v] : unflagged_by_limit) out << ' ' << k << ' ' << v;
    out << "\n  flagged, under-reported, by limit:";
    for (const auto& [k, v] : under_reported_by_limit) out << ' ' << k << ' ' << v;
    out << "\n  unflagged plans whose only violation is at the start point (given by the start state): " << unflagged_only_at_start;
    for (const auto& [k, v] : start_only_by_limit) out << ' ' << k << ' ' << v;
    out << "\n  continuity: " << continuity_over_1e6 << " plans over 1e-6, worst " << worst_continuity;
    return out.str();
  }
};

// One case: a cold plan, then a warm replan from its state at t = dt (as the loop does,
// with 15 iterations of budget). Both go into the tally.
inline void run_batch_case(std::uint64_t seed, FirstRung first, BatchTally& tally) {
  const BatchCase c = random_batch_case(seed);
  SpeedPlannerSettings settings;
  settings.use_stagewise = first == FirstRung::Stagewise;
  settings.replan_budget_iterations = 15;
  SpeedPlanner planner(c.road.line, settings);
  const CurvatureFunction curvature = curvature_of(c.road.line);
  ++tally.cases;
  if (!planner.validate_input(c.input).empty()) {
    ++tally.invalid;
    return;
  }
  const PlanResult plan = planner.plan(c.input);
  tally.add(check_plan(c.input, plan, curvature), plan, c.describe + " (cold)");
  if (plan.trajectory.size() < 2) return;
  SpeedPlannerInput next = c.input;
  const TrajectoryPoint& p = plan.trajectory[1];
  next.start = {p.s, std::max(0.0, p.v + 0.02 * std::sin(static_cast<double>(seed))), p.a};  // a measured state, near the plan
  for (std::vector<double>* b : {&next.s_min, &next.s_max})
    if (!b->empty()) {
      b->erase(b->begin());
      b->push_back(b->back());  // the last bound held one more step
    }
  if (next.task == SpeedTask::Stop) next.stop_s = std::max(next.stop_s, next.start.s);
  if (!planner.validate_input(next).empty()) return;
  const PlanResult replan = planner.replan(next, c.input.dt_s);
  tally.add(check_plan(next, replan, curvature), replan, c.describe + " (replan)");
}

inline BatchTally run_batch(std::uint64_t first_seed, long count, FirstRung first) {
  BatchTally tally;
  const auto begin = std::chrono::steady_clock::now();
  for (long k = 0; k < count; ++k) run_batch_case(first_seed + static_cast<std::uint64_t>(k), first, tally);
  tally.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return tally;
}

}  // namespace inlane::reliability
