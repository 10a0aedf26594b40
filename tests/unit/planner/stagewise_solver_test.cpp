// The stagewise interior-point solver against Ipopt on the same SpeedProblem: random
// Phase II problems (tests/support/random_speed_problems.hpp), the banded LDL^T alone,
// and solvers running in parallel threads. tools: tests/bench/stagewise_compare_bench.cpp
// runs the same comparison on 10 000 problems.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <new>
#include <random>
#include <thread>

#include "planner/solvers/stagewise/banded_ldlt.hpp"
#include "planner/speed/speed_planner.hpp"
#include "planner/speed/speed_stagewise.hpp"
#include "tests/support/random_speed_problems.hpp"
#include "tests/support/solver_comparison.hpp"

// Counts heap allocations (this test binary only), to show that an iteration makes none.
// GCC takes the replaced operators' malloc/free for a mismatch at inlined call sites.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
static std::atomic<long> g_allocations{0};
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace inlane {
namespace {

using test_problems::compare_solvers;
using test_problems::random_case;

// Banded LDL^T on a random quasi-definite band matrix: solve and inertia.
TEST(BandedLdlt, SolvesQuasiDefiniteBandAndCountsNegativePivots) {
  const int n = 40, b = 3;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  BandedLdlt K(n, b);
  int negative_expected = 0;
  for (int i = 0; i < n; ++i) {
    const bool dual = i % 4 == 3;  // every fourth unknown a multiplier: -(1 + |u|) on the diagonal
    negative_expected += dual;
    K.add(i, i, dual ? -(1.0 + std::abs(u(rng))) : 4.0 + u(rng));
    for (int j = std::max(0, i - b); j < i; ++j)
      if (!(dual && j % 4 == 3)) K.add(i, j, u(rng));
  }
  const Inertia in = K.factor();
  EXPECT_EQ(in.negative, negative_expected);
  EXPECT_EQ(in.zero, 0);
  std::vector<double> x(n), rhs(n), back(n);
  for (double& v : x) v = u(rng);
  K.multiply(x.data(), rhs.data());
  back = rhs;
  K.solve(back.data());
  for (int i = 0; i < n; ++i) EXPECT_NEAR(back[i], x[i], 1e-10) << i;
}

TEST(StagewiseSolver, BandFollowsTheStagesOfSpeedProblems) {
  for (std::uint64_t seed : {3u, 34u}) {  // a hard and a softened problem
    const auto c = random_case(seed);
    const SpeedProblem problem(c.definition);
    const StagewiseSolver solver(problem, speed_variable_stages(problem));
    std::printf("[ report ] %s: KKT size %d, half-bandwidth %d\n", c.describe.c_str(), solver.ordering().size,
                solver.ordering().half_bandwidth);
    EXPECT_LE(solver.ordering().half_bandwidth, c.definition.soft ? 24 : 12) << c.describe;
    EXPECT_EQ(solver.ordering().size, problem.num_variables() + problem.num_constraints()) << c.describe;
  }
}

// A few hundred seeded problems. Both converged: the same objective within 1e-6
// relative, except where the two found different local optima (the centripetal rows
// are nonconvex): those are counted and must stay rare; constraint violation <= 1e-6
// whenever the stagewise solver reports success; same active centripetal rows.
// Softened problems (infeasible starts) are counted apart (see the report in the test
// output): 28 % of them failed before the slack step, the watchdog, the magic step and
// the best acceptable iterate (stagewise_compare_bench: 1.3 % of 691 in 2000 cases).
struct Tally {
  int compared = 0, matched = 0, failed = 0;
};

TEST(StagewiseSolver, MatchesIpoptOnRandomProblems) {
  Tally hard, soft;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const auto c = random_case(seed);
    const SpeedProblem problem(c.definition);
    const auto r = compare_solvers(problem);
    if (r.stagewise.success) {
      EXPECT_LE(r.stagewise.max_violation, 1e-6) << c.describe;
    }
    if (!r.ipopt.success) continue;
    Tally& t = c.definition.soft ? soft : hard;
    ++t.compared;
    if (!r.stagewise.success) {
      ++t.failed;
      std::printf("stagewise failed: %s: %s after %d iterations (ipopt %s)\n", c.describe.c_str(),
                  r.stagewise.status.c_str(), r.stagewise.iterations, r.ipopt.status.c_str());
      continue;
    }
    if (r.objective_rel <= 1e-6) {
      ++t.matched;
      EXPECT_EQ(r.centripetal_mismatches, 0) << c.describe;
    } else {
      std::printf("different optimum: %s: ipopt f %.10g stagewise f %.10g\n", c.describe.c_str(), r.ipopt.objective,
                  r.stagewise.objective);
    }
  }
  std::printf("[ report ] hard: %d compared, %d matched, %d failed; soft: %d compared, %d matched, %d failed\n",
              hard.compared, hard.matched, hard.failed, soft.compared, soft.matched, soft.failed);
  EXPECT_GE(hard.compared + soft.compared, 180);
  EXPECT_GE(hard.matched, hard.compared * 98 / 100);
  EXPECT_EQ(hard.failed, 0);
  EXPECT_GE(soft.matched, soft.compared * 95 / 100);
}

// Regression cases from the random runs (seed, grid points). Where the stagewise solver
// fails, Ipopt's answer is checked: feasible, and no worse than a feasible point the
// stagewise solver stopped at. Where both converge to different objectives (another
// local optimum: the centripetal rows are nonconvex), both are feasible and close.
struct RegressionCase {
  std::uint64_t seed;
  int points;
};
constexpr double kIpoptViolation = 1e-5;
// Softened (200-case run), then the hard ones of the 10 000-case run
// (stagewise_compare_bench: every hard failure and every differing objective).
// Then the softened failures left after this session's fixes (2000-case run, commit
// 64ec6e4: the start needs more than the watchdog, Ipopt restores). Last, 3082: softened,
// out of iterations since the step is no longer refined (10 000-case run at 85d8b27).
constexpr RegressionCase kStagewiseFailed[] = {
    {17, 81},   {26, 81},   {27, 81},   {35, 81},   {38, 81},   {39, 81},   {42, 81},   {50, 81},
    {61, 81},   {82, 81},   {85, 81},   {93, 81},   {1230, 41}, {1384, 81}, {3150, 41}, {3748, 81},
    {5111, 81}, {5520, 41}, {5738, 81}, {7322, 81}, {383, 81},  {533, 81},  {575, 81},  {832, 81},
    {1064, 81}, {1180, 81}, {1235, 81}, {1340, 81}, {1403, 81}, {3082, 81}};
// Softened cases that failed before (the 200-case run: the row slack's step from the
// row, the dual residual stalling at gaps of 1e-12; 5372: the filter creeping with
// steps of 1e-3 until a watchdog; 268: the lagging slacks of inactive rows) and must
// now converge to Ipopt's objective (grid points as stagewise_compare_bench: 41 for
// seeds divisible by 3).
constexpr RegressionCase kSoftenedFixed[] = {
    {17, 81},  {26, 81},  {35, 81},  {38, 81},  {39, 81},  {50, 81},  {54, 41},  {61, 81},
    {82, 81},  {85, 81},  {104, 81}, {107, 81}, {127, 81}, {140, 81}, {147, 41}, {152, 81},
    {173, 81}, {181, 81}, {188, 81}, {190, 81}, {195, 41}, {268, 81}, {5372, 81}};
// Hard cases of the 10 000-case run that ran out of iterations with the l1 merit
// function; the filter line search takes over when it stalls (stagewise_solver.cpp).
constexpr RegressionCase kHardFixed[] = {{1230, 41}, {1384, 81}, {3150, 41}, {3748, 81},
                                         {5111, 81}, {5520, 41}, {5738, 81}, {7322, 81}};
// Softened cases whose filter line search failed from the infeasible start (the
// 2000-case run's failures after the watchdog): the restoration phase
// (stagewise_restoration.cpp) takes them on to Ipopt's objective. Then those of the
// 10 000-case run that cycled between the watchdog's point and its full steps (a new
// barrier ends the watchdog now).
constexpr RegressionCase kSoftenedRestored[] = {{383, 81},  {533, 81},  {575, 81},  {832, 81},  {1064, 81},
                                                {1180, 81}, {1235, 81}, {1340, 81}, {1403, 81}, {3178, 81},
                                                {3221, 81}, {3977, 81}, {6973, 81}};
constexpr RegressionCase kOtherOptimum[] = {{18, 81},   {51, 81},   {71, 81},   {72, 81},   {79, 81},   {87, 81},
                                            {100, 81},  {1678, 81}, {2720, 81}, {2866, 81}, {4693, 81}, {7228, 81},
                                            {7304, 81}, {7537, 81}, {8108, 81}};

TEST(StagewiseSolver, RegressionCasesIpoptsAnswerChecked) {
  for (const RegressionCase& rc : kStagewiseFailed) {
    const auto c = random_case(rc.seed, rc.points);
    const SpeedProblem problem(c.definition);
    const auto r = compare_solvers(problem);
    ASSERT_TRUE(r.ipopt.success) << c.describe;
    // Ipopt relaxes every bound by bound_relax_factor 1e-8 times max(1, |bound|): s
    // bounds near 100 m allow it 1.1e-6 (seed 93), the stop-line row v^2 + 2 b s <= 2 b
    // s_stop (bound ~530) 5.3e-6, which also makes its objective slightly lower there.
    EXPECT_LE(r.ipopt.max_violation, kIpoptViolation) << c.describe;
    if (r.stagewise.max_violation <= 1e-6) {
      EXPECT_LE(r.ipopt.objective, r.stagewise.objective + 1e-6 * std::abs(r.stagewise.objective)) << c.describe;
    }
    if (r.stagewise.success) {  // fixed: then it must agree
      EXPECT_LE(r.objective_rel, 1e-6) << c.describe;
    }
  }
  for (const RegressionCase& rc : kOtherOptimum) {
    const auto c = random_case(rc.seed, rc.points);
    const SpeedProblem problem(c.definition);
    const auto r = compare_solvers(problem);
    ASSERT_TRUE(r.ipopt.success) << c.describe;
    EXPECT_LE(r.ipopt.max_violation, kIpoptViolation) << c.describe;  // see above
    if (!r.stagewise.success) continue;
    EXPECT_LE(r.stagewise.max_violation, 1e-6) << c.describe;
    EXPECT_LE(r.objective_rel, 2e-2) << c.describe;  // seed 7228: 1.1e-2, the stagewise optimum lower
    std::printf("[ report ] %s: ipopt f %.9g, stagewise f %.9g\n", c.describe.c_str(), r.ipopt.objective,
                r.stagewise.objective);
  }
}

void expect_converges_to_ipopts_objective(const RegressionCase& rc, bool soft) {
  const auto c = random_case(rc.seed, rc.points);
  ASSERT_EQ(c.definition.soft, soft) << c.describe;
  const SpeedProblem problem(c.definition);
  const auto r = compare_solvers(problem);
  ASSERT_TRUE(r.ipopt.success) << c.describe;
  EXPECT_TRUE(r.stagewise.success) << c.describe << ": " << r.stagewise.status;
  EXPECT_LE(r.stagewise.max_violation, 1e-6) << c.describe;
  EXPECT_LE(r.objective_rel, 1e-6) << c.describe;
}

TEST(StagewiseSolver, CasesThatFailedConvergeToIpoptsObjective) {
  for (const RegressionCase& rc : kSoftenedFixed) expect_converges_to_ipopts_objective(rc, true);
  for (const RegressionCase& rc : kHardFixed) expect_converges_to_ipopts_objective(rc, false);
}

TEST(StagewiseSolver, SoftenedCasesRestoredConvergeToIpoptsObjective) {
  for (const RegressionCase& rc : kSoftenedRestored) expect_converges_to_ipopts_objective(rc, true);
  // Without the phase the first of them fails where its line search does (the case
  // needs it: a test that could fail).
  const auto c = random_case(kSoftenedRestored[0].seed, kSoftenedRestored[0].points);
  const SpeedProblem problem(c.definition);
  StagewiseSettings off = test_problems::tight_stagewise(true);
  off.restoration = false;
  EXPECT_FALSE(solve_stagewise(problem, off).success) << c.describe;
}

// solve_stagewise: a warm start that fails (here: multipliers of the wrong size by
// orders of magnitude) is retried cold from the same states within the budget left.
TEST(StagewiseSolver, FailedWarmStartIsRetriedCold) {
  int retried = 0;
  // Multipliers of 1e9 mislead the warm start into a failed line search (1e6 did so
  // while the step was refined: 1 of 39 seeds fails without refinement).
  const double big = 1e9;
  for (std::uint64_t seed : {2u, 4u, 5u, 7u, 12u}) {
    const auto c = random_case(seed);
    if (c.definition.soft) continue;
    const SpeedProblem problem(c.definition);
    SolveResult warm;
    warm.x.assign(problem.num_variables(), 0.0);
    problem.initial_point(warm.x.data());
    warm.lambda.assign(problem.num_constraints(), big);
    warm.z_lower.assign(problem.num_variables(), big);
    warm.z_upper.assign(problem.num_variables(), big);
    StagewiseSettings settings = SpeedPlannerSettings::default_stagewise_warm();
    settings.max_iterations = 60;
    settings.restoration = false;  // (the restoration phase rescues these warm starts: the retry is tested)
    StagewiseSolver alone(problem, speed_variable_stages(problem), settings);
    const SolveResult first = alone.solve(&warm);
    if (first.success || first.status == "Maximum_Iterations_Exceeded") continue;  // nothing to retry
    ++retried;
    const SolveResult r = solve_stagewise(problem, settings, &warm);
    const SolveResult cold = solve_stagewise(problem, SpeedPlannerSettings::default_stagewise());
    EXPECT_TRUE(r.success) << c.describe << ": " << first.status << ", then " << r.status;
    EXPECT_GT(r.iterations, first.iterations) << c.describe;  // both attempts counted
    EXPECT_NEAR(r.objective, cold.objective, 1e-4 * std::max(1.0, std::abs(cold.objective))) << c.describe;
  }
  std::printf("[ report ] %d warm starts failed and were retried\n", retried);
  EXPECT_GE(retried, 1);
}

// A solve allocates its result only: the count does not grow with the iterations.
TEST(StagewiseSolver, IterationsAllocateNothing) {
  for (std::uint64_t seed : {3u, 34u}) {  // hard and softened
    const auto c = random_case(seed);
    const SpeedProblem problem(c.definition);
    StagewiseSettings few, many;
    few.max_iterations = 2;
    many.max_iterations = 12;
    StagewiseSolver solver_few(problem, speed_variable_stages(problem), few);
    StagewiseSolver solver_many(problem, speed_variable_stages(problem), many);
    const long before_few = g_allocations.load();
    const SolveResult r_few = solver_few.solve();
    const long allocations_few = g_allocations.load() - before_few;
    const long before_many = g_allocations.load();
    const SolveResult r_many = solver_many.solve();
    const long allocations_many = g_allocations.load() - before_many;
    ASSERT_GT(r_many.iterations, r_few.iterations + 5) << c.describe;
    EXPECT_EQ(allocations_few, allocations_many) << c.describe;
    // The result's vectors and status, max_violation's scratch: a few dozen, per solve.
    EXPECT_LE(allocations_many, 64) << c.describe;
  }
}

// A solver reused for the next problem of the same structure (as SpeedPlanner keeps one
// from replan to replan) gives bitwise what a new solver gives; another structure is
// refused and leaves the solver as it was.
TEST(StagewiseSolver, ReusedSolverGivesBitwiseTheFreshResults) {
  int reused = 0, refused = 0;
  for (std::uint64_t seed : {3u, 34u, 101u, 102u, 103u}) {
    const auto c = random_case(seed);
    const SpeedProblem first(c.definition);
    StagewiseSolver kept(first, speed_variable_stages(first));
    const SolveResult before = kept.solve();
    for (double v_ref_factor : {0.9, 1.1}) {
      SpeedProblemDefinition def = c.definition;
      def.v_ref_mps *= v_ref_factor;  // another objective, the same structure
      def.start.v = std::max(0.0, def.start.v - 0.2);
      const SpeedProblem next(def);
      ASSERT_TRUE(kept.reuse(next, StagewiseSettings{})) << c.describe;
      ++reused;
      const SolveResult again = kept.solve();
      const SolveResult fresh = StagewiseSolver(next, speed_variable_stages(next)).solve();
      EXPECT_EQ(again.status, fresh.status) << c.describe;
      EXPECT_EQ(again.iterations, fresh.iterations) << c.describe;
      EXPECT_TRUE(again.x == fresh.x) << c.describe;  // bitwise
      EXPECT_TRUE(again.lambda == fresh.lambda) << c.describe;
    }
    SpeedProblemDefinition other = c.definition;
    other.soft = !other.soft;  // slack columns come or go
    if (!kept.reuse(SpeedProblem(other), StagewiseSettings{})) ++refused;
    ASSERT_TRUE(kept.reuse(first, StagewiseSettings{}));
    EXPECT_TRUE(kept.solve().x == before.x) << c.describe;
  }
  EXPECT_EQ(reused, 10);
  EXPECT_EQ(refused, 5);
}

// Different problems in parallel threads give bitwise the same answers as one by one.
TEST(StagewiseSolver, ThreadsGiveBitwiseTheSerialResults) {
  constexpr int kProblems = 8;
  std::vector<test_problems::RandomCase> cases;
  std::vector<std::unique_ptr<SpeedProblem>> problems, parallel_problems;
  for (int k = 0; k < kProblems; ++k) {
    cases.push_back(random_case(100 + k));
    problems.push_back(std::make_unique<SpeedProblem>(cases.back().definition));
    parallel_problems.push_back(std::make_unique<SpeedProblem>(cases.back().definition));
  }
  StagewiseSettings settings;
  std::vector<SolveResult> serial(kProblems), parallel(kProblems);
  for (int k = 0; k < kProblems; ++k) serial[k] = solve_stagewise(*problems[k], settings);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int k = t; k < kProblems; k += 4) parallel[k] = solve_stagewise(*parallel_problems[k], settings);
    });
  for (auto& th : threads) th.join();
  for (int k = 0; k < kProblems; ++k) {
    EXPECT_EQ(serial[k].iterations, parallel[k].iterations) << k;
    EXPECT_EQ(serial[k].status, parallel[k].status) << k;
    EXPECT_TRUE(serial[k].x == parallel[k].x) << k;  // bitwise
    EXPECT_TRUE(serial[k].lambda == parallel[k].lambda) << k;
  }
}

}  // namespace
}  // namespace inlane

namespace inlane {
namespace {

// A warm start from the plan of another start acceleration (the closed loop's: the
// car's measured a differs from the shifted plan's, so the first jerk row is off by
// 16): where the small warm barrier has not converged in 20 iterations the solve starts
// again from the same x with the cold barrier, and within the planner's 60 iterations
// reaches the cold solve's objective.
TEST(StagewiseSolver, WarmStartFromAnotherStartAccelerationConverges) {
  int restarted = 0, tried = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const auto c = random_case(seed);
    if (c.definition.soft) continue;
    const SpeedProblem before(c.definition);
    const SolveResult previous = solve_stagewise(before, SpeedPlannerSettings::default_stagewise());
    if (!previous.success) continue;
    SpeedProblemDefinition changed = c.definition;
    changed.start.a -= 1.6;
    const SpeedProblem problem(changed);
    const SolveResult cold = solve_stagewise(problem, SpeedPlannerSettings::default_stagewise());
    if (!cold.success) continue;  // the new start may leave no plan within the hard limits
    StagewiseSettings warm = SpeedPlannerSettings::default_stagewise_warm();
    warm.max_iterations = 60;
    StagewiseSolver solver(problem, speed_variable_stages(problem), warm);
    const SolveResult r = solver.solve(&previous);
    ++tried;
    if (r.iterations > 20) ++restarted;
    EXPECT_TRUE(r.success) << c.describe << ": " << r.status << " after " << r.iterations;
    if (r.success) {
      EXPECT_NEAR(r.objective, cold.objective, 1e-3 * std::max(1.0, std::abs(cold.objective))) << c.describe;
    }
  }
  std::printf("[ report ] %d warm starts from another start acceleration, %d restarted cold\n", tried, restarted);
  EXPECT_GE(tried, 5);
}

}  // namespace
}  // namespace inlane
