// The randomised batch at scale (issue 15): BM_RandomBatch/<cases>/<first rung: 0 Ipopt,
// 1 stagewise> plans every case of tests/reliability/random_batch.hpp cold and replans it
// warm, and reports the tally as counters (plans, kept, flagged, unflagged violations,
// non-finite) and in full on stderr. The first seed is $INLANE_BATCH_SEED (default 1), so
// that two processes can share the cores:
//   INLANE_BATCH_SEED=1 build/tests/random_batch_bench --benchmark_filter='BM_RandomBatch/50000/0/'
//   INLANE_BATCH_SEED=50001 build/tests/random_batch_bench --benchmark_filter='BM_RandomBatch/50000/0/'
// One iteration each: a batch is a measurement of the planner's reliability, its time a
// by-product (cases per second on this machine).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>

#include "tests/reliability/random_batch.hpp"

namespace {

void BM_RandomBatch(benchmark::State& state) {
  const char* seed_text = std::getenv("INLANE_BATCH_SEED");
  const std::uint64_t first_seed = seed_text ? std::strtoull(seed_text, nullptr, 10) : 1;
  const auto rung = state.range(1) == 1 ? inlane::reliability::FirstRung::Stagewise : inlane::reliability::FirstRung::Ipopt;
  inlane::reliability::BatchTally tally;
  for (auto _ : state) tally = inlane::reliability::run_batch(first_seed, state.range(0), rung);
  std::cerr << "seeds " << first_seed << ".." << first_seed + state.range(0) - 1 << ": " << tally.summary() << '\n';
  if (!tally.worst_unflagged_case.empty()) std::cerr << "worst unflagged: " << tally.worst_unflagged_case << '\n';
  if (!tally.worst_between_case.empty()) std::cerr << "worst between grid points: " << tally.worst_between_case << '\n';
  for (const auto& f : tally.failures) std::cerr << "FAILED " << f << '\n';
  state.counters["cases"] = static_cast<double>(tally.cases);
  state.counters["plans"] = static_cast<double>(tally.plans);
  state.counters["kept_limits"] = static_cast<double>(tally.kept_limits);
  state.counters["flagged"] = static_cast<double>(tally.flagged);
  state.counters["flagged_violating"] = static_cast<double>(tally.flagged_violating);
  state.counters["unflagged_violations"] = static_cast<double>(tally.unflagged_violations);
  state.counters["non_finite"] = static_cast<double>(tally.non_finite);
  state.counters["between_over_1e-6"] = static_cast<double>(tally.between_over_tolerance);
  state.counters["ms_per_case"] = 1000.0 * tally.seconds / static_cast<double>(tally.cases);
}
BENCHMARK(BM_RandomBatch)
    ->ArgsProduct({{1000, 10000, 50000, 100000}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
