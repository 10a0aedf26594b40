#pragma once
// A speed controller for the ego: either SUMO's own driver (no command) or the planner.
#include <optional>
#include <string>
#include <vector>

#include "planner/speed/speed_envelope.hpp"
#include "planner/speed/plan_result.hpp"
#include "sim/control/guide_line_tracker.hpp"
#include "sim/control/shared_plans.hpp"
#include "sim/sumo/world_snapshot.hpp"

namespace inlane::sim {

class RunArtifacts;
struct NeighbourRelations;

struct ControlInput {
  const WorldSnapshot& world;
  const GuideLineTracker& guide;
  const SpeedEnvelope& envelope;  // of guide.line(), same for both controllers
  bool line_rebuilt = false;      // the guide line changed since the last step
  double step_s = 0.1;
  RunArtifacts* artifacts = nullptr;  // where to record plan snapshots (may be null)
  LaneLookup lanes;                   // static lane data (neighbours' lanes ahead)
  // Each neighbour's relation to the ego's path (same order as world.neighbours); null:
  // not assessed (then every neighbour is predicted, by geometry alone).
  const NeighbourRelations* relations = nullptr;
  // The plans of the other controlled vehicles, as of the last step (null: none shared).
  const SharedPlans* plans = nullptr;
  // guide.planning_curvature() changed on the same line (a deferred rebuild's bends).
  bool curvature_changed = false;
};

struct ControlOutput {
  std::optional<double> speed_mps;  // speed at the end of the next step; none: SUMO drives
  std::string rung = "sumo";
  double solve_ms = 0.0;   // the whole planning step: lane relations, predictions, path-time graph, Phase II
  double solver_ms = 0.0;  // Phase II's solver calls alone (PlanResult::solve_ms)
  double solve_cpu_ms = 0.0;  // solve_ms's work in the planning thread's CPU time
  std::string status;      // Phase II's PlanStatus (optimal, least_violation, ...)
  bool past_budget = false;  // Phase II solved on past its replan budget
  // What bounds the plan nearest ahead (for the stall log): a neighbour's id, its lane
  // relation and decision reason, or "stop" / "none"; and that bound's distance ahead.
  std::string held_by = "none";
  double bound_ahead_m = -1.0;
  int predicted_neighbours = 0;  // neighbours that entered the path-time graph
  int shared_plans_used = 0;     // of those, predicted by their own shared plan
  double plan_end_s = -1.0;      // guide-line s where the plan ends (< 0: no plan)
  std::vector<TrajectoryPoint> trajectory;  // the plan (empty: none), shared with the fleet
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual const char* name() const = 0;
  // Called once, the first step the ego is in the network (e.g. to set its speed mode).
  virtual void on_departure(const std::string& /*ego_id*/) {}
  virtual ControlOutput control(const ControlInput& input) = 0;
};

// The baseline: the ego's own SUMO car-following model (Krauss unless its vType says
// otherwise), untouched.
class SumoController final : public Controller {
 public:
  const char* name() const override { return "sumo"; }
  ControlOutput control(const ControlInput&) override {
    ControlOutput out;
    out.held_by = "sumo";  // SUMO's own driver decides (stall log)
    return out;
  }
};

}  // namespace inlane::sim
