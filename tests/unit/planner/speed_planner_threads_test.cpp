// A fleet plans its vehicles in parallel threads (inlane::ControllerOptions::threads):
// SpeedPlanners in concurrent threads must give what they give one after the other, bit
// for bit, with either first rung. Ipopt's solves take turns (MUMPS is not thread-safe);
// the stagewise solver has no shared state. Each thread drives its own closed loop of
// replans (the paper's U-turn, a start speed of its own).
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "planner/speed/speed_planner.hpp"
#include "tests/fixtures/smoothed_uturn.hpp"

namespace inlane {
namespace {

constexpr int kThreads = 4;
constexpr int kReplans = 12;

// The trajectories of one vehicle's plan and replans, flattened.
std::vector<double> closed_loop(bool stagewise, double v0) {
  SpeedPlannerSettings settings;
  settings.use_stagewise = stagewise;
  SpeedPlanner planner(fixtures::smoothed_uturn(), settings);
  SpeedPlannerInput in;
  in.start = {0.0, v0, 0.0};
  in.v_ref_mps = 15.0;
  in.weights = preset_weights(SpeedPreset::Sport);
  std::vector<double> out;
  PlanResult r = planner.plan(in);
  for (int step = 0;; ++step) {
    for (const TrajectoryPoint& p : r.trajectory) out.insert(out.end(), {p.s, p.v, p.a});
    out.push_back(static_cast<double>(r.rung));
    if (step == kReplans || r.trajectory.size() < 2) break;
    in.start = {r.trajectory[1].s, r.trajectory[1].v, r.trajectory[1].a};
    r = planner.replan(in, in.dt_s);
  }
  return out;
}

void expect_parallel_equals_serial(bool stagewise) {
  std::vector<std::vector<double>> serial(kThreads), parallel(kThreads);
  for (int k = 0; k < kThreads; ++k) serial[k] = closed_loop(stagewise, 4.0 + 3.0 * k);
  std::vector<std::thread> threads;
  for (int k = 0; k < kThreads; ++k)
    threads.emplace_back([&, k] { parallel[k] = closed_loop(stagewise, 4.0 + 3.0 * k); });
  for (auto& thread : threads) thread.join();
  for (int k = 0; k < kThreads; ++k) {
    ASSERT_GT(serial[k].size(), 100u);
    EXPECT_EQ(parallel[k], serial[k]) << "thread " << k;
  }
  EXPECT_NE(serial[0], serial[1]);  // the threads solved different problems
}

TEST(SpeedPlannerThreads, IpoptFirstInConcurrentThreadsIsSerial) { expect_parallel_equals_serial(false); }

TEST(SpeedPlannerThreads, StagewiseFirstInConcurrentThreadsIsSerial) { expect_parallel_equals_serial(true); }

}  // namespace
}  // namespace inlane
