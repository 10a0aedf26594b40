#pragma once
// Runs fn(0), ..., fn(n - 1) on up to `threads` threads (the caller's among them), each
// taking the next index as it finishes one; returns when all are done. Threads live for
// one call: no idle worker spins between the steps of a run, which on a machine shared
// with other jobs cost more than starting them (OpenMP's default wait policy: 55 % more
// CPU time for the same fleet run here). fn must not throw.
#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace inlane::sim {

template <typename Fn>
void parallel_for(int n, int threads, const Fn& fn) {
  std::atomic<int> next{0};
  const auto work = [&]() {
    for (int i = next++; i < n; i = next++) fn(i);
  };
  std::vector<std::thread> helpers;
  const int extra = std::min(threads, n) - 1;
  helpers.reserve(std::max(extra, 0));
  for (int k = 0; k < extra; ++k) helpers.emplace_back(work);
  work();
  for (std::thread& helper : helpers) helper.join();
}

}  // namespace inlane::sim
