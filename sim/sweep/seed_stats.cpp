#include "sim/sweep/seed_stats.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

namespace inlane::sim {
namespace {

// t_{0.975, dof} to four decimals (any statistics table); tests/unit check them against
// a numerical integral of the t density.
constexpr double kT975[] = {12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281,
                            2.2010,  2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860,
                            2.0796,  2.0739, 2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
struct TailPoint {
  double dof;
  double t;
};
constexpr TailPoint kTail[] = {{30, 2.0423}, {40, 2.0211}, {60, 2.0003}, {120, 1.9799}, {INFINITY, 1.9600}};

}  // namespace

double t_quantile_975(int dof) {
  if (dof < 1) throw std::invalid_argument("t quantile: dof must be >= 1");
  if (dof <= 30) return kT975[dof - 1];
  // Between tabulated points t is nearly linear in 1/dof (the tables' own advice).
  for (size_t i = 1; i < std::size(kTail); ++i) {
    if (dof > kTail[i].dof) continue;
    const double x0 = 1.0 / kTail[i - 1].dof, x1 = 1.0 / kTail[i].dof, x = 1.0 / dof;
    return kTail[i - 1].t + (kTail[i].t - kTail[i - 1].t) * (x - x0) / (x1 - x0);
  }
  return kTail[std::size(kTail) - 1].t;
}

SeedStats seed_stats(const std::vector<double>& values) {
  std::vector<double> finite;
  std::copy_if(values.begin(), values.end(), std::back_inserter(finite), [](double v) { return std::isfinite(v); });
  SeedStats stats;
  stats.n = static_cast<int>(finite.size());
  if (stats.n == 0) return stats;
  double sum = 0.0;
  for (const double v : finite) sum += v;
  stats.mean = sum / stats.n;
  double squares = 0.0;
  for (const double v : finite) squares += (v - stats.mean) * (v - stats.mean);
  stats.sd = stats.n > 1 ? std::sqrt(squares / (stats.n - 1)) : 0.0;
  const auto [low, high] = std::minmax_element(finite.begin(), finite.end());
  stats.min = *low;
  stats.max = *high;
  const double half_width = stats.n > 1 ? t_quantile_975(stats.n - 1) * stats.sd / std::sqrt(stats.n) : 0.0;
  stats.ci_low = stats.mean - half_width;
  stats.ci_high = stats.mean + half_width;
  return stats;
}

}  // namespace inlane::sim
