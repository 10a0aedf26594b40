#include "sim/jobs/smooth_job.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "planner/geometry/knots.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/jobs/job_knots.hpp"
#include "sim/io/number_text.hpp"

namespace inlane::sim {
namespace {
constexpr double kMaxSamples = 1e6;  // output rows; a tiny --step would never end
// Below a millimetre Ipopt meets invalid numbers (1e-300: every rung fails); above a
// kilometre the discs no longer describe a road.
constexpr double kMinDeviation_m = 1e-3;
constexpr double kMaxDeviation_m = 1e3;
constexpr double kMinSpacing_m = 0.1;  // finer knots only slow Phase I (and 1e-300 overflows the count)
}  // namespace

SmoothJobReport run_smooth_job(const SmoothJob& job) {
  if (!std::isfinite(job.step_m) || !(job.step_m > 0.0))
    throw std::runtime_error("--step: expected a finite number > 0, got " + number_text(job.step_m));
  if (!(job.max_deviation_m >= kMinDeviation_m && job.max_deviation_m <= kMaxDeviation_m))
    throw std::runtime_error("--max-deviation: expected metres in [" + number_text(kMinDeviation_m) + ", " +
                             number_text(kMaxDeviation_m) + "], got " + number_text(job.max_deviation_m));
  if (job.spacing_m && (!std::isfinite(*job.spacing_m) || !(*job.spacing_m >= kMinSpacing_m)))
    throw std::runtime_error("--spacing: expected a finite number >= " + number_text(kMinSpacing_m) + " m, got " +
                             number_text(*job.spacing_m));

  KnotSettings knot_settings;
  knot_settings.spacing_m = job.spacing_m;
  const std::vector<Point2> knots = read_job_knots(job.knots_path, knot_settings);

  SmootherSettings settings;
  settings.max_deviation_m = job.max_deviation_m;
  settings.solver = job.solver;
  SmoothJobReport report;
  report.result = smooth_guide_line(knots, settings);
  report.knots = static_cast<int>(knots.size());
  if (report.result.status == SmoothStatus::ErrorInvalidInput)
    throw std::runtime_error(job.knots_path + ": " + report.result.message);

  // A step far below the line's length would sample it without end (and fill the disk).
  const double sample_count = report.result.line.length() / job.step_m;
  if (sample_count > kMaxSamples)
    throw std::runtime_error("--step: expected at most " + number_text(kMaxSamples) + " samples of the " +
                             number_text(report.result.line.length()) + " m line, got " + number_text(sample_count));
  const std::vector<GuidePoint> samples = report.result.line.sample(job.step_m);
  std::ostringstream csv;
  csv << "s,x,y,theta,kappa,dkappa\n" << std::setprecision(10);
  for (const GuidePoint& p : samples) {
    csv << p.s << ',' << p.x << ',' << p.y << ',' << p.theta << ',' << p.kappa << ',' << p.dkappa << '\n';
    report.max_abs_kappa = std::max(report.max_abs_kappa, std::abs(p.kappa));
  }
  write_file_atomically(job.out_path, csv.str());

  const SmoothResult& r = report.result;
  nlohmann::ordered_json summary;
  summary["solver"] = to_string(r.solver);
  summary["status"] = to_string(r.status);
  summary["solver_status"] = r.solver_status;
  summary["iterations"] = r.iterations;
  summary["solve_ms"] = r.solve_ms;
  summary["knots"] = report.knots;
  summary["length"] = r.line.length();
  summary["max_deviation"] = r.max_deviation_m;
  summary["max_abs_kappa"] = report.max_abs_kappa;
  if (!r.ok()) summary["message"] = r.message;
  report.summary_json = summary.dump();
  return report;
}

}  // namespace inlane::sim
