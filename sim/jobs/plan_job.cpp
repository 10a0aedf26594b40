#include "sim/jobs/plan_job.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "planner/smoothing/guide_line_smoother.hpp"
#include "planner/solvers/nlp.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/io/number_text.hpp"
#include "sim/io/obstacles_csv.hpp"
#include "sim/jobs/job_knots.hpp"

namespace inlane::sim {
namespace {

bool finite(double x) { return std::isfinite(x); }

SmoothResult phase_one(const PlanJob& job) {
  std::vector<Point2> knots;
  try {
    knots = read_job_knots(job.knots_path);
  } catch (const std::runtime_error& e) {
    throw PlanInputError(e.what());
  }
  SmoothResult smooth = smooth_guide_line(knots);
  if (smooth.status == SmoothStatus::ErrorInvalidInput) throw PlanInputError(job.knots_path + ": " + smooth.message);
  if (smooth.line.empty()) throw PlanRunError("Phase I produced no guide line: " + smooth.message);
  return smooth;
}

// s_max behind the lead while it is there.
void bound_by_lead(const LeadVehicle& lead, double buffer_m, SpeedPlannerInput& in) {
  const int n = in.num_points();
  in.s_max.assign(n, kNlpInfinity);
  for (int i = 0; i < n; ++i) {
    const double t = i * in.dt_s;
    if (t <= lead.until_s + 1e-9) in.s_max[i] = lead.gap0_m + lead.speed_mps * t - buffer_m;
  }
}

// The path-time graph of the obstacles file narrows in's s bounds; returns its decisions.
nlohmann::json bound_by_obstacles(const PlanJob& job, const GuideLine& line, SpeedPlannerInput& in) {
  if (!finite(job.ego.length_m) || job.ego.length_m <= 0.0)
    throw PlanInputError("--ego-length: expected a finite number > 0");
  if (!finite(job.ego.width_m) || job.ego.width_m <= 0.0)
    throw PlanInputError("--ego-width: expected a finite number > 0");
  std::vector<PredictedVehicle> predictions;
  try {
    predictions = read_obstacles_csv(job.obstacles_path);
  } catch (const std::runtime_error& e) {
    throw PlanInputError(e.what());
  }
  PathTimeOptions options;
  options.standstill_buffer_m = job.buffer_m;
  options.time_gap_s = job.time_gap_s;
  options.ego_max_speed_mps = in.limits.v_max_mps;
  options.ego_max_accel_mps2 = in.limits.a_max_mps2;
  options.ego_max_decel_mps2 = -in.limits.a_min_mps2;
  const int n = in.num_points();
  const TimeGrid grid{0.0, in.dt_s, n};
  if (const std::string e = validate_input(job.ego, 0.0, in.start.v, predictions, grid, options); !e.empty())
    throw PlanInputError(job.obstacles_path + ": " + e);
  const PathTimeGraph graph = build_path_time_graph(line, job.ego, 0.0, in.start.v, predictions, grid, options);
  if (in.s_max.empty()) in.s_max.assign(n, kNlpInfinity);
  in.s_min.assign(n, -kNlpInfinity);
  for (int i = 0; i < n; ++i) {
    in.s_max[i] = std::min(in.s_max[i], graph.s_max[i]);
    in.s_min[i] = std::min(graph.s_min[i], in.s_max[i]);
  }
  nlohmann::json decisions = nlohmann::json::array();
  for (const ObstacleDecisionRecord& d : graph.decisions)
    decisions.push_back({{"id", d.id}, {"decision", to_string(d.decision)}, {"reason", to_string(d.reason)}});
  return decisions;
}

std::string trajectory_csv(const PlanResult& plan, const CurvatureFunction& kappa_of) {
  std::ostringstream out;
  out.precision(10);
  out << "t,s,v,a,jerk,kappa,ac\n";
  for (const TrajectoryPoint& p : plan.trajectory) {
    const double kappa = kappa_of(p.s).kappa;
    out << p.t << ',' << p.s << ',' << p.v << ',' << p.a << ',' << p.jerk << ',' << kappa << ',' << p.v * p.v * kappa
        << '\n';
  }
  return out.str();
}

nlohmann::json summary_of(const PlanResult& plan, const CurvatureFunction& kappa_of, const SmoothResult& smooth) {
  double max_abs_ac = 0.0, max_abs_jerk = 0.0;
  for (const TrajectoryPoint& p : plan.trajectory) {
    max_abs_ac = std::max(max_abs_ac, std::abs(p.v * p.v * kappa_of(p.s).kappa));
    max_abs_jerk = std::max(max_abs_jerk, std::abs(p.jerk));
  }
  return {
      {"rung", to_string(plan.rung)},
      {"status", to_string(plan.status)},
      {"iterations", plan.iterations},
      {"solve_ms", plan.solve_ms},
      {"total_ms", plan.total_ms},
      {"distance", plan.trajectory.back().s - plan.trajectory.front().s},
      {"max_abs_ac", max_abs_ac},
      {"max_abs_jerk", max_abs_jerk},
      {"max_violation", plan.max_violation},
      {"objective", plan.objective},
      {"message", plan.message},
      {"phase1_status", to_string(smooth.status)},
  };
}

}  // namespace

std::string run_plan_job(PlanJob job) {
  const SmoothResult smooth = phase_one(job);
  const GuideLine& line = smooth.line;
  SpeedPlannerInput& in = job.input;
  // The plan runs along the guide line only: a stop beyond its end cannot be reached.
  if (in.task == SpeedTask::Stop && in.stop_s > line.length())
    throw PlanInputError("--stop-s: expected an arc length within the guide line (0 to " +
                         number_text(line.length()) + " m), got " + number_text(in.stop_s));
  in.start.s = 0.0;
  SpeedPlanner planner(line, job.settings);
  if (const std::string e = planner.validate_input(in); !e.empty()) throw PlanInputError(e);
  if (job.lead) bound_by_lead(*job.lead, job.buffer_m, in);
  nlohmann::json decisions;
  if (!job.obstacles_path.empty()) decisions = bound_by_obstacles(job, line, in);

  const PlanResult plan = planner.plan(in);
  if (plan.status == PlanStatus::InvalidInput) throw PlanInputError(plan.message.empty() ? "no plan" : plan.message);
  if (plan.trajectory.empty()) throw PlanRunError(plan.message.empty() ? "no plan" : plan.message);
  const CurvatureFunction kappa_of = curvature_of(line);
  try {
    write_file_atomically(job.out_path, trajectory_csv(plan, kappa_of));
  } catch (const std::runtime_error& e) {
    throw PlanInputError(std::string("--out: ") + e.what());
  }
  nlohmann::json summary = summary_of(plan, kappa_of, smooth);
  if (!job.obstacles_path.empty()) summary["obstacles"] = decisions;
  return summary.dump();
}

}  // namespace inlane::sim
