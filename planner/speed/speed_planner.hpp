#pragma once
// Phase II's public surface (Ruckig-like):
//
//   SpeedPlanner planner(guide_line);                 // envelope over the whole road
//   SpeedPlannerInput in;  in.start = {s, v, a};  in.v_ref_mps = 20; ...
//   if (auto error = planner.validate_input(in); !error.empty()) ...
//   PlanResult plan = planner.plan(in);               // offline, cold start
//   PlanResult next = planner.replan(in2, 0.1);       // online: warm start from `plan`
//                                                     // shifted by the elapsed time
// The fallback chain is Ipopt -> SLSQP (condensed) -> jerk-limited braking, with the
// stagewise interior-point solver as an optional first rung (use_stagewise); an
// infeasible start is solved softened (slacks, L1 penalty) and flagged LeastViolation.
#include <optional>
#include <string>
#include <vector>

#include "planner/geometry/guide_line.hpp"
#include "planner/solvers/ipopt_solver.hpp"
#include "planner/speed/plan_result.hpp"
#include "planner/solvers/slsqp_solver.hpp"
#include "planner/solvers/stagewise/stagewise_solver.hpp"
#include "planner/solvers/solve_result.hpp"
#include "planner/speed/speed_envelope.hpp"
#include "planner/speed/speed_limits.hpp"
#include "planner/speed/speed_presets.hpp"
#include "planner/speed/speed_problem.hpp"
#include "planner/speed/speed_stagewise.hpp"

namespace inlane {

enum class SpeedTask {
  Cruise,  // reach v_ref, stay behind slower traffic (s_max)
  Stop,    // rest at stop_s (v = a = 0 at the end), never beyond it
};
const char* to_string(SpeedTask task);

struct SpeedPlannerInput {
  MotionState start;  // s: guide-line arc length of the ego's front bumper
  double v_ref_mps = 20.0;
  double horizon_s = 8.0;  // grid t_i = i dt, i = 0 .. round(horizon / dt)
  double dt_s = 0.1;
  SpeedTask task = SpeedTask::Cruise;
  double stop_s = 0.0;  // Stop: where the front bumper comes to rest
  SpeedLimits limits;
  SpeedWeights weights = preset_weights(SpeedPreset::Comfort);
  // s_free(t_i) from the path-time graph: empty, or one entry per grid point
  // (+-kNlpInfinity where free).
  std::vector<double> s_min, s_max;

  int num_points() const;
};

enum class SolverChoice { Ipopt, Slsqp, Stagewise };

// How far the start of a replan may be from where the previous plan said the car would
// be for the previous solve's multipliers to be reused (warm_start_init_point).
struct WarmStartTolerance {
  double s_m = 0.05;
  double v_mps = 0.02;
  double a_mps2 = 0.05;
};

struct SpeedPlannerSettings {
  // The stagewise interior-point solver as the first rung, Ipopt behind it (off: Ipopt
  // is the first rung). The budget rules below apply to it as to Ipopt: it gets the
  // budget, Ipopt what is left of it.
  bool use_stagewise = false;
  StagewiseSettings stagewise = default_stagewise();
  StagewiseSettings stagewise_warm = default_stagewise_warm();
  // Softened problems (infeasible starts): the monotone barrier and Ipopt's filter line
  // search, which fail less often there than the adaptive barrier with the merit
  // function (stagewise_solver_test's report), cold or warm.
  bool stagewise_soft_filter = true;
  bool use_ipopt = true;  // the first rung (the second behind the stagewise solver)
  bool use_slsqp = true;  // the second rung (condensed problem)
  IpoptSettings ipopt = default_ipopt();
  IpoptSettings ipopt_warm = default_ipopt_warm();
  WarmStartTolerance warm_start_tolerance;
  SlsqpSettings slsqp = default_slsqp();
  // SLSQP on the softened problem of an infeasible start (even braking breaks a limit)
  // that the solvers before it failed: off, braking follows. On a car SUMO inserted at 34 m/s into a bend (a10kw prefill)
  // it spent 3.8 G instructions (1.5-6 s, 89 % of that step, in a few iterations of its
  // dense least-squares subproblem: an evaluation cap does not bound it) and failed too;
  // a fleet plans many such cars at once.
  bool slsqp_on_softened = false;
  SpeedEnvelopeOptions envelope;
  // The centripetal rows use ac_max minus this, so that the constant-jerk motion also
  // stays under ac_max between grid points.
  double ac_margin_mps2 = 0.02;
  double slack_weight = 1e4;
  // Online replans (replan() with a previous plan): wall-clock budget for the whole call,
  // 0 for none. When Ipopt is still iterating at the deadline (or at the iteration budget
  // below), the plan is its current iterate rolled out from the start if that keeps every
  // limit (PlanStatus::Feasible; the next replan goes on from it), else the previous plan
  // replayed from the current state if that does (Rung::PreviousPlan, Feasible). Else a
  // softened problem takes whichever of the two and the braking profile breaks the limits
  // least, and a hard one is solved on past the budget (PlanResult::past_budget; a late
  // plan beats braking, and SLSQP cannot keep a deadline). See planner/speed/speed_deadline.hpp.
  double replan_budget_ms = 0.0;
  // The same, counted in Ipopt iterations (0 for none): deterministic, unlike the clock,
  // so that a closed-loop run does not depend on the machine's load.
  int replan_budget_iterations = 0;
  // LeastViolation: a limit (without the between-grid margins) broken by more than this
  // after the start point, or by the start state itself; the continuity residuals are
  // reported in max_violation, never flagged (speed_plan_violation.hpp).
  double limit_tolerance = 1e-6;

  static StagewiseSettings default_stagewise();
  static StagewiseSettings default_stagewise_warm();
  static IpoptSettings default_ipopt();
  static IpoptSettings default_ipopt_warm();
  static SlsqpSettings default_slsqp();
};

class SpeedPlanner {
 public:
  // curvature(s) over [0, road_length_m]; the envelope covers the whole known road.
  SpeedPlanner(CurvatureFunction curvature, double road_length_m, SpeedPlannerSettings settings = {},
               std::vector<SpeedLimitZone> speed_limit_zones = {});
  explicit SpeedPlanner(const GuideLine& line, SpeedPlannerSettings settings = {},
                        std::vector<SpeedLimitZone> speed_limit_zones = {});

  // Empty when the input is usable; otherwise one line naming the field.
  std::string validate_input(const SpeedPlannerInput& input) const;

  // Offline: cold start from the envelope-following guess.
  PlanResult plan(const SpeedPlannerInput& input);
  // Online: warm start from the previous plan shifted by elapsed_s (cold when none).
  PlanResult replan(const SpeedPlannerInput& input, double elapsed_s);

  // What a replan warm-starts from (the previous plan and its solver's multipliers).
  // A caller that tries a plan and may discard it saves this before and restores it
  // after, so that the next replan starts from the plan it kept.
  struct WarmMemory {
    std::vector<TrajectoryPoint> trajectory;
    std::optional<SolveResult> multipliers;
    int multipliers_n = 0;
    std::vector<int> block_begin, block_rows;
    bool soft = false;
    std::optional<SpeedProblemDefinition> definition;
  };
  WarmMemory warm_memory() const;
  void restore_warm_memory(WarmMemory memory);

  // The envelope these limits give (built on first use, kept while they stay).
  const SpeedEnvelope& envelope(const SpeedLimits& limits, double dt_s = 0.1);
  SpeedPlannerSettings& settings() { return settings_; }
  const SpeedPlannerSettings& settings() const { return settings_; }
  // The definition of the last plan (for tests and tools).
  const std::optional<SpeedProblemDefinition>& last_definition() const { return last_definition_; }
  // What the planner was built with (for a replan's snapshot: sim/io/replan_snapshot.hpp).
  const CurvatureFunction& curvature() const { return curvature_; }
  double road_length_m() const { return road_length_m_; }
  const std::vector<SpeedLimitZone>& zones() const { return zones_; }

 private:
  class Solve;  // one plan() / replan() call, rung by rung (planner/speed/speed_planner_solve.cpp)
  PlanResult solve(const SpeedPlannerInput& input, const std::vector<TrajectoryPoint>* warm_trajectory,
                   double elapsed_s);
  SpeedProblemDefinition make_definition(const SpeedPlannerInput& input);
  void ensure_envelopes(const SpeedLimits& limits, double dt_s);
  // The last Ipopt solve's multipliers moved `shift` grid points earlier onto `problem`
  // (warm_start_init_point), or nullopt when they do not correspond.
  std::optional<SolveResult> shifted_multipliers(const SpeedProblem& problem, int shift) const;
  // Keeps a solve's iterate and multipliers for the next replan's warm start (Ipopt's
  // or the stagewise solver's: both report them with the same meaning).
  void remember_ipopt(const SpeedProblem& problem, const SolveResult& solved);

  CurvatureFunction curvature_;
  double road_length_m_ = 0.0;
  SpeedPlannerSettings settings_;
  std::vector<SpeedLimitZone> zones_;
  std::optional<SpeedLimits> envelope_limits_;
  double envelope_dt_s_ = 0.0;
  SpeedEnvelope envelope_;        // curvature + limits + braking pass
  SpeedEnvelope limit_envelope_;  // speed-limit zones only (empty without zones)

  // The previous plan, for warm starts.
  std::vector<TrajectoryPoint> last_trajectory_;
  std::optional<SolveResult> last_ipopt_;
  int last_ipopt_n_ = 0;                          // its grid points
  std::vector<int> last_ipopt_block_begin_, last_ipopt_block_rows_;
  bool last_soft_ = false;
  std::optional<SpeedProblemDefinition> last_definition_;
  StagewiseSlot stagewise_;  // the stagewise solver, reused from replan to replan
};

}  // namespace inlane
