// libFuzzer target: knot preparation and Phase I from arbitrary points and settings.
// validate_polyline / validate_smoother_input refuse what cannot be smoothed (with a
// message); otherwise prepare_knots must not throw, its knots are finite and distinct,
// and the smoother returns a line that is finite everywhere, within max_deviation when it
// says it converged, and flagged (NotConverged with a message) when it did not.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <vector>

#include "planner/geometry/knots.hpp"
#include "planner/smoothing/guide_line_smoother.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

constexpr int kMaxPoints = 40;   // Phase I costs milliseconds per knot set: keep executions fast
constexpr int kMaxKnots = 40;  // SLSQP's windows (25 knots) still reached

std::vector<inlane::Point2> fuzz_points(FuzzedDataProvider& data) {
  const int n = data.ConsumeIntegralInRange<int>(0, kMaxPoints);
  const double scale = std::pow(10.0, inlane::fuzz::plain(data, -1.0, 3.0));  // 0.1 m to 1 km steps
  std::vector<inlane::Point2> points;
  double x = inlane::fuzz::plain(data, -1e4, 1e4), y = inlane::fuzz::plain(data, -1e4, 1e4), heading = 0.0;
  for (int i = 0; i < n; ++i) {
    if (data.ConsumeIntegralInRange<int>(0, 15) == 0) {  // an arbitrary point (edges included)
      points.push_back({inlane::fuzz::number(data, -1e5, 1e5), inlane::fuzz::number(data, -1e5, 1e5)});
      continue;
    }
    heading += inlane::fuzz::plain(data, -3.2, 3.2) * data.ConsumeProbability<double>();  // corners, reversals, duplicates
    const double step = scale * data.ConsumeProbability<double>();
    x += step * std::cos(heading);
    y += step * std::sin(heading);
    points.push_back({x, y});
  }
  return points;
}

inlane::KnotSettings fuzz_knot_settings(FuzzedDataProvider& data) {
  inlane::KnotSettings s;
  if (data.ConsumeBool()) s.spacing_m = inlane::fuzz::number(data, 0.5, 50.0);
  if (data.ConsumeBool()) s.max_turn_per_knot_rad = inlane::fuzz::number(data, 0.02, 1.0);
  if (data.ConsumeIntegralInRange<int>(0, 3) == 0) s.corner_angle_rad = inlane::fuzz::number(data, 0.05, 3.0);
  if (data.ConsumeIntegralInRange<int>(0, 3) == 0) s.min_spacing_m = inlane::fuzz::number(data, 0.2, 5.0);
  if (data.ConsumeIntegralInRange<int>(0, 3) == 0) s.max_backtrack_m = inlane::fuzz::number(data, 0.0, 3.0);
  s.round_coarse_arcs = data.ConsumeBool();
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  FuzzedDataProvider data(bytes, size);
  const std::vector<inlane::Point2> points = fuzz_points(data);
  const inlane::KnotSettings knot_settings = fuzz_knot_settings(data);
  if (!inlane::validate_polyline(points, knot_settings).empty()) return 0;
  // Spacing against length decides the knot count: skip what would take seconds.
  const double length = inlane::polyline_length(points);
  if (knot_settings.spacing_m && length / *knot_settings.spacing_m > kMaxKnots) return 0;
  if (knot_settings.max_turn_per_knot_rad && length / knot_settings.min_spacing_m > 4 * kMaxKnots) return 0;
  const std::vector<inlane::Point2> knots = inlane::prepare_knots(points, knot_settings);  // must not throw now
  INLANE_FUZZ_CHECK(knots.size() >= 2, "%zu knots from %zu valid points", knots.size(), points.size());
  for (std::size_t i = 0; i < knots.size(); ++i) {
    INLANE_FUZZ_CHECK(std::isfinite(knots[i].x) && std::isfinite(knots[i].y), "knot %zu not finite", i);
    INLANE_FUZZ_CHECK(i == 0 || std::hypot(knots[i].x - knots[i - 1].x, knots[i].y - knots[i - 1].y) > 0.0,
                      "knot %zu repeats the previous one", i);
  }
  if (knots.size() > static_cast<std::size_t>(kMaxKnots)) return 0;

  inlane::SmootherSettings settings;
  settings.max_deviation_m = data.ConsumeBool() ? 0.1 : inlane::fuzz::number(data, 0.001, 2.0);
  // Ipopt first in one execution of eight and SLSQP in one (a solve costs 60-400 ms
  // without sanitizers on these knots, 1-2 s under ASan, against 1-5 ms for the stagewise
  // solver: tests/fuzz/README.md); both are also the rungs behind a failed first solve.
  const int pick = data.ConsumeIntegralInRange<int>(0, 7);
  const int solver = pick == 0 ? 0 : pick == 1 ? 2 : 1;
  settings.solver = solver == 0 ? inlane::SmootherSolver::Ipopt
                    : solver == 1 ? inlane::SmootherSolver::Stagewise
                                  : inlane::SmootherSolver::Slsqp;
  // Iteration caps that keep a failing execution under ~0.2 s (the defaults allow 200 +
  // 500 Ipopt iterations and 2 000 SLSQP evaluations): what they stop is flagged
  // NotConverged or falls back, both checked below.
  settings.ipopt.max_iterations = 60;
  if (settings.ipopt_retry) settings.ipopt_retry->max_iterations = 100;
  settings.stagewise.max_iterations = 60;
  settings.slsqp.max_evaluations = 100;
  const bool valid = inlane::validate_smoother_input(knots, settings).empty();
  const inlane::SmoothResult r = inlane::smooth_guide_line(knots, settings);
  static const bool trace = std::getenv("INLANE_FUZZ_TRACE") != nullptr;
  if (trace) {
    std::fprintf(stderr, "trace knots=%zu solver=%d valid=%d status=%s solve_ms=%.2f attempts:", knots.size(), solver,
                 valid, inlane::to_string(r.status), r.solve_ms);
    for (const inlane::SolveAttempt& a : r.attempts)
      std::fprintf(stderr, " %s/%d/%.1fms", a.status.c_str(), a.iterations, a.solve_ms);
    std::fprintf(stderr, "\n");
  }
  INLANE_FUZZ_CHECK(valid == (r.status != inlane::SmoothStatus::ErrorInvalidInput), "validate and smooth disagree: %s",
                    r.message.c_str());
  if (!valid) return 0;
  INLANE_FUZZ_CHECK(!r.line.empty() && std::isfinite(r.line.length()) && r.line.length() > 0.0, "no usable line: %s",
                    r.message.c_str());
  INLANE_FUZZ_CHECK(r.ok() || !r.message.empty(), "not converged without a message");
  INLANE_FUZZ_CHECK(std::isfinite(r.max_deviation_m), "max_deviation %g", r.max_deviation_m);
  if (r.ok())  // the solvers' tolerance, relative to the disc
    INLANE_FUZZ_CHECK(r.max_deviation_m <= settings.max_deviation_m * (1.0 + 1e-3) + 1e-6,
                      "converged with a knot %g m off, allowed %g", r.max_deviation_m, settings.max_deviation_m);
  for (const inlane::GuidePoint& p : r.line.sample(r.line.length() / 64.0))
    INLANE_FUZZ_CHECK(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta) && std::isfinite(p.kappa) &&
                          std::isfinite(p.dkappa),
                      "non-finite sample at s = %g", p.s);
  return 0;
}
