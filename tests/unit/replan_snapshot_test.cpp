// Replans saved from the closed loop (sim/io/replan_snapshot.hpp) and replayed offline.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "planner/solvers/thread_cpu_time.hpp"
#include "sim/io/replan_snapshot.hpp"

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
