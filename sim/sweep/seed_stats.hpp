#pragma once
// Statistics of one metric over the seeds of a sweep group: mean, sample standard
// deviation, min, max and the 95 % confidence interval of the mean (Student t, n-1 dof).
#include <vector>

namespace inlane::sim {

struct SeedStats {
  int n = 0;
  double mean = 0.0, sd = 0.0, min = 0.0, max = 0.0;
  double ci_low = 0.0, ci_high = 0.0;  // mean -/+ t * sd / sqrt(n); equal to mean when n < 2 (sd 0)
};

// Non-finite values (a metric the run did not have, e.g. min gap without a leader) are
// left out; n counts the rest. All zero with n = 0 when none is left.
SeedStats seed_stats(const std::vector<double>& values);

// The 97.5 % quantile of Student's t with `dof` degrees of freedom (two-sided 95 %):
// tabulated for 1..30, 40, 60, 120 and infinity, interpolated in 1/dof between them.
double t_quantile_975(int dof);

}  // namespace inlane::sim
