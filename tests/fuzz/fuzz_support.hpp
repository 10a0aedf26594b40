#pragma once
// Shared by the fuzz targets: numbers that reach the edges (NaN, inf, 1e308, 0, -0,
// denormals) as often as ordinary ones, and a check that aborts with a message (libFuzzer
// then keeps the input as a crash artifact).
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace inlane::fuzz {

// One in eight draws is an edge value; the rest are uniform in [lo, hi].
inline double number(FuzzedDataProvider& data, double lo, double hi) {
  if (data.ConsumeIntegralInRange<int>(0, 7) == 0) {
    constexpr double kEdges[] = {std::numeric_limits<double>::quiet_NaN(),
                                 std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity(),
                                 1e308, -1e308, 0.0, -0.0, 1e-310, -1e-300, 1e20, -1e20};
    return kEdges[data.ConsumeIntegralInRange<std::size_t>(0, std::size(kEdges) - 1)];
  }
  return lo + (hi - lo) * data.ConsumeProbability<double>();
}

// Uniform in [lo, hi], never an edge value (for what the target must keep in range).
inline double plain(FuzzedDataProvider& data, double lo, double hi) { return lo + (hi - lo) * data.ConsumeProbability<double>(); }

#define INLANE_FUZZ_CHECK(condition, ...)                                     \
  do {                                                                        \
    if (!(condition)) {                                                       \
      std::fprintf(stderr, "fuzz check failed: %s: ", #condition);            \
      std::fprintf(stderr, __VA_ARGS__);                                      \
      std::fprintf(stderr, "\n");                                             \
      std::abort();                                                           \
    }                                                                         \
  } while (0)

}  // namespace inlane::fuzz
