// `inlane plan`: both phases offline, the paper's experiments (sim/jobs/plan_job.hpp). This
// file parses the options and checks their values, naming them in the messages.
#include <boost/program_options.hpp>

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/cli/commands.hpp"
#include "sim/io/number_text.hpp"
#include "sim/jobs/plan_job.hpp"

namespace inlane::cli {
namespace po = boost::program_options;

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;
constexpr double kMaxGridSteps = 20000.0;  // Phase II's own limit (SpeedPlanner::validate_input)
// The ranges a road vehicle's plan can mean. Beyond them Phase II's numbers overflow
// (--v0 1e308 crashed in the speed envelope) or its solvers fail for nothing to learn.
constexpr double kMaxSpeed_mps = 100.0;
constexpr double kMinLimit = 0.01;       // |a|, |jerk|, ac limits: m/s^2, m/s^3
constexpr double kMaxLimit = 100.0;
constexpr double kMaxDistance_m = 1e6;   // --lead's S0, --buffer
constexpr double kMaxTime_s = 1e6;       // --lead's T_END
constexpr double kMaxTimeGap_s = 60.0;
constexpr double kMaxEgoSize_m = 100.0;
constexpr double kMaxWeight = 1e6;

const char* kUsage =
    "usage: inlane plan --knots FILE.csv [--v0 15] [--a0 0] [--vref 20] [--horizon 18] [--dt 0.1]\n"
    "                   [--preset comfort|sport] [--task cruise|stop] [--stop-s 130]\n"
    "                   [--lead S0,V,T_END] [--buffer 5] [--obstacles FILE.csv]\n"
    "                   [--solver ipopt|stagewise|slsqp] --out TRAJ.csv\n\n"
    "Runs Phase I (knots -> spiral guide line) and Phase II (speed plan along it from\n"
    "s = 0) offline, as in the paper's experiments. TRAJ.csv has one row per grid point:\n"
    "t,s,v,a,jerk,kappa,ac (ac = v^2 kappa). Stdout: one line of JSON with rung, status,\n"
    "iterations, solve_ms, distance, max_abs_ac, max_abs_jerk, max_violation (and the\n"
    "obstacles' decisions). Exit 0 with a plan (status says if it is least-violation or\n"
    "the braking fallback), 1 when no plan could be made, 2 on bad options or input\n"
    "(an option's value, a knots/obstacles file missing or malformed, --out not writable).\n\noptions";

// "S0,V,T_END" -> LeadVehicle, or an error naming the option.
std::string parse_lead(const std::string& text, sim::LeadVehicle& lead) {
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
  if (std::abs(lead.gap0_m) > kMaxDistance_m)
    return "--lead: S0 must be within +-" + sim::number_text(kMaxDistance_m) + " m, got " + sim::number_text(lead.gap0_m);
  if (lead.speed_mps < 0.0 || lead.speed_mps > kMaxSpeed_mps)
    return "--lead: V must be in [0, " + sim::number_text(kMaxSpeed_mps) + "] m/s, got " + sim::number_text(lead.speed_mps);
  if (lead.until_s < 0.0 || lead.until_s > kMaxTime_s)
    return "--lead: T_END must be in [0, " + sim::number_text(kMaxTime_s) + "] s, got " + sim::number_text(lead.until_s);
  return {};
}

bool finite(double x) { return std::isfinite(x); }
bool within(double x, double lo, double hi) { return x >= lo && x <= hi; }  // false for NaN
std::string range(double lo, double hi) { return "[" + sim::number_text(lo) + ", " + sim::number_text(hi) + "]"; }

// The options' own names in the messages (the planner validates again, by field).
std::string option_error(const SpeedPlannerInput& in, double buffer_m, double time_gap_s) {
  if (!within(in.start.v, 0.0, kMaxSpeed_mps)) return "--v0: expected a speed in " + range(0.0, kMaxSpeed_mps) + " m/s";
  if (!within(in.start.a, -kMaxLimit, kMaxLimit)) return "--a0: expected an acceleration in " + range(-kMaxLimit, kMaxLimit) + " m/s^2";
  if (!within(in.v_ref_mps, 0.0, kMaxSpeed_mps)) return "--vref: expected a speed in " + range(0.0, kMaxSpeed_mps) + " m/s";
  if (!finite(in.dt_s) || in.dt_s <= 0.0) return "--dt: expected a finite time step > 0";
  if (!finite(in.horizon_s) || in.horizon_s < in.dt_s) return "--horizon: expected a finite time >= --dt";
  if (in.horizon_s / in.dt_s > kMaxGridSteps)
    return "--horizon, --dt: expected at most " + sim::number_text(kMaxGridSteps) + " grid steps (horizon / dt), got " +
           sim::number_text(in.horizon_s / in.dt_s);
  if (in.task == SpeedTask::Stop && (!finite(in.stop_s) || in.stop_s < 0.0))
    return "--stop-s: expected a finite arc length >= 0 (the start is at s = 0)";
  if (!within(in.limits.v_max_mps, kMinLimit, kMaxSpeed_mps))
    return "--v-max: expected a speed in " + range(kMinLimit, kMaxSpeed_mps) + " m/s";
  const std::pair<const char*, double> positive_limits[] = {{"--a-max", in.limits.a_max_mps2},
                                                            {"--jerk-max", in.limits.jerk_max_mps3},
                                                            {"--ac-max", in.limits.ac_max_mps2}};
  for (const auto& [option, value] : positive_limits)
    if (!within(value, kMinLimit, kMaxLimit)) return std::string(option) + ": expected a number in " + range(kMinLimit, kMaxLimit);
  const std::pair<const char*, double> negative_limits[] = {{"--a-min", in.limits.a_min_mps2},
                                                            {"--jerk-min", in.limits.jerk_min_mps3}};
  for (const auto& [option, value] : negative_limits)
    if (!within(value, -kMaxLimit, -kMinLimit)) return std::string(option) + ": expected a number in " + range(-kMaxLimit, -kMinLimit);
  if (!within(buffer_m, 0.0, kMaxDistance_m)) return "--buffer: expected metres in " + range(0.0, kMaxDistance_m);
  if (!within(time_gap_s, 0.0, kMaxTimeGap_s)) return "--time-gap: expected seconds in " + range(0.0, kMaxTimeGap_s);
  const SpeedWeights& w = in.weights;
  for (const double weight : {w.accel, w.jerk, w.centripetal, w.ref_speed, w.end_s, w.end_v, w.end_a})
    if (!within(weight, 0.0, kMaxWeight)) return "--weights: expected every weight in " + range(0.0, kMaxWeight);
  return validate_limits(in.limits);
}

}  // namespace

int plan_command(int argc, char** argv) {
  std::string preset_name, task_name, lead_text, solver_name, weights_text;
  sim::PlanJob job;
  SpeedPlannerInput& in = job.input;
  po::options_description desc(kUsage);
  desc.add_options()
      ("help", "this text")
      ("knots", po::value<std::string>(&job.knots_path), "knots CSV with columns x,y (required)")
      ("v0", po::value<double>(&in.start.v)->default_value(15.0, "15"), "initial speed, m/s")
      ("a0", po::value<double>(&in.start.a)->default_value(0.0, "0"), "initial acceleration, m/s^2")
      ("vref", po::value<double>(&in.v_ref_mps)->default_value(20.0, "20"), "reference (cruise) speed, m/s")
      ("horizon", po::value<double>(&in.horizon_s)->default_value(18.0, "18"), "planning horizon, s")
      ("dt", po::value<double>(&in.dt_s)->default_value(0.1, "0.1"), "time step of the grid, s")
      ("preset", po::value<std::string>(&preset_name)->default_value("comfort"), "weights: comfort or sport")
      ("weights", po::value<std::string>(&weights_text),
       "override weights, e.g. jerk=2,ref_speed=0.1 (accel, jerk, centripetal, ref_speed, end_s, end_v, end_a)")
      ("task", po::value<std::string>(&task_name)->default_value("cruise"), "cruise or stop")
      ("stop-s", po::value<double>(&in.stop_s)->default_value(130.0, "130"), "stop task: where the front bumper rests, m")
      ("lead", po::value<std::string>(&lead_text),
       "S0,V,T_END: a vehicle whose rear is S0 m ahead of the ego's front, driving at V m/s until T_END s, then gone")
      ("buffer", po::value<double>(&job.buffer_m)->default_value(5.0, "5"), "gap kept behind a lead vehicle, m")
      ("obstacles", po::value<std::string>(&job.obstacles_path),
       "predicted vehicles CSV (id,t,x,y,heading,length,width) for the path-time graph")
      ("ego-length", po::value<double>(&job.ego.length_m)->default_value(5.0, "5"), "ego length, m (with --obstacles)")
      ("ego-width", po::value<double>(&job.ego.width_m)->default_value(1.8, "1.8"), "ego width, m (with --obstacles)")
      ("time-gap", po::value<double>(&job.time_gap_s)->default_value(0.0, "0"), "with --obstacles: buffer + time gap * v, s")
      ("solver", po::value<std::string>(&solver_name)->default_value("ipopt"),
       "first rung: ipopt (then slsqp, then braking), stagewise (then ipopt, slsqp, braking) or slsqp (then braking)")
      ("v-max", po::value<double>(&in.limits.v_max_mps)->default_value(30.0, "30"), "speed limit, m/s")
      ("a-min", po::value<double>(&in.limits.a_min_mps2)->default_value(-4.0, "-4"), "braking limit, m/s^2 (< 0)")
      ("a-max", po::value<double>(&in.limits.a_max_mps2)->default_value(2.0, "2"), "acceleration limit, m/s^2")
      ("jerk-min", po::value<double>(&in.limits.jerk_min_mps3)->default_value(-4.0, "-4"), "jerk lower limit, m/s^3")
      ("jerk-max", po::value<double>(&in.limits.jerk_max_mps3)->default_value(4.0, "4"), "jerk upper limit, m/s^3")
      ("ac-max", po::value<double>(&in.limits.ac_max_mps2)->default_value(2.0, "2"), "centripetal limit |v^2 kappa|, m/s^2")
      ("out", po::value<std::string>(&job.out_path), "trajectory CSV to write (required)");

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
  if (job.knots_path.empty()) return usage_error("--knots FILE.csv is required");
  if (job.out_path.empty()) return usage_error("--out TRAJ.csv is required");
  const auto preset = parse_speed_preset(preset_name);
  if (!preset) return usage_error("--preset: expected comfort or sport, got '" + preset_name + "'");
  in.weights = preset_weights(*preset);
  if (!weights_text.empty())
    if (const std::string e = apply_weight_overrides(weights_text, in.weights); !e.empty()) return usage_error("--weights: " + e);
  if (task_name == "cruise") in.task = SpeedTask::Cruise;
  else if (task_name == "stop") in.task = SpeedTask::Stop;
  else return usage_error("--task: expected cruise or stop, got '" + task_name + "'");
  if (solver_name == "slsqp") job.settings.use_ipopt = false;
  else if (solver_name == "stagewise") job.settings.use_stagewise = true;
  else if (solver_name != "ipopt")
    return usage_error("--solver: expected ipopt, stagewise or slsqp, got '" + solver_name + "'");
  if (const std::string e = option_error(in, job.buffer_m, job.time_gap_s); !e.empty()) return usage_error(e);
  if (!within(job.ego.length_m, kMinLimit, kMaxEgoSize_m))
    return usage_error("--ego-length: expected metres in " + range(kMinLimit, kMaxEgoSize_m));
  if (!within(job.ego.width_m, kMinLimit, kMaxEgoSize_m))
    return usage_error("--ego-width: expected metres in " + range(kMinLimit, kMaxEgoSize_m));
  if (!lead_text.empty()) {
    sim::LeadVehicle lead;
    if (const std::string e = parse_lead(lead_text, lead); !e.empty()) return usage_error(e);
    job.lead = lead;
  }
  try {
    std::cout << sim::run_plan_job(job) << '\n';
    return 0;
  } catch (const sim::PlanInputError& e) {
    return usage_error(e.what());
  } catch (const sim::PlanRunError& e) {
    std::cerr << "inlane plan: " << e.what() << '\n';
    return kExitFailure;
  }
}

}  // namespace inlane::cli
