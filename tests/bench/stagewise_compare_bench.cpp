// The stagewise interior-point solver against Ipopt on many seeded random Phase II
// problems (tests/support/random_speed_problems.hpp), both solved tight
// (tests/support/solver_comparison.hpp). Not a timing: one pass, statistics on stdout:
// cases where both converged, objective agreement (1e-6 relative), violations, active
// centripetal rows, failures of either solver (seeds listed, for regression tests).
// Run: stagewise_compare_bench --benchmark_filter=BM_StagewiseVsIpopt/10000
// (about 10 minutes on a 2-core machine); first_seed shifts the seed range.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/support/random_speed_problems.hpp"
#include "tests/support/solver_comparison.hpp"

namespace {

using namespace inlane;

struct Stats {
  int cases = 0, ipopt_failed = 0, stagewise_failed = 0, both_failed = 0, compared = 0, matched = 0;
  int violation_over = 0, active_set_differs = 0;
  double worst_rel = 0.0, worst_violation = 0.0;
  std::vector<double> rels;
  std::vector<std::string> notes;
  void print(const char* label) const {
    std::vector<double> sorted = rels;
    std::sort(sorted.begin(), sorted.end());
    const auto q = [&](double p) { return sorted.empty() ? 0.0 : sorted[static_cast<size_t>(p * (sorted.size() - 1))]; };
    std::printf("%s: %d cases; ipopt failed %d, stagewise failed %d, both %d; both converged %d: objective within "
                "1e-6 rel %d (%.2f %%), rel diff median %.1e p99 %.1e max %.1e; stagewise violation > 1e-6: %d (max "
                "%.1e); centripetal active set differs (among matched): %d\n",
                label, cases, ipopt_failed, stagewise_failed, both_failed, compared, matched,
                compared ? 100.0 * matched / compared : 0.0, q(0.5), q(0.99), worst_rel, violation_over,
                worst_violation, active_set_differs);
  }
};

void tally(Stats& s, const test_problems::RandomCase& c, const test_problems::Comparison& r) {
  ++s.cases;
  if (r.stagewise.success) {
    s.worst_violation = std::max(s.worst_violation, r.stagewise.max_violation);
    if (r.stagewise.max_violation > 1e-6) ++s.violation_over;
  }
  if (!r.ipopt.success || !r.stagewise.success) {
    ++(!r.ipopt.success && !r.stagewise.success ? s.both_failed : !r.ipopt.success ? s.ipopt_failed : s.stagewise_failed);
    s.notes.push_back(c.describe + ": ipopt " + r.ipopt.status + ", stagewise " + r.stagewise.status);
    return;
  }
  ++s.compared;
  s.rels.push_back(r.objective_rel);
  s.worst_rel = std::max(s.worst_rel, r.objective_rel);
  if (r.objective_rel <= 1e-6) {
    ++s.matched;
    if (r.centripetal_mismatches > 0) ++s.active_set_differs;
  } else {
    s.notes.push_back(c.describe + ": objectives differ, ipopt " + std::to_string(r.ipopt.objective) + ", stagewise " +
                      std::to_string(r.stagewise.objective));
  }
}

void BM_StagewiseVsIpopt(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const std::uint64_t first_seed = 1;
  Stats hard, soft;
  for (auto _ : state) {
    for (int k = 0; k < count; ++k) {
      const std::uint64_t seed = first_seed + k;
      const auto c = test_problems::random_case(seed, seed % 3 == 0 ? 41 : 81);
      const SpeedProblem problem(c.definition);
      tally(c.definition.soft ? soft : hard, c, test_problems::compare_solvers(problem));
    }
  }
  hard.print("hard");
  soft.print("softened");
  for (const Stats* s : {&hard, &soft})
    for (const std::string& note : s->notes) std::printf("  %s\n", note.c_str());
  state.counters["hard_matched"] = hard.matched;
  state.counters["hard_compared"] = hard.compared;
  state.counters["soft_matched"] = soft.matched;
  state.counters["soft_compared"] = soft.compared;
}
BENCHMARK(BM_StagewiseVsIpopt)->Arg(200)->Arg(2000)->Arg(10000)->Iterations(1)->Unit(benchmark::kSecond);

// Not a statistic: the iterations of one random case, for a failure the comparison listed:
//   STAGEWISE_TRACE_SEED=k [STAGEWISE_TRACE_IPOPT=1] stagewise_compare_bench --benchmark_filter=Trace
void BM_StagewiseTrace(benchmark::State& state) {
  const char* seed = std::getenv("STAGEWISE_TRACE_SEED");
  if (!seed) {
    state.SkipWithError("set STAGEWISE_TRACE_SEED");
    return;
  }
  const std::uint64_t k = std::stoull(seed);
  const auto c = test_problems::random_case(k, k % 3 == 0 ? 41 : 81);  // as BM_StagewiseVsIpopt
  const SpeedProblem problem(c.definition);
  auto settings = test_problems::tight_stagewise(problem.definition().soft);
  settings.on_iteration = [](const StagewiseIteration& it) {
    std::printf("%3d%s mu %.1e err %.2e alpha %.2e/%.2e dw %.1e nu %.1e f %.10g theta %.2e\n", it.iteration,
                it.restoration ? "r" : " ", it.mu,
                it.error, it.alpha, it.alpha_max, it.delta_w, it.nu, it.objective, it.infeasibility);
  };
  for (auto _ : state) {
    const auto r = solve_stagewise(problem, settings);
    std::printf("%s: %s after %d iterations, f %.10g\n", c.describe.c_str(), r.status.c_str(), r.iterations,
                r.objective);
    if (std::getenv("STAGEWISE_TRACE_IPOPT")) {  // Ipopt's own iteration output, for comparison
      auto ipopt = test_problems::reference_ipopt();
      ipopt.print_level = 5;
      solve_ipopt(problem, ipopt);
    }
  }
}
BENCHMARK(BM_StagewiseTrace)->Iterations(1);

// Not a statistic: the comparison of BM_StagewiseVsIpopt on the listed seeds only, one
// line each (for the failures it listed, after a change):
//   STAGEWISE_SEEDS=383,1021 stagewise_compare_bench --benchmark_filter=Seeds
void BM_StagewiseSeeds(benchmark::State& state) {
  const char* list = std::getenv("STAGEWISE_SEEDS");
  if (!list) {
    state.SkipWithError("set STAGEWISE_SEEDS");
    return;
  }
  for (auto _ : state) {
    Stats hard, soft;
    for (const char* p = list; *p;) {
      char* end = nullptr;
      const std::uint64_t k = std::strtoull(p, &end, 10);
      if (end == p) break;
      p = *end ? end + 1 : end;
      const auto c = test_problems::random_case(k, k % 3 == 0 ? 41 : 81);
      const SpeedProblem problem(c.definition);
      const auto r = test_problems::compare_solvers(problem);
      tally(c.definition.soft ? soft : hard, c, r);
      std::printf("%s: ipopt %s (%d it), stagewise %s (%d it), rel %.1e\n", c.describe.c_str(), r.ipopt.status.c_str(),
                  r.ipopt.iterations, r.stagewise.status.c_str(), r.stagewise.iterations, r.objective_rel);
    }
    hard.print("hard");
    soft.print("softened");
  }
}
BENCHMARK(BM_StagewiseSeeds)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
