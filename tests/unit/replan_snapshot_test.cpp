// Replans saved from the closed loop (sim/io/replan_snapshot.hpp) and replayed offline.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "planner/solvers/thread_cpu_time.hpp"
#include "sim/io/replan_snapshot.hpp"
#include "planner/solvers/ipopt_solver.hpp"
#include <algorithm>

namespace inlane::sim {
namespace {

std::string fixture(const std::string& name) {
  return (std::filesystem::path(INLANE_SOURCE_DIR) / "tests" / "fixtures" / "replans" / name).string();
}

TEST(ReplanSnapshot, Town37Diagnose) {
  const ReplanSnapshot snap = read_replan_snapshot(fixture("town37_t119.8.json"));
  SpeedPlanner planner = planner_from_snapshot(snap);
  const double cpu0 = thread_cpu_s();
  const PlanResult plan = planner.replan(snap.input, snap.elapsed_s);
  const double cpu_ms = 1000.0 * (thread_cpu_s() - cpu0);
  std::printf("rung %s status %s iters %d cpu %.1f ms past_budget %d\n%s\n", to_string(plan.rung),
              to_string(plan.status), plan.iterations, cpu_ms, plan.past_budget, plan.message.c_str());
}

}  // namespace
}  // namespace inlane::sim

namespace inlane::sim {
namespace {

void print_violations(const SpeedProblem& p, const std::vector<double>& x) {
  std::vector<double> g(p.num_constraints()), lo(p.num_constraints()), hi(p.num_constraints());
  p.constraints(x.data(), g.data());
  p.constraint_bounds(lo.data(), hi.data());
  for (size_t k = 0; k < p.constraint_sets().size(); ++k) {
    const int b = p.set_row_offsets()[k], r = p.constraint_sets()[k]->rows();
    double worst = 0; int at = -1;
    for (int j = b; j < b + r; ++j) {
      const double v = std::max({0.0, lo[j] - g[j], g[j] - hi[j]});
      if (v > worst) worst = v, at = j - b;
    }
    std::printf("  %-14s rows %4d worst %.3g at row %d\n", p.constraint_sets()[k]->name(), r, worst, at);
  }
}

TEST(ReplanSnapshot, Town37Explore) {
  const ReplanSnapshot snap = read_replan_snapshot(fixture("town37_t119.8.json"));
  SpeedPlanner planner = planner_from_snapshot(snap);
  planner.replan(snap.input, snap.elapsed_s);
  SpeedProblemDefinition def = *planner.last_definition();
  def.soft = false;
  const SpeedProblem hard(def);
  const int n = def.num_points;
  std::printf("n %d vars %d rows %d\n", n, hard.num_variables(), hard.num_constraints());
  for (int mode = 0; mode < 3; ++mode) {
    IpoptSettings s = mode == 0 ? SpeedPlannerSettings::default_ipopt() : SpeedPlannerSettings::default_ipopt();
    s.max_iterations = 3000;
    s.max_cpu_s = 20;
    if (mode == 1) s.string_options = {{"mu_strategy", "monotone"}};
    if (mode == 2) s.print_level = 0, s.max_iterations = 150, s.string_options = {{"mu_strategy", "monotone"}}, s.numeric_options.push_back({"mu_init", 1e-5});
    const double c0 = thread_cpu_s();
    const SolveResult r = solve_ipopt(hard, s);
    std::printf("mode %d: %s %d iters %.1f ms cpu viol %.3g obj %.6g\n", mode, r.status.c_str(), r.iterations,
                1000 * (thread_cpu_s() - c0), r.max_violation, r.objective);
    print_violations(hard, r.x);
    if (mode == 0 && r.success) {
      const auto tr = hard.trajectory(r.x.data());
      for (int i = 0; i < n; i += 5) {
        const double k = def.curvature(tr[i].s).kappa;
        std::printf("   t %.1f s %.3f v %.3f a %.3f kappa %.4f ac %.3f\n", tr[i].t, tr[i].s, tr[i].v, tr[i].a, k, tr[i].v * tr[i].v * k);
      }
      const auto& e = tr.back();
      std::printf("   end s %.3f v %.3f E %.3f\n", e.s, e.v, def.end_envelope->speed(e.s));
    }
  }
}

}  // namespace
}  // namespace inlane::sim
