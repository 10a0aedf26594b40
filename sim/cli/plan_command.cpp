// `inlane plan`: both phases offline, the paper's experiments. Knots -> Phase I guide
// line -> Phase II speed plan from s = 0, written as TRAJ.csv (t,s,v,a,jerk,kappa,ac)
// and summarised as one line of JSON on stdout.
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "planner/guide_line_smoother.hpp"
#include "planner/nlp.hpp"
#include "planner/path_time_graph.hpp"
#include "planner/speed_planner.hpp"
#include "sim/atomic_file.hpp"
#include "sim/cli/commands.hpp"
#include "sim/number_text.hpp"
#include "sim/knots_csv.hpp"
#include "sim/obstacles_csv.hpp"

namespace inlane::cli {
namespace po = boost::program_options;

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;
constexpr double kMaxGridSteps = 20000.0;  // Phase II's own limit (SpeedPlanner::validate_input)

const char* kUsage =
    "usage: inlane plan --knots FILE.csv [--v0 15] [--a0 0] [--vref 20] [--horizon 18] [--dt 0.1]\n"
    "                   [--preset comfort|sport] [--task cruise|stop] [--stop-s 130]\n"
    "                   [--lead S0,V,T_END] [--buffer 5] [--obstacles FILE.csv]\n"
    "                   [--solver ipopt|slsqp] --out TRAJ.csv\n\n"
    "Runs Phase I (knots -> spiral guide line) and Phase II (speed plan along it from\n"
    "s = 0) offline, as in the paper's experiments. TRAJ.csv has one row per grid point:\n"
    "t,s,v,a,jerk,kappa,ac (ac = v^2 kappa). Stdout: one line of JSON with rung, status,\n"
    "iterations, solve_ms, distance, max_abs_ac, max_abs_jerk, max_violation (and the\n"
    "obstacles' decisions). Exit 0 with a plan (status says if it is least-violation or\n"
    "the braking fallback), 1 when no plan could be made, 2 on bad options or input\n"
    "(an option's value, a knots/obstacles file missing or malformed, --out not writable).\n\noptions";

struct Lead {
  double gap0_m = 0.0, speed_mps = 0.0, until_s = 0.0;
};

// "S0,V,T_END" -> Lead, or an error naming the option.
std::string parse_lead(const std::string& text, Lead& lead) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v)) return "--lead: '" + item + "' is not a finite number (expected S0,V,T_END)";
    values.push_back(v);
  }
  if (values.size() != 3) return "--lead: expected three numbers S0,V,T_END, got '" + text + "'";
  lead = {values[0], values[1], values[2]};
  if (lead.speed_mps < 0.0) return "--lead: V must be >= 0, got " + std::to_string(lead.speed_mps);
  if (lead.until_s < 0.0) return "--lead: T_END must be >= 0, got " + std::to_string(lead.until_s);
  return {};
}

bool finite(double x) { return std::isfinite(x); }

std::string format_csv(const PlanResult& plan, const CurvatureFunction& kappa_of) {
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

}  // namespace

int plan_command(int argc, char** argv) {
  std::string knots_path, out_path, preset_name, task_name, lead_text, solver_name, obstacles_path, weights_text;
  SpeedPlannerInput in;
  double stop_s = 130.0, buffer_m = 5.0, time_gap_s = 0.0;
  EgoGeometry ego;
  po::options_description desc(kUsage);
  desc.add_options()
      ("help", "this text")
      ("knots", po::value<std::string>(&knots_path), "knots CSV with columns x,y (required)")
      ("v0", po::value<double>(&in.start.v)->default_value(15.0, "15"), "initial speed, m/s")
      ("a0", po::value<double>(&in.start.a)->default_value(0.0, "0"), "initial acceleration, m/s^2")
      ("vref", po::value<double>(&in.v_ref_mps)->default_value(20.0, "20"), "reference (cruise) speed, m/s")
      ("horizon", po::value<double>(&in.horizon_s)->default_value(18.0, "18"), "planning horizon, s")
      ("dt", po::value<double>(&in.dt_s)->default_value(0.1, "0.1"), "time step of the grid, s")
      ("preset", po::value<std::string>(&preset_name)->default_value("comfort"), "weights: comfort or sport")
      ("weights", po::value<std::string>(&weights_text),
       "override weights, e.g. jerk=2,ref_speed=0.1 (accel, jerk, centripetal, ref_speed, end_s, end_v, end_a)")
      ("task", po::value<std::string>(&task_name)->default_value("cruise"), "cruise or stop")
      ("stop-s", po::value<double>(&stop_s)->default_value(130.0, "130"), "stop task: where the front bumper rests, m")
      ("lead", po::value<std::string>(&lead_text),
       "S0,V,T_END: a vehicle whose rear is S0 m ahead of the ego's front, driving at V m/s until T_END s, then gone")
      ("buffer", po::value<double>(&buffer_m)->default_value(5.0, "5"), "gap kept behind a lead vehicle, m")
      ("obstacles", po::value<std::string>(&obstacles_path),
       "predicted vehicles CSV (id,t,x,y,heading,length,width) for the path-time graph")
      ("ego-length", po::value<double>(&ego.length_m)->default_value(5.0, "5"), "ego length, m (with --obstacles)")
      ("ego-width", po::value<double>(&ego.width_m)->default_value(1.8, "1.8"), "ego width, m (with --obstacles)")
      ("time-gap", po::value<double>(&time_gap_s)->default_value(0.0, "0"), "with --obstacles: buffer + time gap * v, s")
      ("solver", po::value<std::string>(&solver_name)->default_value("ipopt"),
       "first rung: ipopt (then slsqp, then braking) or slsqp (then braking)")
      ("v-max", po::value<double>(&in.limits.v_max_mps)->default_value(30.0, "30"), "speed limit, m/s")
      ("a-min", po::value<double>(&in.limits.a_min_mps2)->default_value(-4.0, "-4"), "braking limit, m/s^2 (< 0)")
      ("a-max", po::value<double>(&in.limits.a_max_mps2)->default_value(2.0, "2"), "acceleration limit, m/s^2")
      ("jerk-min", po::value<double>(&in.limits.jerk_min_mps3)->default_value(-4.0, "-4"), "jerk lower limit, m/s^3")
      ("jerk-max", po::value<double>(&in.limits.jerk_max_mps3)->default_value(4.0, "4"), "jerk upper limit, m/s^3")
      ("ac-max", po::value<double>(&in.limits.ac_max_mps2)->default_value(2.0, "2"), "centripetal limit |v^2 kappa|, m/s^2")
      ("out", po::value<std::string>(&out_path), "trajectory CSV to write (required)");

  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, desc), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "inlane plan: " << e.what() << " (see inlane plan --help)\n";
    return kExitUsage;
  }
  if (vm.count("help")) {
    std::cout << desc << '\n';
    return 0;
  }
  const auto usage_error = [](const std::string& message) {
    std::cerr << "inlane plan: " << message << '\n';
    return kExitUsage;
  };
  if (knots_path.empty()) return usage_error("--knots FILE.csv is required");
  if (out_path.empty()) return usage_error("--out TRAJ.csv is required");
  const auto preset = parse_speed_preset(preset_name);
  if (!preset) return usage_error("--preset: expected comfort or sport, got '" + preset_name + "'");
  in.weights = preset_weights(*preset);
  if (!weights_text.empty())
    if (const std::string e = apply_weight_overrides(weights_text, in.weights); !e.empty()) return usage_error("--weights: " + e);
  if (task_name == "cruise") in.task = SpeedTask::Cruise;
  else if (task_name == "stop") in.task = SpeedTask::Stop;
  else return usage_error("--task: expected cruise or stop, got '" + task_name + "'");
  in.stop_s = stop_s;
  SpeedPlannerSettings settings;
  if (solver_name == "slsqp") settings.use_ipopt = false;
  else if (solver_name != "ipopt") return usage_error("--solver: expected ipopt or slsqp, got '" + solver_name + "'");
  // The options' own names in the messages (the planner validates again, by field).
  if (!finite(in.start.v) || in.start.v < 0.0) return usage_error("--v0: expected a finite speed >= 0");
  if (!finite(in.start.a)) return usage_error("--a0: expected a finite number");
  if (!finite(in.v_ref_mps) || in.v_ref_mps < 0.0) return usage_error("--vref: expected a finite speed >= 0");
  if (!finite(in.dt_s) || in.dt_s <= 0.0) return usage_error("--dt: expected a finite time step > 0");
  if (!finite(in.horizon_s) || in.horizon_s < in.dt_s) return usage_error("--horizon: expected a finite time >= --dt");
  if (in.horizon_s / in.dt_s > kMaxGridSteps)
    return usage_error("--horizon, --dt: expected at most " + sim::number_text(kMaxGridSteps) +
                       " grid steps (horizon / dt), got " + sim::number_text(in.horizon_s / in.dt_s));
  if (in.task == SpeedTask::Stop && (!finite(stop_s) || stop_s < 0.0))
    return usage_error("--stop-s: expected a finite arc length >= 0 (the start is at s = 0)");
  const std::pair<const char*, double> positive_limits[] = {{"--v-max", in.limits.v_max_mps},
                                                            {"--a-max", in.limits.a_max_mps2},
                                                            {"--jerk-max", in.limits.jerk_max_mps3},
                                                            {"--ac-max", in.limits.ac_max_mps2}};
  for (const auto& [option, value] : positive_limits)
    if (!finite(value) || value <= 0.0) return usage_error(std::string(option) + ": expected a finite number > 0");
  const std::pair<const char*, double> negative_limits[] = {{"--a-min", in.limits.a_min_mps2},
                                                            {"--jerk-min", in.limits.jerk_min_mps3}};
  for (const auto& [option, value] : negative_limits)
    if (!finite(value) || value >= 0.0) return usage_error(std::string(option) + ": expected a finite number < 0");
  if (!finite(buffer_m) || buffer_m < 0.0) return usage_error("--buffer: expected a finite number >= 0");
  if (!finite(time_gap_s) || time_gap_s < 0.0) return usage_error("--time-gap: expected a finite number >= 0");
  Lead lead;
  if (!lead_text.empty())
    if (const std::string e = parse_lead(lead_text, lead); !e.empty()) return usage_error(e);
  if (const std::string e = validate_limits(in.limits); !e.empty()) return usage_error(e);

  // Phase I.
  std::vector<Point2> knots;
  try {
    knots = sim::read_knots_csv(knots_path);
  } catch (const std::runtime_error& e) {
    return usage_error(e.what());
  }
  const SmoothResult smooth = smooth_guide_line(knots);
  if (smooth.status == SmoothStatus::ErrorInvalidInput) return usage_error(knots_path + ": " + smooth.message);
  if (smooth.line.empty()) {
    std::cerr << "inlane plan: Phase I produced no guide line: " << smooth.message << '\n';
    return kExitFailure;
  }
  const GuideLine& line = smooth.line;
  // The plan runs along the guide line only: a stop beyond its end cannot be reached.
  if (in.task == SpeedTask::Stop && stop_s > line.length())
    return usage_error("--stop-s: expected an arc length within the guide line (0 to " +
                       sim::number_text(line.length()) + " m), got " + sim::number_text(stop_s));

  // Phase II's bounds: the lead vehicle, then the path-time graph of --obstacles.
  const int n = in.num_points();
  in.start.s = 0.0;
  SpeedPlanner planner(line, settings);
  if (const std::string e = planner.validate_input(in); !e.empty()) return usage_error(e);
  if (!lead_text.empty()) {
    in.s_max.assign(n, kNlpInfinity);
    for (int i = 0; i < n; ++i) {
      const double t = i * in.dt_s;
      if (t <= lead.until_s + 1e-9) in.s_max[i] = lead.gap0_m + lead.speed_mps * t - buffer_m;
    }
  }
  nlohmann::json decisions = nlohmann::json::array();
  if (!obstacles_path.empty()) {
    if (!finite(ego.length_m) || ego.length_m <= 0.0) return usage_error("--ego-length: expected a finite number > 0");
    if (!finite(ego.width_m) || ego.width_m <= 0.0) return usage_error("--ego-width: expected a finite number > 0");
    std::vector<PredictedVehicle> predictions;
    try {
      predictions = sim::read_obstacles_csv(obstacles_path);
    } catch (const std::runtime_error& e) {
      return usage_error(e.what());
    }
    PathTimeOptions options;
    options.standstill_buffer_m = buffer_m;
    options.time_gap_s = time_gap_s;
    options.ego_max_speed_mps = in.limits.v_max_mps;
    options.ego_max_accel_mps2 = in.limits.a_max_mps2;
    options.ego_max_decel_mps2 = -in.limits.a_min_mps2;
    const TimeGrid grid{0.0, in.dt_s, n};
    if (const std::string e = validate_input(ego, 0.0, in.start.v, predictions, grid, options); !e.empty())
      return usage_error(obstacles_path + ": " + e);
    const PathTimeGraph graph = build_path_time_graph(line, ego, 0.0, in.start.v, predictions, grid, options);
    if (in.s_max.empty()) in.s_max.assign(n, kNlpInfinity);
    in.s_min.assign(n, -kNlpInfinity);
    for (int i = 0; i < n; ++i) {
      in.s_max[i] = std::min(in.s_max[i], graph.s_max[i]);
      in.s_min[i] = std::min(graph.s_min[i], in.s_max[i]);
    }
    for (const ObstacleDecisionRecord& d : graph.decisions)
      decisions.push_back({{"id", d.id}, {"decision", to_string(d.decision)}, {"reason", to_string(d.reason)}});
  }

  // Phase II.
  const PlanResult plan = planner.plan(in);
  if (!plan.ok() || plan.trajectory.empty()) {
    std::cerr << "inlane plan: " << (plan.message.empty() ? "no plan" : plan.message) << '\n';
    return plan.status == PlanStatus::InvalidInput ? kExitUsage : kExitFailure;
  }
  const CurvatureFunction kappa_of = curvature_of(line);
  double max_abs_ac = 0.0, max_abs_jerk = 0.0;
  for (const TrajectoryPoint& p : plan.trajectory) {
    max_abs_ac = std::max(max_abs_ac, std::abs(p.v * p.v * kappa_of(p.s).kappa));
    max_abs_jerk = std::max(max_abs_jerk, std::abs(p.jerk));
  }
  try {
    sim::write_file_atomically(out_path, format_csv(plan, kappa_of));
  } catch (const std::runtime_error& e) {
    return usage_error(std::string("--out: ") + e.what());
  }

  nlohmann::json summary = {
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
  if (!obstacles_path.empty()) summary["obstacles"] = decisions;
  std::cout << summary.dump() << '\n';
  return 0;
}

}  // namespace inlane::cli
