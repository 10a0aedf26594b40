#include "sim/io/replan_snapshot.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "planner/geometry/curvature_envelope.hpp"
#include "sim/io/atomic_file.hpp"

namespace inlane::sim {
namespace {

using nlohmann::json;

// +-kNlpInfinity (free s bounds) and any other non-finite value as strings: JSON has
// no infinity, and a null would read back as 0.
json number(double x) {
  if (std::isfinite(x)) return x;
  return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
}
double number_of(const json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string s = j.get<std::string>();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  return std::numeric_limits<double>::quiet_NaN();
}
json numbers(const std::vector<double>& xs) {
  json a = json::array();
  for (double x : xs) a.push_back(number(x));
  return a;
}
std::vector<double> numbers_of(const json& j) {
  std::vector<double> xs;
  for (const json& x : j) xs.push_back(number_of(x));
  return xs;
}

json trajectory_json(const std::vector<TrajectoryPoint>& trajectory) {
  json a = json::array();
  for (const TrajectoryPoint& p : trajectory) a.push_back({p.t, p.s, p.v, p.a, p.jerk});
  return a;
}
std::vector<TrajectoryPoint> trajectory_of(const json& j) {
  std::vector<TrajectoryPoint> out;
  for (const json& p : j) out.push_back({p.at(0), p.at(1), p.at(2), p.at(3), p.at(4)});
  return out;
}

json input_json(const SpeedPlannerInput& in) {
  const SpeedLimits& l = in.limits;
  const SpeedWeights& w = in.weights;
  return {{"start", {in.start.s, in.start.v, in.start.a}},
          {"v_ref_mps", in.v_ref_mps},
          {"horizon_s", in.horizon_s},
          {"dt_s", in.dt_s},
          {"task", to_string(in.task)},
          {"stop_s", in.stop_s},
          {"limits", {l.v_max_mps, l.a_min_mps2, l.a_max_mps2, l.jerk_min_mps3, l.jerk_max_mps3, l.ac_max_mps2}},
          {"weights", {w.accel, w.jerk, w.centripetal, w.ref_speed, w.end_s, w.end_v, w.end_a}},
          {"s_min", numbers(in.s_min)},
          {"s_max", numbers(in.s_max)}};
}
SpeedPlannerInput input_of(const json& j) {
  SpeedPlannerInput in;
  const json& st = j.at("start");
  in.start = {st.at(0), st.at(1), st.at(2)};
  in.v_ref_mps = j.at("v_ref_mps");
  in.horizon_s = j.at("horizon_s");
  in.dt_s = j.at("dt_s");
  in.task = j.at("task").get<std::string>() == "stop" ? SpeedTask::Stop : SpeedTask::Cruise;
  in.stop_s = j.at("stop_s");
  const json& l = j.at("limits");
  in.limits = {l.at(0), l.at(1), l.at(2), l.at(3), l.at(4), l.at(5)};
  const json& w = j.at("weights");
  in.weights = {w.at(0), w.at(1), w.at(2), w.at(3), w.at(4), w.at(5), w.at(6)};
  in.s_min = numbers_of(j.at("s_min"));
  in.s_max = numbers_of(j.at("s_max"));
  return in;
}

json multipliers_json(const SolveResult& r) {
  return {{"solver", static_cast<int>(r.solver)}, {"x", numbers(r.x)}, {"lambda", numbers(r.lambda)},
          {"z_lower", numbers(r.z_lower)}, {"z_upper", numbers(r.z_upper)}};
}
SolveResult multipliers_of(const json& j) {
  SolveResult r;
  r.solver = static_cast<SolverKind>(j.at("solver").get<int>());
  r.success = true;
  r.x = numbers_of(j.at("x"));
  r.lambda = numbers_of(j.at("lambda"));
  r.z_lower = numbers_of(j.at("z_lower"));
  r.z_upper = numbers_of(j.at("z_upper"));
  return r;
}

}  // namespace

ReplanSnapshot take_replan_snapshot(const SpeedPlanner& planner, const SpeedPlannerInput& input, double elapsed_s) {
  ReplanSnapshot snap;
  snap.input = input;
  snap.elapsed_s = elapsed_s;
  snap.use_stagewise = planner.settings().use_stagewise;
  snap.replan_budget_iterations = planner.settings().replan_budget_iterations;
  snap.ac_margin_mps2 = planner.settings().ac_margin_mps2;
  snap.road_length_m = planner.road_length_m();
  snap.zones = planner.zones();
  const int nodes = static_cast<int>(std::ceil(snap.road_length_m / snap.curvature_step_m)) + 1;
  for (int k = 0; k < nodes; ++k) snap.curvature_nodes.push_back(planner.curvature()(k * snap.curvature_step_m).kappa);
  snap.warm = planner.warm_memory();
  snap.warm.definition.reset();
  return snap;
}

void write_replan_snapshot(const std::string& path, const ReplanSnapshot& snap) {
  json zones = json::array();
  for (const SpeedLimitZone& z : snap.zones) zones.push_back({z.s_begin_m, z.s_end_m, z.v_max_mps});
  const SpeedPlanner::WarmMemory& w = snap.warm;
  json warm = {{"trajectory", trajectory_json(w.trajectory)},
               {"multipliers_n", w.multipliers_n},
               {"block_begin", w.block_begin},
               {"block_rows", w.block_rows},
               {"soft", w.soft}};
  if (w.multipliers) warm["multipliers"] = multipliers_json(*w.multipliers);
  const json j = {{"input", input_json(snap.input)},
                  {"elapsed_s", snap.elapsed_s},
                  {"use_stagewise", snap.use_stagewise},
                  {"replan_budget_iterations", snap.replan_budget_iterations},
                  {"ac_margin_mps2", snap.ac_margin_mps2},
                  {"curvature_step_m", snap.curvature_step_m},
                  {"curvature_nodes", numbers(snap.curvature_nodes)},
                  {"road_length_m", snap.road_length_m},
                  {"zones", zones},
                  {"warm", warm}};
  // nlohmann prints the shortest text that reads back as the same double: the replay
  // sees the closed loop's numbers bit for bit.
  write_file_atomically(path, j.dump() + "\n");
}

ReplanSnapshot read_replan_snapshot(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot read");
  try {
    const json j = json::parse(file);
    ReplanSnapshot snap;
    snap.input = input_of(j.at("input"));
    snap.elapsed_s = j.at("elapsed_s");
    snap.use_stagewise = j.at("use_stagewise");
    snap.replan_budget_iterations = j.at("replan_budget_iterations");
    snap.ac_margin_mps2 = j.at("ac_margin_mps2");
    snap.curvature_step_m = j.at("curvature_step_m");
    snap.curvature_nodes = numbers_of(j.at("curvature_nodes"));
    snap.road_length_m = j.at("road_length_m");
    for (const json& z : j.at("zones")) snap.zones.push_back({z.at(0), z.at(1), z.at(2)});
    const json& w = j.at("warm");
    snap.warm.trajectory = trajectory_of(w.at("trajectory"));
    snap.warm.multipliers_n = w.at("multipliers_n");
    snap.warm.block_begin = w.at("block_begin").get<std::vector<int>>();
    snap.warm.block_rows = w.at("block_rows").get<std::vector<int>>();
    snap.warm.soft = w.at("soft");
    if (w.contains("multipliers")) snap.warm.multipliers = multipliers_of(w.at("multipliers"));
    return snap;
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not a replan snapshot (" + e.what() + ")");
  }
}

SpeedPlanner planner_from_snapshot(const ReplanSnapshot& snap) {
  SpeedPlannerSettings settings;
  settings.use_stagewise = snap.use_stagewise;
  settings.replan_budget_iterations = snap.replan_budget_iterations;
  settings.ac_margin_mps2 = snap.ac_margin_mps2;
  auto envelope = std::make_shared<const CurvatureEnvelope>(snap.curvature_nodes, snap.curvature_step_m);
  SpeedPlanner planner(curvature_function(envelope), snap.road_length_m, settings, snap.zones);
  planner.restore_warm_memory(snap.warm);
  return planner;
}

}  // namespace inlane::sim
