// The solver adapters on Hock-Schittkowski problem 71 (known optimum f* = 17.0140173),
// and the derivative checks on a problem with a deliberately wrong Hessian.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>
#include <utility>

#include "planner/solvers/ipopt_solver.hpp"
#include "planner/solvers/slsqp_solver.hpp"
#include "planner/solvers/thread_cpu_time.hpp"
#include "tests/support/derivative_check.hpp"

namespace {

using inlane::NlpProblem;
using inlane::SolveResult;
using inlane::SparsityPattern;

constexpr double kHs071Optimum = 17.0140173;

// min x0 x3 (x0 + x1 + x2) + x2  s.t.  x0 x1 x2 x3 >= 25,  sum x^2 = 40,  1 <= x <= 5.
class Hs071 : public NlpProblem {
 public:
  explicit Hs071(bool wrong_hessian = false) : wrong_hessian_(wrong_hessian) {
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 4; ++i) {
        jac_.rows.push_back(j);
        jac_.cols.push_back(i);
      }
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c <= r; ++c) {
        hess_.rows.push_back(r);
        hess_.cols.push_back(c);
      }
  }
  int num_variables() const override { return 4; }
  int num_constraints() const override { return 2; }
  void variable_bounds(double* lo, double* hi) const override {
    for (int i = 0; i < 4; ++i) lo[i] = 1.0, hi[i] = 5.0;
  }
  void constraint_bounds(double* lo, double* hi) const override {
    lo[0] = 25.0, hi[0] = inlane::kNlpInfinity;
    lo[1] = hi[1] = 40.0;
  }
  void initial_point(double* x) const override { x[0] = 1, x[1] = 5, x[2] = 5, x[3] = 1; }
  double objective(const double* x) const override { return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]; }
  void objective_gradient(const double* x, double* g) const override {
    g[0] = x[3] * (2 * x[0] + x[1] + x[2]);
    g[1] = x[0] * x[3];
    g[2] = x[0] * x[3] + 1;
    g[3] = x[0] * (x[0] + x[1] + x[2]);
  }
  void constraints(const double* x, double* g) const override {
    g[0] = x[0] * x[1] * x[2] * x[3];
    g[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
  }
  const SparsityPattern& jacobian_pattern() const override { return jac_; }
  void jacobian_values(const double* x, double* v) const override {
    v[0] = x[1] * x[2] * x[3], v[1] = x[0] * x[2] * x[3], v[2] = x[0] * x[1] * x[3], v[3] = x[0] * x[1] * x[2];
    for (int i = 0; i < 4; ++i) v[4 + i] = 2 * x[i];
  }
  const SparsityPattern& hessian_pattern() const override { return hess_; }
  void hessian_values(const double* x, double s, const double* l, double* v) const override {
    // Lower triangle, row-major: (0,0) (1,0) (1,1) (2,0) (2,1) (2,2) (3,0) (3,1) (3,2) (3,3)
    v[0] = s * 2 * x[3] + l[1] * 2;
    v[1] = s * x[3] + l[0] * x[2] * x[3];
    v[2] = l[1] * 2;
    v[3] = s * x[3] + l[0] * x[1] * x[3];
    v[4] = l[0] * x[0] * x[3];
    v[5] = l[1] * 2;
    v[6] = s * (2 * x[0] + x[1] + x[2]) + l[0] * x[1] * x[2];
    v[7] = s * x[0] + l[0] * x[0] * x[2];
    v[8] = s * x[0] + l[0] * x[0] * x[1];
    v[9] = l[1] * 2 + (wrong_hessian_ ? 0.5 : 0.0);
  }

 private:
  bool wrong_hessian_;
  SparsityPattern jac_, hess_;
};

TEST(IpoptAdapter, SolvesHs071) {
  const Hs071 problem;
  const auto result = inlane::solve_ipopt(problem, {});
  ASSERT_TRUE(result.success) << result.status;
  EXPECT_EQ(result.solver, inlane::SolverKind::Ipopt);
  EXPECT_NEAR(result.objective, kHs071Optimum, 1e-5);
  EXPECT_LT(result.max_violation, 1e-6);
  EXPECT_GT(result.iterations, 0);
  EXPECT_EQ(result.lambda.size(), 2u);
}

TEST(IpoptAdapter, WarmStartFromTheSolutionTakesFewIterations) {
  const Hs071 problem;
  const auto cold = inlane::solve_ipopt(problem, {});
  ASSERT_TRUE(cold.success);
  inlane::IpoptSettings warm_settings;
  warm_settings.numeric_options = {{"mu_init", 1e-8}};
  const auto warm = inlane::solve_ipopt(problem, warm_settings, &cold);
  ASSERT_TRUE(warm.success) << warm.status;
  EXPECT_NEAR(warm.objective, kHs071Optimum, 1e-5);
  EXPECT_LT(warm.iterations, cold.iterations);
}

TEST(IpoptAdapter, IterationLimitIsReportedNotThrown) {
  const Hs071 problem;
  inlane::IpoptSettings settings;
  settings.max_iterations = 1;
  const auto result = inlane::solve_ipopt(problem, settings);
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.status, "Maximum_Iterations_Exceeded");
  EXPECT_EQ(result.x.size(), 4u);
}

// HS071 whose every objective evaluation takes 5 ms: a 1 ms deadline has always passed
// when Ipopt reports its first iteration.
class SlowHs071 : public Hs071 {
 public:
  double objective(const double* x) const override {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return Hs071::objective(x);
  }
};

TEST(IpoptAdapter, WallClockDeadlineStopsWithTheCurrentIterateAndItsMultipliers) {
  const SlowHs071 problem;
  inlane::IpoptSettings settings;
  settings.max_wall_ms = 1.0;
  const auto stopped = inlane::solve_ipopt(problem, settings);
  EXPECT_FALSE(stopped.success);
  EXPECT_EQ(stopped.status, "Maximum_WallTime_Exceeded");
  EXPECT_LE(stopped.iterations, 1);
  ASSERT_EQ(stopped.x.size(), 4u);
  EXPECT_EQ(stopped.lambda.size(), 2u);
  EXPECT_EQ(stopped.z_lower.size(), 4u);
  for (double xi : stopped.x) EXPECT_TRUE(xi >= 1.0 && xi <= 5.0) << xi;  // an interior iterate
  settings.max_wall_ms = 0.0;  // none
  const auto solved = inlane::solve_ipopt(problem, settings);
  ASSERT_TRUE(solved.success) << solved.status;
  EXPECT_NEAR(solved.objective, kHs071Optimum, 1e-5);
}

// HS071 whose every objective evaluation spends 5 ms of CPU time.
class BusyHs071 : public Hs071 {
 public:
  double objective(const double* x) const override {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(5);
    volatile double sink = 0.0;
    while (std::chrono::steady_clock::now() < until) sink = sink + 1.0;
    return Hs071::objective(x);
  }
};

TEST(IpoptAdapter, CpuTimeCapStopsASolveThatSpendsIt) {
  const BusyHs071 problem;
  inlane::IpoptSettings settings;
  settings.max_cpu_s = 0.001;
  const auto stopped = inlane::solve_ipopt(problem, settings);
  EXPECT_FALSE(stopped.success);
  EXPECT_EQ(stopped.status, "Maximum_CpuTime_Exceeded");
  EXPECT_LE(stopped.iterations, 1);
}

// A fleet plans in several threads, and a solve's CPU cap must not depend on the threads
// beside it (Ipopt's own max_cpu_time counted them in the clean room; the adapter checks
// the solving thread's CPU time itself). Here each objective evaluation waits until a
// thread beside it has spent 10 ms more of CPU time: the process spends more than the
// 50 ms cap during the solve, the solving thread not.
class Hs071BesideABusyThread : public Hs071 {
 public:
  explicit Hs071BesideABusyThread(const std::atomic<double>& busy_cpu_s) : busy_cpu_s_(busy_cpu_s) {}
  double objective(const double* x) const override {
    const double until = busy_cpu_s_.load() + 0.01;
    while (busy_cpu_s_.load() < until) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return Hs071::objective(x);
  }

 private:
  const std::atomic<double>& busy_cpu_s_;
};

// Solves Hs071BesideABusyThread with `solve` while a thread beside it spins; also
// returns the CPU time that thread spent meanwhile.
template <class Solve>
std::pair<SolveResult, double> solve_beside_a_busy_thread(Solve solve) {
  std::atomic<bool> stop{false};
  std::atomic<double> busy_cpu_s{0.0};
  std::thread busy([&] {
    while (!stop.load()) busy_cpu_s.store(inlane::thread_cpu_s());
  });
  const Hs071BesideABusyThread problem(busy_cpu_s);
  SolveResult solved = solve(problem);
  stop = true;
  busy.join();
  return {std::move(solved), busy_cpu_s.load()};
}

TEST(IpoptAdapter, CpuTimeCapCountsOnlyTheSolvingThread) {
  inlane::IpoptSettings settings;
  settings.max_cpu_s = 0.05;
  const auto [solved, busy_cpu_s] =
      solve_beside_a_busy_thread([&](const NlpProblem& p) { return inlane::solve_ipopt(p, settings); });
  ASSERT_TRUE(solved.success) << solved.status;
  EXPECT_NEAR(solved.objective, kHs071Optimum, 1e-5);
  EXPECT_GT(busy_cpu_s, 0.07);  // the process spent more than the cap meanwhile
}


TEST(SlsqpAdapter, SolvesHs071) {
  const Hs071 problem;
  const auto result = inlane::solve_slsqp(problem, {});
  ASSERT_TRUE(result.success) << result.status;
  EXPECT_EQ(result.solver, inlane::SolverKind::Slsqp);
  EXPECT_NEAR(result.objective, kHs071Optimum, 1e-4);
  EXPECT_LT(result.max_violation, 1e-5);
}

TEST(SlsqpAdapter, CpuTimeCapStopsASolveThatSpendsIt) {
  const BusyHs071 problem;
  inlane::SlsqpSettings settings;
  settings.max_cpu_s = 0.001;
  const auto stopped = inlane::solve_slsqp(problem, settings);
  EXPECT_FALSE(stopped.success);
  EXPECT_EQ(stopped.status, "Maximum_CpuTime_Exceeded");
  EXPECT_EQ(stopped.x.size(), 4u);
}

// As Ipopt's: the cap counts the solving thread's CPU time, neither the threads beside it
// nor the wall clock (NLopt's maxtime, which a loaded machine runs out of).
TEST(SlsqpAdapter, CpuTimeCapCountsOnlyTheSolvingThread) {
  inlane::SlsqpSettings settings;
  settings.max_cpu_s = 0.05;
  const auto [solved, busy_cpu_s] =
      solve_beside_a_busy_thread([&](const NlpProblem& p) { return inlane::solve_slsqp(p, settings); });
  ASSERT_TRUE(solved.success) << solved.status;
  EXPECT_NEAR(solved.objective, kHs071Optimum, 1e-4);
  EXPECT_GT(busy_cpu_s, 0.07);
}

TEST(SlsqpAdapter, WallClockLimitWhenAsked) {
  const SlowHs071 problem;  // 5 ms asleep per objective evaluation
  inlane::SlsqpSettings settings;
  settings.max_time_s = 0.001;
  const auto stopped = inlane::solve_slsqp(problem, settings);
  EXPECT_FALSE(stopped.success);
  EXPECT_EQ(stopped.status, "MAXTIME_REACHED");
}

TEST(DerivativeCheck, ExactDerivativesPassAndAWrongHessianEntryIsFound) {
  const std::vector<double> x = {1.3, 4.2, 3.7, 1.9}, lambda = {0.7, -1.1};
  const auto good = inlane::testing::check_derivatives(Hs071(), x, lambda);
  EXPECT_LT(good.gradient.worst_error, 1e-6) << good.gradient.where;
  EXPECT_LT(good.jacobian.worst_error, 1e-6) << good.jacobian.where;
  EXPECT_LT(good.hessian.worst_error, 1e-6) << good.hessian.where;
  const auto bad = inlane::testing::check_derivatives(Hs071(true), x, lambda);
  EXPECT_GT(bad.hessian.worst_error, 0.1);
  EXPECT_NE(bad.hessian.where.find("hessian(3,3)"), std::string::npos) << bad.hessian.where;
}

TEST(IpoptDerivativeChecker, CountsErrors) {
  EXPECT_EQ(inlane::ipopt_derivative_check(Hs071()).errors, 0);
  const auto bad = inlane::ipopt_derivative_check(Hs071(true));
  EXPECT_GE(bad.errors, 1) << bad.output;
}

}  // namespace
