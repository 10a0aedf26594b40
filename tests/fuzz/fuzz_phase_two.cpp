// libFuzzer target: Phase II (SpeedPlanner::validate_input, then plan) from arbitrary
// limits, starts, tasks, weights and path-time bounds on four roads (straight, U-turn,
// hairpin, S-bend). What validate_input refuses must come back InvalidInput with no
// trajectory; everything else gets a full, finite trajectory. An Optimal or Feasible one
// that breaks a limit at the grid points (tests/reliability/plan_checker.hpp) is printed,
// and aborts with INLANE_FUZZ_STRICT=1.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <memory>
#include <vector>

#include "planner/speed/speed_planner.hpp"
#include "tests/fuzz/fuzz_support.hpp"
#include "tests/reliability/plan_checker.hpp"
#include "tests/support/guide_lines.hpp"

namespace {

using inlane::fuzz::number;
using inlane::fuzz::plain;
namespace lines = inlane::test_lines;

// Bounds that keep an execution in milliseconds under ASan (tests/fuzz/README.md): the
// closed loop's grid (8 s at 0.1 s); SLSQP, first or behind Ipopt, only on short grids (its
// condensed problem is dense: 180 ms to 2.5 s at 81 points, one iteration of its
// least-squares subproblem costing seconds, which no evaluation cap bounds); and
// the closed loop's iteration cap per replan (15): an infeasible start otherwise costs 100
// iterations of the stagewise solver and Ipopt (1 s under ASan) before the braking rung.
constexpr int kMaxPoints = 81;
constexpr int kMaxSlsqpPoints = 21;
constexpr int kMaxIterations = 15;
constexpr int kMaxSlsqpEvaluations = 100;

const std::vector<inlane::GuideLine>& roads() {
  static const std::vector<inlane::GuideLine> all = [] {
    std::vector<inlane::GuideLine> r;
    r.push_back(lines::straight_line(400.0));
    r.push_back(lines::chained_line({{0, 0, 0, 0, 0}, {0, 0, 0, 0.1, 0}, {0, 0, lines::kPi, 0.1, 0}, {0, 0, lines::kPi, 0, 0},
                                     {0, 0, lines::kPi, 0, 0}},
                                    {50.0, lines::kPi * 10.0 - 10.0, 10.0, 200.0}));  // ~ the paper's U-turn
    r.push_back(lines::hairpin_line(60.0, 20.0));
    r.push_back(lines::chained_line({{0, 0, 0, 0, 0}, {0, 0, 0.6, 0.04, 0}, {0, 0, -0.6, -0.04, 0}, {0, 0, 0, 0, 0},
                                     {0, 0, 0, 0, 0}},
                                    {30.0, 30.0, 30.0, 300.0}));  // S-bend
    return r;
  }();
  return all;
}

std::vector<double> fuzz_bounds(FuzzedDataProvider& data, int n, double s0, bool upper) {
  std::vector<double> b;
  if (data.ConsumeIntegralInRange<int>(0, 2) != 0) return b;
  const double sign = upper ? 1.0 : -1.0, gap = number(data, -20.0, 80.0), speed = plain(data, 0.0, 25.0);
  const double from = plain(data, 0.0, 1.0);
  b.assign(n, sign * inlane::kNlpInfinity);
  for (int i = 0; i < n; ++i) {
    if (data.ConsumeIntegralInRange<int>(0, 30) == 0) b[i] = number(data, -50.0, 200.0);  // an odd point
    else if (i >= from * n) b[i] = s0 + sign * gap + speed * i * 0.1;
  }
  return b;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  FuzzedDataProvider data(bytes, size);
  const std::size_t road = data.ConsumeIntegralInRange<std::size_t>(0, roads().size() - 1);
  const inlane::GuideLine& line = roads()[road];
  // The first rung: Ipopt in one execution of eight (under ASan its solve at 81 points costs
  // ~30 ms CPU, mostly its own setup and MUMPS; it is also the rung behind a failed
  // stagewise solve), SLSQP in two (on short grids), the stagewise solver in the rest.
  const int pick = data.ConsumeIntegralInRange<int>(0, 7);
  const int first = pick == 0 ? 0 : pick <= 5 ? 1 : 2;
  inlane::SpeedPlannerInput in;
  in.limits.v_max_mps = number(data, 1.0, 40.0);
  in.limits.a_min_mps2 = number(data, -8.0, -0.5);
  in.limits.a_max_mps2 = number(data, 0.5, 4.0);
  in.limits.jerk_min_mps3 = number(data, -10.0, -0.5);
  in.limits.jerk_max_mps3 = number(data, 0.5, 10.0);
  in.limits.ac_max_mps2 = number(data, 0.5, 5.0);
  in.weights = inlane::preset_weights(data.ConsumeBool() ? inlane::SpeedPreset::Sport : inlane::SpeedPreset::Comfort);
  if (data.ConsumeIntegralInRange<int>(0, 3) == 0) in.weights.jerk = number(data, 0.0, 100.0);
  if (data.ConsumeIntegralInRange<int>(0, 3) == 0) in.weights.ref_speed = number(data, 0.0, 100.0);
  in.start = {number(data, -5.0, 150.0), number(data, 0.0, 35.0), number(data, -5.0, 3.0)};
  in.v_ref_mps = number(data, 0.0, 35.0);
  in.dt_s = data.ConsumeBool() ? 0.1 : number(data, 0.05, 0.5);
  in.horizon_s = data.ConsumeBool() ? 8.0 : number(data, 0.0, 12.0);
  if (in.num_points() > kMaxPoints) return 0;
  if (data.ConsumeIntegralInRange<int>(0, 3) == 0) {
    in.task = inlane::SpeedTask::Stop;
    in.stop_s = in.start.s + number(data, -5.0, 150.0);
  }
  const int n = in.num_points();
  in.s_max = fuzz_bounds(data, n, in.start.s, true);
  in.s_min = fuzz_bounds(data, n, in.start.s, false);

  inlane::SpeedPlannerSettings settings;
  const bool slsqp_first = first == 2 && n <= kMaxSlsqpPoints;
  settings.use_stagewise = first == 1 || (first == 2 && !slsqp_first);
  settings.use_ipopt = !slsqp_first;
  settings.use_slsqp = n <= kMaxSlsqpPoints;
  settings.ipopt.max_iterations = kMaxIterations;
  settings.stagewise.max_iterations = kMaxIterations;
  settings.slsqp.max_evaluations = kMaxSlsqpEvaluations;

  inlane::SpeedPlanner planner(line, settings);
  const bool valid = planner.validate_input(in).empty();
  static const bool trace = std::getenv("INLANE_FUZZ_TRACE") != nullptr;
  if (trace)
    std::fprintf(stderr, "trace road %zu limits v %.17g a [%.17g, %.17g] jerk [%.17g, %.17g] ac %.17g start (%.17g, %.17g, "
                 "%.17g) dt %.17g horizon %.17g v_ref %.17g weights jerk %.17g ref %.17g task %d stop %.17g bounds %zu/%zu\n",
                 road, in.limits.v_max_mps, in.limits.a_min_mps2, in.limits.a_max_mps2, in.limits.jerk_min_mps3,
                 in.limits.jerk_max_mps3, in.limits.ac_max_mps2, in.start.s, in.start.v, in.start.a, in.dt_s, in.horizon_s,
                 in.v_ref_mps, in.weights.jerk, in.weights.ref_speed, static_cast<int>(in.task), in.stop_s, in.s_min.size(),
                 in.s_max.size());
  const inlane::PlanResult plan = planner.plan(in);
  if (trace)
    std::fprintf(stderr, "trace n=%d first=%d valid=%d status=%s rung=%s it=%d total_ms=%.2f solve_ms=%.2f | %s\n", n, first,
                 valid, inlane::to_string(plan.status), inlane::to_string(plan.rung), plan.iterations, plan.total_ms,
                 plan.solve_ms, plan.message.c_str());
  if (!valid) {
    INLANE_FUZZ_CHECK(plan.status == inlane::PlanStatus::InvalidInput && plan.trajectory.empty(),
                      "refused input planned: status %s", inlane::to_string(plan.status));
    return 0;
  }
  INLANE_FUZZ_CHECK(plan.status != inlane::PlanStatus::InvalidInput, "valid input refused: %s", plan.message.c_str());
  const inlane::reliability::PlanCheck check = inlane::reliability::check_plan(in, plan, inlane::curvature_of(line));
  INLANE_FUZZ_CHECK(check.finite && check.sized, "%s: %s (rung %s, %s)", inlane::to_string(plan.status),
                    check.describe().c_str(), inlane::to_string(plan.rung), plan.message.c_str());
  // An unflagged limit violation is the randomised batch's question (tests/reliability), where
  // the planner has known rare cases (README, Reliability): fatal here only when asked, so that
  // ctest's short runs stay about crashes, sanitizer reports, NaN and broken contracts.
  if (!check.ok()) {
    static const bool strict = std::getenv("INLANE_FUZZ_STRICT") != nullptr;
    INLANE_FUZZ_CHECK(!strict, "%s: %s (rung %s, %s)", inlane::to_string(plan.status), check.describe().c_str(),
                      inlane::to_string(plan.rung), plan.message.c_str());
    static int reported = 0;
    if (reported++ < 5)
      std::fprintf(stderr, "unflagged violation (not fatal without INLANE_FUZZ_STRICT): %s\n", check.describe().c_str());
  }
  return 0;
}
