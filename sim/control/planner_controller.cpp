#include "sim/control/planner_controller.hpp"

#include "planner/solvers/thread_cpu_time.hpp"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "planner/speed/braking_profile.hpp"
#include "sim/control/keep_clear.hpp"
#include "sim/control/replan_snapshot_hook.hpp"
#include "sim/control/wait_point.hpp"
#include "sim/sumo/neighbour_relations.hpp"
#include "sim/sumo/right_of_way.hpp"
#include "sim/io/run_artifacts.hpp"

namespace inlane::sim {
namespace {

// State of a plan at time t (grid times from 0), linear between grid points.
TrajectoryPoint plan_at(const std::vector<TrajectoryPoint>& trajectory, double t) {
  if (trajectory.empty()) return {};
  if (t <= trajectory.front().t) return trajectory.front();
  for (size_t i = 1; i < trajectory.size(); ++i) {
    if (t <= trajectory[i].t) {
      const auto& p = trajectory[i - 1];
      const auto& q = trajectory[i];
      const double u = (t - p.t) / std::max(q.t - p.t, 1e-9);
      return {t, p.s + u * (q.s - p.s), p.v + u * (q.v - p.v), p.a + u * (q.a - p.a), p.jerk};
    }
  }
  return trajectory.back();
}

// The most a crossing car's corridor is widened by the lanes' offset from the guide line
// (where the line bridges a lateral jog of the lanes, metres off them, a corridor that
// wide would take in the next lane's traffic).
constexpr double kMaxLaneOffsetMarginM = 1.0;

bool is_internal_lane(const std::string& lane_id) { return !lane_id.empty() && lane_id[0] == ':'; }

std::string relation_of(const std::string& id, const ControlInput& input) {
  if (input.relations == nullptr) return "geometry_only";
  const auto& neighbours = input.world.neighbours;
  for (size_t i = 0; i < neighbours.size(); ++i)
    if (neighbours[i].id == id) return to_string(input.relations->neighbours[i].lanes.relation);
  return "unknown";
}

// The nearest upper bound of the plan, and who set it (stall log).
void describe_holder(const PathTimeGraph& graph, const std::optional<double>& stop_s, double s0,
                     const ControlInput& input, ControlOutput& out) {
  int at = -1;
  for (size_t i = 0; i < graph.s_max.size(); ++i)
    if (graph.s_max_obstacle[i] >= 0 && (at < 0 || graph.s_max[i] < graph.s_max[at])) at = static_cast<int>(i);
  const bool stop_nearer = stop_s && (at < 0 || *stop_s <= graph.s_max[at]);
  if (stop_nearer) {
    out.held_by = "stop";
    out.bound_ahead_m = *stop_s - s0;
  } else if (at >= 0) {
    const auto& record = graph.decisions[graph.s_max_obstacle[at]];
    out.held_by = record.id + " " + relation_of(record.id, input) + " " + to_string(record.reason);
    out.bound_ahead_m = graph.s_max[at] - s0;
  }
}

// Per prediction: it moves less than travel_m over the horizon (it stands).
std::vector<bool> standing_vehicles(const std::vector<PredictedVehicle>& predictions, double travel_m) {
  std::vector<bool> out(predictions.size());
  for (size_t j = 0; j < predictions.size(); ++j) {
    const auto& poses = predictions[j].poses;
    out[j] = !poses.empty() &&
             std::hypot(poses.back().x - poses.front().x, poses.back().y - poses.front().y) < travel_m;
  }
  return out;
}

}  // namespace

PlannerController::PlannerController(PlannerControllerOptions options)
    : options_(std::move(options)), limits_(options_.limits), v_ref_mps_(options_.default_v_ref_mps) {}

void PlannerController::on_departure(const std::string& ego_id) {
  libsumo::Vehicle::setSpeedMode(ego_id, options_.speed_mode);
  const std::string v_ref_text = libsumo::Vehicle::getParameter(ego_id, "inlane.vref");
  if (!v_ref_text.empty()) {
    try {
      size_t used = 0;
      const double value = std::stod(v_ref_text, &used);
      if (used != v_ref_text.size() || !std::isfinite(value) || value <= 0.0) throw std::invalid_argument("");
      v_ref_mps_ = value;
    } catch (const std::exception&) {
      throw std::invalid_argument("vehicle '" + ego_id + "' param inlane.vref: expected a speed in m/s > 0, got '" +
                                  v_ref_text + "'");
    }
  }
  limits_.v_max_mps = std::min(limits_.v_max_mps, libsumo::Vehicle::getMaxSpeed(ego_id));
  yellow_decel_mps2_ = libsumo::Vehicle::getDecel(ego_id);
}

std::vector<PredictedVehicle> PlannerController::predict_neighbours(const ControlInput& input, int& shared_used) const {
  std::vector<PredictedVehicle> out;
  const auto& neighbours = input.world.neighbours;
  out.reserve(neighbours.size());
  for (size_t i = 0; i < neighbours.size(); ++i) {
    const NeighbourState& n = neighbours[i];
    const NeighbourAssessment* a = input.relations != nullptr ? &input.relations->neighbours[i] : nullptr;
    if (options_.use_lane_relations && a != nullptr && !a->relevant()) continue;  // another road
    const bool by_lanes = options_.use_lane_relations && a != nullptr && a->lanes.relation != LaneRelation::GeometryOnly;
    out.push_back(by_lanes ? predict_on_chain(n, a->chain, input) : predict_by_geometry(n, input));
    PredictedVehicle& p = out.back();
    const bool shared = options_.use_shared_plans && adopt_shared_plan(n, input, p);
    if (shared) ++shared_used;
    if (by_lanes) {
      p.block_from_s = a->block_from_s;
      p.block_to_s = a->block_to_s;
      p.lateral_margin_m = crossing_margin_m(p, *a, input);
    }
    if (!options_.respect_right_of_way || a == nullptr) continue;
    p.right_of_way = a->right_of_way;
    if (p.right_of_way == RightOfWay::Obstacle) p.yield_line_s = input.relations->yield_line_s;
    // A crossing car that gives way to the ego inside the junction waits at its wait
    // point (the end of an internal lane before an internal junction: a left turn's), as
    // SUMO's driver does; where that point lies in the ego's path (osm-town's cluster
    // junction, 0.15 m into the straight lane) it stands there as an obstacle, not a car
    // that gives way: the ego then waits before the junction rather than entering it and
    // standing behind the car on its foe lane, each waiting for the other.
    // Also once it is inside, before that point (right of way Unknown there), when its
    // link at the point has no priority and the ego's into the junction has; and moving
    // off at its current acceleration (a left-turner starting at the ego's green was at
    // constant speed still short of the point at the horizon's end, and never a blocker).
    // The same for a car that merges into the ego's lane after its wait point: a U-turner
    // whose trip ends turning into the lane the ego turns left into waits at the end of
    // its first internal lane with its front corner in the ego's path (osm-town
    // 1560223962, link 15 yielding to link 10). Seen as a merging car that gives way, it
    // became an obstacle only once inside, when the ego had just entered: it braked to a
    // stop inside behind it and each waited for the other (the soak's soak464 behind
    // soak386, 120 s until SUMO teleported it).
    const bool may_wait_in_path =
        a != nullptr && (a->lanes.relation == LaneRelation::Crossing || a->lanes.relation == LaneRelation::Merge);
    const auto wait =
        by_lanes && !shared && may_wait_in_path ? wait_point_ahead(n.lane_pos_m, a->chain, input.lanes) : std::nullopt;
    const auto& entry = input.relations->ego_entry;
    const bool yields_inside = wait && !wait->has_priority && p.right_of_way == RightOfWay::Unknown &&
                               is_internal_lane(n.lane_id) && entry && entry->has_priority &&
                               junction_of_lane(n.lane_id) == entry->junction_id;
    if (wait && (p.right_of_way == RightOfWay::Ego || yields_inside || waits_for_ego_at(*wait, entry, input.lanes))) {
      PredictorOptions moving_off = options_.predictor;
      if (n.accel_mps2 > 0.0) moving_off.model = PredictionModel::ConstantAcceleration;
      p.poses = predict_on_chain(n, a->chain, input, wait->distance_m, &moving_off).poses;
      p.right_of_way = RightOfWay::Unknown;
      p.lateral_margin_m = crossing_margin_m(p, *a, input);  // its poses changed
    }
    // Standing before its link while the ego has the right of way: it waits for the ego.
    p.waits_at_link = p.right_of_way == RightOfWay::Ego && n.speed_mps < 0.1 && !is_internal_lane(n.lane_id);
  }
  return out;
}

double PlannerController::crossing_margin_m(const PredictedVehicle& p, const NeighbourAssessment& a,
                                            const ControlInput& input) const {
  if (a.lanes.relation != LaneRelation::Crossing || p.poses.size() < 2 || !projector_) return 0.0;
  // Standing at the horizon's end: within 10 cm over its last second.
  const PredictedPose& last = p.poses.back();
  const auto before = std::find_if(p.poses.rbegin(), p.poses.rend(),
                                   [&](const PredictedPose& q) { return q.t_s <= last.t_s - 1.0; });
  if (before == p.poses.rend() || std::hypot(last.x - before->x, last.y - before->y) > 0.1) return 0.0;
  int hint = -1;
  const double s = projector_->project(last.x, last.y, hint).s;
  const double reach = 0.5 * p.length + 5.0;
  const double from = std::max(a.block_from_s, s - reach);
  const double to = std::min(a.block_to_s, s + reach);
  if (from > to) return 0.0;
  return std::min(input.guide.lane_offset_max_m(from, to), kMaxLaneOffsetMarginM);
}

PredictedVehicle PlannerController::predict_on_chain(const NeighbourState& n, const LaneChain& chain,
                                                     const ControlInput& input, double hold_at_m,
                                                     const PredictorOptions* predictor) const {
  const PredictorOptions& model = predictor != nullptr ? *predictor : options_.predictor;
  const double wanted = predicted_travel_m(n, model) + n.length_m + 5.0;
  const LaneSequence lanes = make_lane_sequence(chain.lane_ids, input.lanes, n.lane_pos_m, wanted);
  // Lanes that end before the prediction does: at the end of its route it leaves the
  // scene; where only our knowledge ends (a lane change it must make) it waits.
  const PathEnd end = chain.reaches_route_end ? PathEnd::Leaves : PathEnd::Holds;
  double hold = n.red_light_ahead_m;
  if (hold_at_m >= 0.0) hold = hold < 0.0 ? hold_at_m : std::min(hold, hold_at_m);
  return predict_along_path(n, lanes.path, end, model, hold);
}

PredictedVehicle PlannerController::predict_by_geometry(const NeighbourState& n, const ControlInput& input) const {
  try {
    const double wanted = predicted_travel_m(n, options_.predictor) + n.length_m + 5.0;
    return predict_on_chain(
        n, chain_lanes(n.lane_id, n.continuation_lanes, input.lanes, n.route_edges_ahead, n.lane_pos_m + wanted),
        input);
  } catch (const std::exception&) {
    // No lanes to predict along: it stays where it is (predict_along_path on no path).
    return predict_along_path(n, Polyline(), PathEnd::Holds, options_.predictor);
  }
}

bool PlannerController::adopt_shared_plan(const NeighbourState& n, const ControlInput& input,
                                          PredictedVehicle& prediction) const {
  if (input.plans == nullptr) return false;
  const auto found = input.plans->find(n.id);
  if (found == input.plans->end()) return false;
  // Its plan already waits at its red lights and behind its own leaders.
  auto poses = predict_from_shared_plan(found->second, n, input.world.time_s, options_.predictor.horizon_s,
                                        options_.predictor.dt_s);
  if (!poses) return false;  // SUMO drove it otherwise than planned: predicted as any other
  prediction.poses = std::move(*poses);
  return true;
}

void PlannerController::apply_start_weights(double speed_mps, double bound_ahead_m, SpeedWeights& weights) {
  const bool road_free = bound_ahead_m < 0.0 || bound_ahead_m > options_.start_free_road_m;
  if (speed_mps < options_.start_speed_mps && road_free) starting_ = true;
  if (speed_mps >= options_.start_release_mps) starting_ = false;
  if (starting_) weights.ref_speed = std::max(weights.ref_speed, options_.start_ref_speed_weight);
}

void PlannerController::apply_junction_weights(const ControlInput& input, SpeedPlannerInput& in) const {
  if (options_.keep_clear.junction_ref_speed_weight <= 0.0) return;
  const std::optional<JunctionSpan> span = input.relations ? input.relations->ego_junction : std::nullopt;
  const LaneInfo* ego_lane = nullptr;
  try {
    if (input.lanes) ego_lane = &input.lanes(input.world.ego.lane_id);
  } catch (const std::exception&) {
    ego_lane = nullptr;  // a lane we cannot look up: judged by the span alone
  }
  const double reach = std::max(in.start.v, 5.0) * in.horizon_s;
  if (near_intersection(span, ego_lane, in.start.s, reach))
    in.weights.ref_speed = std::max(in.weights.ref_speed, options_.keep_clear.junction_ref_speed_weight);
}

std::optional<double> PlannerController::stop_target(const ControlInput& input) {
  const auto& ego = input.world.ego;
  const double s0 = input.guide.ego_s();
  std::optional<double> target;
  std::vector<std::string> still_passing;
  for (const auto& signal : input.world.signals) {
    const bool committed =
        std::find(passing_signals_.begin(), passing_signals_.end(), signal.tls_id) != passing_signals_.end();
    const bool yellow = signal.state == 'y' || signal.state == 'Y';
    const double braking_needed = ego.speed_mps * ego.speed_mps / (2.0 * std::max(signal.distance_m, 0.1));
    // A yellow light is stopped for whenever SUMO would stop for it (it can brake in time
    // with its vType's decel; speed mode keeps that check on, so passing would only get
    // us braked by SUMO, at once and unplanned). Closer, it is passed, and stays passed when it
    // turns red before we are through.
    if (committed || (yellow && braking_needed > yellow_decel_mps2_)) {
      still_passing.push_back(signal.tls_id);
      continue;
    }
    const double s = s0 + signal.distance_m - options_.stop_margin_m;
    target = std::min(target.value_or(s), s);
    break;
  }
  passing_signals_ = still_passing;
  for (const auto& stop : input.world.stops) {
    const auto s_stop = input.guide.s_of(stop.lane_id, stop.end_pos_m);
    if (!s_stop) continue;  // beyond the line: a later build sees it
    // SUMO serves a stop only with the front at its end position (within a few cm); a
    // stop we already stand at keeps us at rest until SUMO lets us go.
    target = std::min(target.value_or(*s_stop), std::max(*s_stop, s0));
    break;
  }
  return target;
}

void PlannerController::ensure_planner(const ControlInput& input, const std::optional<double>& stop_s) {
  const bool same_stop = stop_s.has_value() == planner_stop_s_.has_value() &&
                         (!stop_s || std::abs(*stop_s - *planner_stop_s_) < 0.5);
  if (input.line_rebuilt || !projector_) projector_.emplace(input.guide.line());
  if (planner_ && !input.line_rebuilt && !input.curvature_changed && same_stop) return;
  std::vector<SpeedLimitZone> zones = input.guide.speed_limit_zones();
  // Phase II widens zones by one step's travel at top speed; the slow zone starts that far
  // beyond the stop so the car is not made to crawl the last metres (the Stop task and
  // the s bound stop it at the line).
  const double zone_offset_m = limits_.v_max_mps * options_.dt_s + 0.5;
  if (stop_s && *stop_s > 0.0)
    zones.push_back({*stop_s + zone_offset_m, *stop_s + zone_offset_m + options_.stop_zone_length_m,
                     options_.stop_zone_speed_mps});
  SpeedPlannerSettings settings;
  settings.ac_margin_mps2 = std::max(settings.ac_margin_mps2, options_.ac_margin_mps2);
  // The guide line's and the lanes' curvature (the lateral limit holds on both).
  planner_ = std::make_unique<SpeedPlanner>(input.guide.planning_curvature(), input.guide.line().length(), settings,
                                            zones);
  planner_stop_s_ = stop_s;
  // A new planner has no plan to warm-start from; s is the same only on the same line.
  if (input.line_rebuilt) have_plan_ = false;
}

// The guide-line build failed and the last line does not cover the ego (or there never
// was one): nothing to plan on. Brake along the braking profile (the ladder's last rung)
// until a build succeeds; the next plan then starts cold on the new line.
ControlOutput PlannerController::brake_without_line(const ControlInput& input,
                                                    std::chrono::steady_clock::time_point start,
                                                    double cpu_start_s) {
  const auto& ego = input.world.ego;
  const MotionState now{0.0, std::max(0.0, ego.speed_mps),
                        std::clamp(ego.accel_mps2, limits_.a_min_mps2, limits_.a_max_mps2)};
  const int points = std::max(2, static_cast<int>(std::ceil(input.step_s / options_.dt_s)) + 1);
  const std::vector<TrajectoryPoint> brake = braking_profile(now, limits_, options_.dt_s, points);
  ControlOutput out;
  out.speed_mps = std::max(0.0, plan_at(brake, input.step_s).v);
  out.rung = to_string(Rung::Braking);
  out.status = "no_guide_line";
  out.held_by = "no_guide_line";
  have_plan_ = false;
  out.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  out.solve_cpu_ms = 1000.0 * (thread_cpu_s() - cpu_start_s);
  return out;
}

PlanResult PlannerController::plan_keeping_clear(const SpeedPlannerInput& in, double elapsed_s,
                                                 const ControlInput& input, bool vehicle_inside,
                                                 const PathTimeGraph& graph, ControlOutput& out) {
  const auto solve = [&](const SpeedPlannerInput& problem) {
    return have_plan_ ? planner_->replan(problem, elapsed_s) : planner_->plan(problem);
  };
  const std::optional<JunctionSpan> span = input.relations ? input.relations->ego_junction : std::nullopt;
  KeepClearOptions keep = options_.keep_clear;
  // Standing behind a car in the junction would be standing in its foes' path (and the
  // U-turner at its wait point waits for the ego): waiting before the junction is worth
  // the ego's full braking then, where a queue's wait is worth only a comfortable one.
  if (vehicle_inside) keep.wait_decel_mps2 = std::max(keep.wait_decel_mps2, -limits_.a_min_mps2);
  // Only an intersection: standing in a junction without foes (a motorway diverge, a
  // bend's joint) is in nobody's way, and SUMO's drivers enter one with no room behind
  // it (its junction-blocking check is for links with foes). a10kw P = 0.1: pre829 was
  // held 2.9 m before diverge 9671124 for 40 s while the ramp's queue had room for all
  // but its rear.
  if (!keep.enabled || !span || !span->has_foes || !can_wait_before(*span, in.start.s, in.start.v, keep))
    return solve(in);
  SpeedPlanner::WarmMemory before = planner_->warm_memory();
  PlanResult plan = solve(in);
  // Behind a car standing inside, the plan may still creep at the horizon's end: it
  // ends up standing there all the same.
  // Or it ends short of a bound inside that will not move: it stops there after the horizon.
  const double length = input.world.ego.length_m;
  if (!vehicle_inside && !stands_inside(plan.trajectory, *span, length, keep.standing_speed_mps) &&
      !ends_held_inside(plan.trajectory, graph.s_max, graph.s_max_obstacle, *span, length, in.dt_s))
    return plan;
  SpeedPlanner::WarmMemory tried = planner_->warm_memory();
  planner_->restore_warm_memory(std::move(before));
  SpeedPlannerInput held = in;
  hold_before_junction(held, *span, keep);
  rest_at_waiting_line(held, *span, keep, options_.min_stop_horizon_s);
  PlanResult waiting = solve(held);
  waiting.solve_ms += plan.solve_ms;
  if (waiting.status != PlanStatus::Optimal && waiting.status != PlanStatus::Feasible) {
    planner_->restore_warm_memory(std::move(tried));  // cannot wait within the limits: go on
    plan.solve_ms = waiting.solve_ms;
    return plan;
  }
  out.held_by = "keep_clear " + span->junction_id;
  out.bound_ahead_m = span->entry_s - keep.stop_margin_m - in.start.s;
  return waiting;
}

ControlOutput PlannerController::control(const ControlInput& input) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start_s = thread_cpu_s();
  if (!input.guide.covers_ego()) return brake_without_line(input, start, cpu_start_s);
  const auto& ego = input.world.ego;
  const std::optional<double> stop_s = stop_target(input);
  ensure_planner(input, stop_s);

  SpeedPlannerInput in;
  in.horizon_s = options_.horizon_s;
  in.dt_s = options_.dt_s;
  in.limits = limits_;
  in.weights = preset_weights(options_.preset);
  in.v_ref_mps = std::min(v_ref_mps_ > 0.0 ? v_ref_mps_ : ego.allowed_speed_mps, limits_.v_max_mps);
  const double elapsed = input.world.time_s - last_plan_time_s_;
  // s and v are measured; the acceleration is the plan's (SUMO reports the mean over the
  // last step, which lags a jerk-limited plan by half a step).
  in.start.s = input.guide.ego_s();
  in.start.v = std::max(0.0, ego.speed_mps);
  in.start.a = ego.accel_mps2;
  if (have_plan_) {
    const TrajectoryPoint expected = plan_at(last_plan_.trajectory, elapsed);
    if (std::abs(expected.v - ego.speed_mps) < 0.05) in.start.a = expected.a;
  }
  in.start.a = std::clamp(in.start.a, limits_.a_min_mps2, limits_.a_max_mps2);

  if (stop_s) {
    const double distance = *stop_s - in.start.s;
    // Resting within the horizon is the Stop task; a farther stop is the envelope's slow
    // zone (ensure_planner) and a bound on s.
    if (distance <= 0.5 * in.start.v * in.horizon_s + 15.0) {
      in.task = SpeedTask::Stop;
      in.stop_s = std::max(*stop_s, in.start.s);
      // The Stop task rests at the horizon's end; a horizon that always ends 8 s ahead
      // keeps the arrival 8 s away (the car creeps). Shrink it towards the time a steady
      // slow-down needs (2 d / v), so the arrival comes closer with every step.
      const double time_to_stop = 2.0 * std::max(distance, 0.0) / std::max(in.start.v, 0.5);
      in.horizon_s = std::clamp(time_to_stop + 1.0, options_.min_stop_horizon_s, options_.horizon_s);
    } else {
      // No speeding up towards a far stop: v_ref follows a gentle braking curve to it.
      in.v_ref_mps = std::min(in.v_ref_mps, std::sqrt(2.0 * options_.stop_approach_decel_mps2 * distance));
    }
  }

  // Neighbours -> path-time graph -> s_free(t).
  TimeGrid grid;
  grid.t0_s = 0.0;
  grid.dt_s = options_.dt_s;
  grid.num_points = in.num_points();
  PathTimeOptions pt = options_.path_time;
  pt.ego_max_speed_mps = limits_.v_max_mps;
  pt.ego_max_accel_mps2 = limits_.a_max_mps2;
  pt.ego_max_decel_mps2 = -limits_.a_min_mps2;
  int shared_used = 0;
  const auto predictions = predict_neighbours(input, shared_used);
  const PathTimeGraph graph = build_path_time_graph(*projector_, EgoGeometry{ego.length_m, ego.width_m},
                                                    in.start.s, in.start.v, predictions, grid, pt);
  in.s_min = graph.s_min;
  in.s_max = graph.s_max;
  // Pass-ahead lower bounds make the car speed up to clear a vehicle that will enter
  // behind it; in SUMO that vehicle yields (right of way, its own car following), and a
  // lower bound that a later obstacle's upper bound contradicts forces a least-violation
  // plan that accelerates into the conflict. Off unless asked for.
  // Kept where the ego must clear a crossing car that would otherwise drive through it
  // (the ego entered its path: PathTimeGraph OverEgo).
  if (!options_.respect_pass_ahead)
    for (size_t i = 0; i < in.s_min.size(); ++i)
      if (graph.s_min_obstacle[i] < 0 || !graph.decisions[graph.s_min_obstacle[i]].must_clear)
        in.s_min[i] = -kNlpInfinity;

  if (stop_s) {
    for (auto& s_max : in.s_max) s_max = std::min(s_max, std::max(*stop_s, in.start.s));
    for (size_t i = 0; i < in.s_max.size(); ++i) in.s_min[i] = std::min(in.s_min[i], in.s_max[i]);
  }


  ControlOutput out;
  describe_holder(graph, stop_s, in.start.s, input, out);
  apply_start_weights(ego.speed_mps, out.bound_ahead_m, in.weights);
  apply_junction_weights(input, in);

  const std::string invalid = planner_->validate_input(in);
  PlanResult plan;
  if (!invalid.empty()) {
    // Our own input is wrong (a bug, not solver trouble): stop the run with the message.
    throw std::runtime_error("planner input: " + invalid);
  }
  planner_->settings().replan_budget_iterations = options_.replan_budget_iterations;
  planner_->settings().use_stagewise = options_.use_stagewise;
  if (options_.replan_budget_ms > 0.0) {
    const double used_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    planner_->settings().replan_budget_ms = std::max(options_.replan_budget_ms - used_ms, 1.0);
  }
  const bool vehicle_inside = input.relations && input.relations->ego_junction &&
                              blocked_inside(graph.s_max, graph.s_max_obstacle,
                                             standing_vehicles(predictions, options_.keep_clear.standing_travel_m),
                                             *input.relations->ego_junction, ego.length_m);
  if (have_plan_) maybe_snapshot_replan(ego.id, input.world.time_s, *planner_, in, elapsed);
  plan = plan_keeping_clear(in, elapsed, input, vehicle_inside, graph, out);
  have_plan_ = !plan.trajectory.empty();
  last_plan_time_s_ = input.world.time_s;

  out.rung = to_string(plan.rung);
  out.solver_ms = plan.solve_ms;
  out.status = to_string(plan.status);
  out.past_budget = plan.past_budget;
  out.speed_mps = std::max(0.0, plan_at(plan.trajectory, input.step_s).v);
  if (!plan.trajectory.empty() && out.speed_mps < options_.rest_speed_mps) {
    const TrajectoryPoint later = plan_at(plan.trajectory, options_.rest_window_s);
    if (later.v < options_.rest_speed_mps && later.s - plan.trajectory.front().s < options_.rest_travel_m)
      out.speed_mps = 0.0;  // at rest: no creep (rest_travel_m)
  }
  // Planning ends here; the snapshot files below are the run's output, not planning.
  out.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  out.solve_cpu_ms = 1000.0 * (thread_cpu_s() - cpu_start_s);
  out.predicted_neighbours = static_cast<int>(predictions.size());
  out.shared_plans_used = shared_used;
  if (!plan.trajectory.empty()) out.plan_end_s = plan.trajectory.back().s;
  if (options_.share_plans) out.trajectory = plan.trajectory;

  if (input.artifacts && input.world.time_s - last_snapshot_time_s_ >= options_.snapshot_period_s - 1e-9) {
    last_snapshot_time_s_ = input.world.time_s;
    input.artifacts->write_plan(input.world.time_s, input.guide.route_offset_m(), plan);
    input.artifacts->write_path_time(input.world.time_s, input.guide.route_offset_m(), graph);
  }
  last_plan_ = std::move(plan);  // kept for the next step's warm start and start state
  return out;
}

}  // namespace inlane::sim
