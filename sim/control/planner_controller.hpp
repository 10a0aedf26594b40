#pragma once
// The `planner` controller: neighbours -> predictions -> path-time graph -> Phase II
// (warm-started replan) -> the speed at the end of the next step, every SUMO step.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/geometry/line_projector.hpp"
#include "planner/obstacles/path_time_graph.hpp"
#include "planner/speed/speed_planner.hpp"
#include "planner/speed/speed_presets.hpp"
#include "sim/control/controller.hpp"
#include "sim/control/keep_clear.hpp"
#include "sim/control/predictor.hpp"

namespace inlane::sim {

// The speed mode the planner drives with (Vehicle::setSpeedMode bits): SUMO keeps its
// safe speed (bit 0: never closer than its car-following model allows), right of way at
// junctions (bit 3) and braking for red lights (bit 4); its acceleration and
// deceleration limits (bits 1, 2) are off so that the plan's speed is applied as planned.
constexpr int kPlannerSpeedMode = 0b011001;

struct PlannerControllerOptions {
  SpeedPreset preset = SpeedPreset::Comfort;
  double horizon_s = 8.0;
  double dt_s = 0.1;  // Phase II grid
  SpeedLimits limits;
  PredictorOptions predictor;
  PathTimeOptions path_time;
  double default_v_ref_mps = -1.0;     // when the ego has no inlane.vref param: the lane limit
  // Rest this far before a red or yellow signal's stop line: where SUMO holds the car
  // (jmStoplineGap, 1 m unless its vType sets another; libsumo 1.15 does not report it).
  // At 0.2 m the plan crept on towards a point SUMO never let it reach (osm-town sport at
  // joinedS_2: 0.03 m/s commanded for 92 s, each step clipped to 0; and its approach
  // ended with SUMO's brake from 0.2 m/s to 0 in one step).
  double stop_margin_m = 1.0;
  // A stop ahead becomes a slow zone of the planner's envelope (its braking pass then
  // slows the car early enough, beyond the horizon); zones must be > 0 m/s.
  double stop_zone_speed_mps = 0.3;
  double stop_zone_length_m = 5.0;
  double stop_approach_decel_mps2 = 1.0;  // v_ref <= sqrt(2 b d) at distance d to a stop
  double min_stop_horizon_s = 3.0;        // the Stop task's horizon never gets shorter
  // Centripetal rows plan for ac_max minus this: room for what the closed loop adds to
  // a plan (re-plans as traffic appears, a rebuilt guide line's slightly other kappa).
  double ac_margin_mps2 = 0.1;
  bool respect_pass_ahead = false;  // keep the path-time graph's lower bounds on s
  // Give the path-time graph the right of way at the ego's next junction (SUMO's link
  // priorities): the ego yields where SUMO would make it, and does not brake for
  // crossing traffic that must wait for it.
  bool respect_right_of_way = true;
  // Predict only neighbours whose lanes meet the ego's path (ControlInput::relations);
  // false: every neighbour in the radius, its 2-D footprint alone decides (as before).
  bool use_lane_relations = true;
  // Budget of a step's Phase II solve, in Ipopt iterations (0: none). When Ipopt is still
  // iterating at the budget, its current iterate is the plan if it keeps every limit
  // (status feasible; the next step's solve goes on from it), else the previous plan
  // replayed from the measured state (rung previous_plan); a softened problem takes the
  // least-violating of those and braking, a hard one is solved on past the budget
  // (planner/speed/speed_deadline.hpp). Counted in iterations, not milliseconds, so that runs
  // are reproducible on a loaded machine (what an iteration costs varies with the
  // problem: README "Results" gives the resulting solve times).
  int replan_budget_iterations = 15;
  // Phase II's first rung: the stagewise interior-point solver (Ipopt behind it) instead
  // of Ipopt (inlane sim --solver stagewise).
  bool use_stagewise = false;
  // Optional wall-clock budget of a step's planning (predictions, path-time graph,
  // Phase II), ms; 0: none. Same fallbacks; runs then depend on the machine's speed.
  double replan_budget_ms = 0.0;
  // Liveness: standing before a bend, the comfort weights make a plan that waits until
  // the horizon's end cheaper than one that enters the bend (the ref-speed term is weak
  // against the centripetal one), and every replan waits again: the ego stood 3.1 s and
  // crept 10 s at < 0.3 m/s 9 m before the U-turn with the road free (uturn net,
  // departPos 50, departSpeed 0); behind a standing car it stayed 5 m short of its
  // bound (10 m behind the car, where SUMO's driver closes up to its minGap). At rest
  // with room to move (no bound on the plan within start_free_road_m), it plans with a
  // ref-speed weight of at least start_ref_speed_weight (sport's) until it moves at
  // start_release_mps.
  double start_speed_mps = 0.1;
  double start_free_road_m = 1.0;
  double start_ref_speed_weight = 1.0;
  double start_release_mps = 2.0;
  // A plan that comes to rest creeps towards its bound at mm/s to dm/s for many
  // seconds; SUMO takes any speed above 0.001 m/s for a car that will pass its next link
  // (its junction model registers a request), so a U-turner waiting at its wait point
  // for the ego waited for an ego that crept 2 m before the junction, waiting for it
  // (osm-town 1560223636, tests/reliability/junction_uturn/uturn_blocker: 25 s). A plan
  // that moves the front less than rest_travel_m within rest_window_s and is slower
  // than rest_speed_mps now and at the window's end is sent as speed 0 (a start from
  // rest at the jerk limit covers 5 m in 2 s; a dip to 0.07 m/s that speeds up again
  // within the window is no rest: a10kw's ego behind pre194 at t = 62.3 s, which stood
  // 1 s when it was; the step to 0 is at most 1 m/s^2 for one step).
  double rest_window_s = 2.0;
  double rest_travel_m = 0.5;
  double rest_speed_mps = 0.1;
  // Never stand inside the next junction while the ego can still wait before it
  // (sim/control/keep_clear.hpp).
  KeepClearOptions keep_clear;
  // A fleet: a controlled neighbour is predicted by the plan it made the step before
  // (sim/control/shared_plans.hpp) where SUMO drove it as planned; false: at constant
  // speed (or acceleration) along its lanes, like any other vehicle.
  bool use_shared_plans = true;
  bool share_plans = false;  // put the plan in ControlOutput::trajectory (fleets read it)
  double snapshot_period_s = 1.0;      // plans.csv / path_time.csv every this many seconds
  int speed_mode = kPlannerSpeedMode;
};

class PlannerController final : public Controller {
 public:
  explicit PlannerController(PlannerControllerOptions options);
  const char* name() const override { return "planner"; }
  void on_departure(const std::string& ego_id) override;
  ControlOutput control(const ControlInput& input) override;

 private:
  // Only neighbours whose lanes meet the ego's path (input.relations), each along its
  // lanes or by its shared plan (counted in shared_used).
  std::vector<PredictedVehicle> predict_neighbours(const ControlInput& input, int& shared_used) const;
  // SUMO checks a junction's collisions on the lanes, where it drives the ego: a car that
  // stands (at the horizon's end) at a wait point reaching a few centimetres into the
  // ego's lane (osm-town's cluster junction: 0.15 m into the straight lane, where the guide
  // line runs 0.2 m off it) is in the ego's way though clear of the line's corridor. Its
  // corridor is widened by the lanes' largest offset from the line around where it stands
  // (capped). Not for a crossing car that moves: it crosses the corridor anyway, and the
  // offset over the whole conflict zone (0.55 m at osm-town's cluster_2697454314_...) made
  // one that the ego would pass ahead of a blocker it stopped for inside the junction.
  double crossing_margin_m(const PredictedVehicle& p, const NeighbourAssessment& a, const ControlInput& input) const;
  // hold_at_m >= 0: its front never passes that distance along the chain (it waits
  // there); a red light ahead of it holds it too.
  PredictedVehicle predict_on_chain(const NeighbourState& n, const LaneChain& chain, const ControlInput& input,
                                    double hold_at_m = -1.0, const PredictorOptions* predictor = nullptr) const;
  // A controlled neighbour's own plan instead (input.plans), when it agrees with SUMO.
  bool adopt_shared_plan(const NeighbourState& n, const ControlInput& input, PredictedVehicle& prediction) const;
  // Relation GeometryOnly (or none assessed): along its own lanes if it has any.
  PredictedVehicle predict_by_geometry(const NeighbourState& n, const ControlInput& input) const;
  // Stop task from signals and <stop>s: the guide-line s where the front must rest.
  std::optional<double> stop_target(const ControlInput& input);
  // Phase II for `in`; again with the stop line as a bound when that plan would stand
  // inside the next junction (keep_clear.hpp); names the junction in out.held_by then.
  // vehicle_inside: a vehicle bounds the ego's front inside the next junction
  // (blocked_inside); the ego then waits before it braking up to its full limit.
  // graph: the plan's bounds and who set them, for a plan that ends held inside
  // (ends_held_inside: waits as when it would stand inside).
  PlanResult plan_keeping_clear(const SpeedPlannerInput& in, double elapsed_s, const ControlInput& input,
                                bool vehicle_inside, const PathTimeGraph& graph, ControlOutput& out);
  void ensure_planner(const ControlInput& input, const std::optional<double>& stop_s);
  // No guide line covers the ego (a failed build): the braking profile's next speed.
  ControlOutput brake_without_line(const ControlInput& input, std::chrono::steady_clock::time_point start,
                                   double cpu_start_s);
  void apply_start_weights(double speed_mps, double bound_ahead_m, SpeedWeights& weights);
  // At least keep_clear.junction_ref_speed_weight near an intersection (keep_clear.hpp).
  void apply_junction_weights(const ControlInput& input, SpeedPlannerInput& in) const;

  PlannerControllerOptions options_;
  SpeedLimits limits_;  // options_.limits with v_max capped by the vType's maxSpeed
  double v_ref_mps_ = -1.0;
  std::unique_ptr<SpeedPlanner> planner_;
  std::optional<double> planner_stop_s_;  // the stop zone planner_ was built with
  // The guide line sampled for the path-time graph, kept until the line is rebuilt
  // (sampling it took as long as the graph itself, every step).
  std::optional<LineProjector> projector_;
  std::vector<std::string> passing_signals_;  // yellow lights we were too close to stop for
  double yellow_decel_mps2_ = 4.0;  // the ego vType's decel: SUMO stops for yellow if that suffices
  PlanResult last_plan_;
  bool have_plan_ = false;
  bool starting_ = false;  // apply_start_weights: pulling away from rest
  double last_plan_time_s_ = 0.0;
  double last_snapshot_time_s_ = -1e300;
};

}  // namespace inlane::sim
