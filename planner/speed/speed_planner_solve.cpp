// One plan() / replan() call of SpeedPlanner, step by step: the starting point, Ipopt
// (with the budget rules of planner/speed/speed_deadline.hpp), SLSQP, the braking profile.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "planner/speed/braking_profile.hpp"
#include "planner/speed/speed_condensed_problem.hpp"
#include "planner/speed/speed_deadline.hpp"
#include "planner/speed/speed_plan_violation.hpp"
#include "planner/speed/speed_planner.hpp"
#include "planner/speed/speed_previous_plan.hpp"
#include "planner/speed/speed_problem_guess.hpp"
#include "planner/speed/speed_stagewise.hpp"

namespace inlane {
namespace {

// A budgeted solver still gets this long (its set-up alone takes about a millisecond).
constexpr double kMinSolverTimeS = 1e-3;
// Largest violation of a limit by a plan that is still called optimal or feasible
// (Ipopt's constr_viol_tol; the randomised batch checks the limits to it).
constexpr double kFeasibleTolerance = 1e-6;
// An iteration budget counted in Ipopt iterations allows the stagewise solver this many
// of its own per Ipopt iteration (one costs about a tenth: speed_bench).
constexpr int kStagewiseIterationsPerIpoptIteration = 4;
// ... and SLSQP one objective evaluation (with its line search and dense QP, about an
// Ipopt iteration: speed_bench BM_(Ipopt|Slsqp)Cold/81, SLSQP 28 evaluations in 30 ms,
// Ipopt 11 iterations in 12 ms). Unbounded, SLSQP on a softened replan took 2.4 s
// (braunschweig sport) and 1-3 s in fleets.
constexpr int kSlsqpEvaluationsPerIpoptIteration = 1;

// The previous plan's constant-jerk motion at time t; beyond its end the last speed is
// held.
MotionState previous_plan_at(const std::vector<TrajectoryPoint>& prev, double t, double dt) {
  const double prev_dt = prev.size() > 1 ? prev[1].t - prev[0].t : dt;
  const int m = static_cast<int>(std::floor(t / prev_dt + 1e-9));
  if (m + 1 < static_cast<int>(prev.size())) {
    const TrajectoryPoint& p = prev[std::max(0, m)];
    return step_constant_jerk({p.s, p.v, p.a}, p.jerk, t - p.t);
  }
  const TrajectoryPoint& p = prev.back();
  return {p.s + p.v * (t - p.t), p.v, 0.0};
}

// The previous plan sampled at elapsed + i dt. Point 0 is replaced by the measured state.
std::vector<TrajectoryPoint> shifted(const std::vector<TrajectoryPoint>& prev, double elapsed_s,
                                     const MotionState& start, double dt, int n) {
  std::vector<TrajectoryPoint> out(n);
  for (int i = 0; i < n; ++i) {
    const MotionState x = previous_plan_at(prev, elapsed_s + i * dt, dt);
    out[i] = {i * dt, x.s, std::max(0.0, x.v), x.a, 0.0};
  }
  out[0] = {0.0, start.s, start.v, start.a, 0.0};
  for (int i = 0; i + 1 < n; ++i) out[i].jerk = (out[i + 1].a - out[i].a) / dt;
  return out;
}

// The problem's variables for a trajectory: its states, no slack.
std::vector<double> point_of(const SpeedProblem& problem, const std::vector<TrajectoryPoint>& trajectory) {
  std::vector<double> x(problem.num_variables(), 0.0);
  const std::vector<double> states = states_of(trajectory);
  std::copy(states.begin(), states.end(), x.begin());
  return x;
}

// The values the problem fixes (the start; v = a = 0 at a stop's rest point) are the
// definition's, not a solver's estimate of them: SLSQP met a rest point's v = 0 only to
// its tolerance (v = -4e-6 m/s, a fuzz input), a speed no plan should command.
std::vector<double> with_fixed_values(const SpeedProblem& problem, std::vector<double> x) {
  std::vector<double> lo(problem.num_variables()), hi(problem.num_variables());
  problem.variable_bounds(lo.data(), hi.data());
  for (int k = 0; k < problem.layout().state_count(); ++k)
    if (lo[k] == hi[k]) x[k] = lo[k];
  return x;
}

// The real limits every answer is judged by: the problem hard and without the
// between-grid margins. Built once per solve (a SpeedProblem's set-up is not free, and a
// budget stop judges up to three candidates).
SpeedProblem real_limits_problem(SpeedProblemDefinition def) {
  def.soft = false;
  def.ac_margin_mps2 = def.v_margin_mps = def.s_margin_m = 0.0;
  return SpeedProblem(std::move(def));
}

std::string describe(const SolveResult& r) {
  std::ostringstream out;
  out << to_string(r.solver) << ": " << r.status << " after " << r.iterations << " iterations";
  return out.str();
}

// Ipopt stopped by its time or iteration limit (not by trouble with the problem).
bool stopped_early(const SolveResult& r) {
  return r.status == "Maximum_CpuTime_Exceeded" || r.status == "Maximum_WallTime_Exceeded" ||
         r.status == "Maximum_Iterations_Exceeded";
}

// A solver that reports success with a non-finite point (or objective) has not solved
// anything: its answer is treated as a failure (INLANE_FAULT=ipopt_nan found a NaN
// "optimal" plan commanding 0 m/s).
bool solved(const SolveResult& r) {
  if (!r.success || !std::isfinite(r.objective)) return false;
  for (double v : r.x)
    if (!std::isfinite(v)) return false;
  return !r.x.empty();
}

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

// The state of one call; each rung is a method, run() is the chain.
class SpeedPlanner::Solve {
 public:
  Solve(SpeedPlanner& planner, const SpeedPlannerInput& input, const std::vector<TrajectoryPoint>* warm,
        double elapsed_s)
      : planner_(planner), settings_(planner.settings_), in_(input), warm_(warm), elapsed_s_(elapsed_s),
        def_(planner.make_definition(input)), n_(def_.num_points),
        brake_(braking_profile(input.start, input.limits, input.dt_s, n_)) {}

  PlanResult run() {
    prepare();
    if (!start_admits_plan_) {
      notes_ << no_plan_reason_;
    } else {
      if (settings_.use_stagewise) run_stagewise();
      if (!solved_ && !soft_deadline_braking_) {
        if (settings_.use_ipopt) run_ipopt();
        else notes_ << "ipopt disabled; ";
      }
    }
    if (start_admits_plan_ && !soft_deadline_braking_ && !solved_) {
      if (!settings_.use_slsqp) notes_ << "slsqp disabled; ";
      else if (start_infeasible_ && !settings_.slsqp_on_softened)
        notes_ << "slsqp not tried on the softened problem of an infeasible start; ";
      else if (result_.past_budget) notes_ << "slsqp not tried past the budget; ";
      else run_slsqp();
    }
    if (!solved_) fall_back_to_braking();
    return done();
  }

 private:
  // What one Ipopt attempt leaves for the next.
  enum class Attempt { Done, Retry, GiveUp };

  // The starting point (the previous plan shifted, or the envelope followed), whether a
  // plan within the limits exists at all, and whether the problem must be softened.
  void prepare() {
    // A start off the previous plan (SUMO clipped the command, a measured acceleration)
    // makes its multipliers mislead: from them the monotone barrier needs up to ~150
    // iterations. Then only the shifted states are reused, with the cold settings.
    if (warm_) {
      const MotionState predicted = previous_plan_at(*warm_, elapsed_s_, in_.dt_s);
      const WarmStartTolerance& tol = settings_.warm_start_tolerance;
      start_on_previous_plan_ = std::abs(predicted.s - in_.start.s) <= tol.s_m &&
                                std::abs(predicted.v - in_.start.v) <= tol.v_mps &&
                                std::abs(predicted.a - in_.start.a) <= tol.a_mps2;
    }
    def_.initial_states = states_of(warm_ ? shifted(*warm_, elapsed_s_, in_.start, in_.dt_s, n_) : cold_guess());
    // v >= 0 is a hard bound (never softened): from a start that cannot release its
    // braking in time (e.g. SUMO braked harder than planned, just before standstill) no
    // solver can succeed, and proving infeasibility costs them hundreds of milliseconds.
    start_admits_plan_ = can_release_brake_in_time(in_.start, in_.limits, in_.dt_s);
    if (!start_admits_plan_) {
      std::ostringstream why;
      why << "start v = " << in_.start.v << " m/s, a = " << in_.start.a
          << " m/s^2 cannot release its braking within the jerk limit before v < 0: no plan within the limits; ";
      no_plan_reason_ = why.str();
    }
    // Braking is the slowest motion: if even it breaks a constraint, the start is
    // infeasible and the problem is solved softened (least violation).
    SpeedProblemDefinition check = def_;
    check.soft = false;
    hard_.emplace(std::move(check));
    def_.soft = max_violation(*hard_, states_of(brake_)) > 1e-7;
    start_infeasible_ = def_.soft;
    real_limits_.emplace(real_limits_problem(def_));  // the attempts below change only def_.soft
    // v <= v_max is hard too: a car SUMO inserted faster than v_max that even braking
    // keeps above it at a later grid point (a10kw's motorway, 30-34 m/s) has no plan
    // either; the solvers spent 40-330 ms CPU proving it (the 250 s penetration study).
    if (start_admits_plan_) {
      const int over = first_point_braking_exceeds_v_max();
      if (over > 0) {
        start_admits_plan_ = false;
        std::ostringstream why;
        why << "start v = " << in_.start.v << " m/s: braking still exceeds v_max = " << in_.limits.v_max_mps
            << " m/s at point " << over << ": no plan within the limits; ";
        no_plan_reason_ = why.str();
      }
    }
    budgeted_ = warm_ != nullptr && (timed() || settings_.replan_budget_iterations > 0);
  }

  // The first grid point after the start where the braking profile (the slowest motion)
  // is above the problem's bound on v, 0 when there is none.
  int first_point_braking_exceeds_v_max() const {
    const double bound = std::max(0.0, in_.limits.v_max_mps - def_.v_margin_mps);
    for (int i = 1; i < static_cast<int>(brake_.size()); ++i)
      if (brake_[i].v > bound + 1e-9) return i;
    return 0;
  }

  std::vector<TrajectoryPoint> cold_guess() const {
    GuessInput g;
    g.start = in_.start;
    g.v_ref_mps = in_.v_ref_mps;
    g.limits = in_.limits;
    g.envelope = &planner_.envelope_;
    g.s_max = def_.s_max;
    g.follow_decel_mps2 = settings_.envelope.decel_mps2;
    g.dt_s = in_.dt_s;
    g.num_points = n_;
    return envelope_following_guess(g);
  }

  // The stagewise interior-point solver on the problem as prepared (hard, or softened
  // for an infeasible start), warm from the previous solve as Ipopt would be. When it
  // fails or runs out of budget, Ipopt takes over with what is left.
  void run_stagewise() {
    const SpeedProblem& problem = current_problem();
    std::optional<SolveResult> warm_start;
    const double steps = elapsed_s_ / in_.dt_s;
    if (warm_ && start_on_previous_plan_ && std::abs(steps - std::round(steps)) < 1e-6)
      warm_start = planner_.shifted_multipliers(problem, static_cast<int>(std::lround(steps)));
    StagewiseSettings sw = warm_start ? settings_.stagewise_warm : settings_.stagewise;
    if (def_.soft && settings_.stagewise_soft_filter) sw.filter = true, sw.adaptive_mu = false;
    if (budgeted_ && timed()) sw.max_wall_ms = budget_left_s() * 1000.0;
    if (budgeted_ && settings_.replan_budget_iterations > 0)
      sw.max_iterations =
          std::min(sw.max_iterations, kStagewiseIterationsPerIpoptIteration * settings_.replan_budget_iterations);
    const SolveResult r = solve_stagewise(problem, sw, warm_start ? &*warm_start : nullptr, &planner_.stagewise_);
    result_.solve_ms += r.solve_ms;
    if (solved(r) && r.max_violation <= kFeasibleTolerance) {
      finish(problem, r.x, Rung::Stagewise, r.iterations);
      planner_.remember_ipopt(problem, r);
      return;
    }
    // Out of budget: the same rules as for Ipopt (its iterate, the previous plan, or
    // Ipopt solving on past the budget).
    if (budgeted_ && stopped_early(r)) {
      at_budget(problem, r, Rung::Stagewise);
      return;
    }
    notes_ << describe(r) << (def_.soft ? "" : " (hard)") << "; ";
  }

  // The hard problem, then (when it fails) its least-violation form.
  void run_ipopt() {
    for (int attempt = 0; attempt < 2; ++attempt)
      if (ipopt_attempt(attempt) != Attempt::Retry) break;
  }

  Attempt ipopt_attempt(int attempt) {
    const SpeedProblem& problem = current_problem();
    std::optional<SolveResult> warm_start;
    // Multipliers move by whole grid steps only: half a step off they would mislead.
    const double steps = elapsed_s_ / in_.dt_s;
    if (warm_ && start_on_previous_plan_ && attempt == 0 && std::abs(steps - std::round(steps)) < 1e-6)
      warm_start = planner_.shifted_multipliers(problem, static_cast<int>(std::lround(steps)));
    IpoptSettings ipopt = warm_start ? settings_.ipopt_warm : settings_.ipopt;
    if (budgeted_ && timed()) ipopt.max_wall_ms = budget_left_s() * 1000.0;
    if (budgeted_ && settings_.replan_budget_iterations > 0)
      ipopt.max_iterations = std::min(ipopt.max_iterations, settings_.replan_budget_iterations);
    const SolveResult r = solve_ipopt(problem, ipopt, warm_start ? &*warm_start : nullptr);
    result_.solve_ms += r.solve_ms;
    if (solved(r)) {
      finish(problem, r.x, Rung::Ipopt, r.iterations);
      planner_.remember_ipopt(problem, r);
      return Attempt::Done;
    }
    if (budgeted_ && stopped_early(r)) return at_budget(problem, r, Rung::Ipopt);
    notes_ << describe(r) << (def_.soft ? "" : " (hard)") << "; ";
    planner_.last_ipopt_.reset();
    if (def_.soft) return Attempt::GiveUp;
    def_.soft = true;  // the hard problem failed: try its least-violation form
    return Attempt::Retry;
  }

  // A solver (`rung`: Ipopt or the stagewise one) stopped at the budget: see
  // planner/speed/speed_deadline.hpp. Solving on past the budget is Ipopt's.
  Attempt at_budget(const SpeedProblem& problem, const SolveResult& r, Rung rung) {
    notes_ << describe(r) << " (budget";
    if (timed()) notes_ << " " << settings_.replan_budget_ms << " ms";
    if (settings_.replan_budget_iterations > 0) notes_ << " " << settings_.replan_budget_iterations << " iterations";
    notes_ << ")";
    planner_.last_ipopt_.reset();
    const double tail_decel = std::min(settings_.envelope.decel_mps2, -in_.limits.a_min_mps2);
    DeadlineCandidates candidates;
    if (r.iterations > 0)
      candidates.iterate = replay_previous_plan(problem.trajectory(r.x.data()), 0.0, in_.start, in_.limits, in_.dt_s,
                                                n_, tail_decel);
    candidates.replay = replay_previous_plan(*warm_, elapsed_s_, in_.start, in_.limits, in_.dt_s, n_, tail_decel);
    candidates.braking = brake_;
    const DeadlineChoice choice = choose_at_deadline(
        candidates, def_.soft, [this](const auto& traj) { return violation_after_start(traj); }, kFeasibleTolerance);
    notes_ << choice.note;
    switch (choice.answer) {
      case DeadlineAnswer::Braking:
        notes_ << "; ";
        soft_deadline_braking_ = true;
        return Attempt::Done;
      case DeadlineAnswer::SolveOn: return solve_on(problem, r);
      default: break;
    }
    const bool from_iterate =
        choice.answer == DeadlineAnswer::Iterate || choice.answer == DeadlineAnswer::LeastViolatingIterate;
    finish(problem, point_of(problem, *choice.trajectory), from_iterate ? rung : Rung::PreviousPlan,
           from_iterate ? r.iterations : 0);
    const bool least = choice.answer == DeadlineAnswer::LeastViolatingIterate ||
                       choice.answer == DeadlineAnswer::LeastViolatingReplay;
    // A start beyond a limit is in every candidate (the point is fixed): flagged all the same.
    const bool beyond = least || start_excess_ > settings_.limit_tolerance;
    result_.status = beyond ? PlanStatus::LeastViolation : PlanStatus::Feasible;
    // The next replan goes on from this iterate and its multipliers (anytime: the
    // iterations carry over from step to step).
    if (from_iterate) planner_.remember_ipopt(problem, r);
    return Attempt::Done;
  }

  // A hard problem that nothing within the budget solves: a late plan beats the braking
  // profile, and SLSQP cannot keep a deadline (one of its iterations on the softened
  // problem takes longer than the budget).
  Attempt solve_on(const SpeedProblem& problem, const SolveResult& stopped) {
    notes_ << "; ";
    budgeted_ = false;
    const SolveResult late = solve_ipopt(problem, settings_.ipopt_warm, &stopped);
    result_.solve_ms += late.solve_ms;
    result_.past_budget = true;
    if (solved(late)) {
      finish(problem, late.x, Rung::Ipopt, stopped.iterations + late.iterations);
      planner_.remember_ipopt(problem, late);
      return Attempt::Done;
    }
    notes_ << describe(late) << " (hard); ";
    def_.soft = true;  // as after any failed hard attempt: try the least-violation form
    // ... within the replan's budget again, and without SLSQP (run()): unbounded, the
    // softened Ipopt and SLSQP after a failed late solve took 2.4-4.5 s CPU a step (a10kw,
    // town37 at t = 119.9 s).
    budgeted_ = true;
    return Attempt::Retry;
  }

  void run_slsqp() {
    const SpeedProblem& problem = current_problem();
    SpeedCondensedProblem condensed(problem);
    SlsqpSettings slsqp = settings_.slsqp;
    if (budgeted_ && timed())
      slsqp.max_time_s = slsqp.max_time_s > 0.0 ? std::min(slsqp.max_time_s, budget_left_s()) : budget_left_s();
    if (budgeted_ && settings_.replan_budget_iterations > 0)
      slsqp.max_evaluations = std::min(slsqp.max_evaluations,
                                       kSlsqpEvaluationsPerIpoptIteration * settings_.replan_budget_iterations);
    const SolveResult r = solve_slsqp(condensed, slsqp);
    result_.solve_ms += r.solve_ms;
    if (solved(r)) finish(problem, condensed.full_point(r.x.data()), Rung::Slsqp, r.iterations);
    else notes_ << describe(r) << "; ";
  }

  // The last rung: feasible by construction (it holds the car at rest where v would turn
  // negative).
  void fall_back_to_braking() {
    result_.rung = Rung::Braking;
    result_.status = PlanStatus::Fallback;
    result_.trajectory = brake_;
    result_.iterations = 0;
    const SpeedProblem& problem = current_problem();
    const std::vector<double> x = point_of(problem, brake_);
    result_.objective = problem.objective_without_slack(x.data());
    result_.max_violation = violation_of(brake_).worst();
    notes_ << "braking profile";
    planner_.last_ipopt_.reset();
  }

  void finish(const SpeedProblem& problem, const std::vector<double>& solved_x, Rung rung, int iterations) {
    const std::vector<double> x = with_fixed_values(problem, solved_x);
    result_.rung = rung;
    result_.trajectory = problem.trajectory(x.data());
    result_.iterations = iterations;
    result_.objective = problem.objective_without_slack(x.data());
    result_.slack_used = problem.slack_sum(x.data());
    // Flagged by the limits (and the start's own excess) alone: slack that only ate into
    // the between-grid margins is no violation, and the continuity residuals are the
    // solvers' tolerance (speed_plan_violation.hpp).
    const PlanViolation violation = violation_of(result_.trajectory);
    start_excess_ = violation.start;
    result_.max_violation = violation.worst();
    const bool beyond = std::max(violation.limits, violation.start) > settings_.limit_tolerance;
    result_.status = beyond ? PlanStatus::LeastViolation : PlanStatus::Optimal;
    solved_ = true;
  }

  PlanResult done() {
    result_.message = notes_.str();
    if (result_.message.size() >= 2 && result_.message.compare(result_.message.size() - 2, 2, "; ") == 0)
      result_.message.resize(result_.message.size() - 2);
    result_.total_ms = elapsed_ms(t_begin_);
    planner_.last_trajectory_ = result_.trajectory;
    planner_.last_definition_ = def_;
    return std::move(result_);
  }

  // The problem as def_ stands (hard or softened), built once per call: a SpeedProblem's
  // set-up was a sixth of a warm stagewise replan, and the hard one is built anyway to
  // judge the braking profile.
  const SpeedProblem& current_problem() {
    std::optional<SpeedProblem>& problem = def_.soft ? soft_ : hard_;
    if (!problem) problem.emplace(def_);
    return *problem;
  }

  PlanViolation violation_of(const std::vector<TrajectoryPoint>& trajectory) const {
    return plan_violation(*real_limits_, states_of(trajectory));
  }
  // How the budget's candidates are compared: all start at the same fixed point, so its
  // own excess tells none from another.
  double violation_after_start(const std::vector<TrajectoryPoint>& trajectory) const {
    const PlanViolation v = violation_of(trajectory);
    return std::max(v.limits, v.equalities);
  }
  // Online replans may have a time budget: each solver gets what is left of it.
  bool timed() const { return settings_.replan_budget_ms > 0.0; }
  double budget_left_s() const {
    return std::max(kMinSolverTimeS, (settings_.replan_budget_ms - elapsed_ms(t_begin_)) / 1000.0);
  }

  const std::chrono::steady_clock::time_point t_begin_ = std::chrono::steady_clock::now();
  SpeedPlanner& planner_;
  const SpeedPlannerSettings& settings_;
  const SpeedPlannerInput& in_;
  const std::vector<TrajectoryPoint>* warm_;
  const double elapsed_s_;
  SpeedProblemDefinition def_;
  const int n_;
  const std::vector<TrajectoryPoint> brake_;
  std::optional<SpeedProblem> real_limits_;
  std::optional<SpeedProblem> hard_, soft_;  // current_problem()
  bool start_on_previous_plan_ = false;
  bool start_admits_plan_ = true;
  std::string no_plan_reason_;  // why no plan within the limits exists, when !start_admits_plan_
  bool budgeted_ = false;
  bool solved_ = false;
  // A softened replan out of time whose candidates break the limits more than braking.
  bool soft_deadline_braking_ = false;
  bool start_infeasible_ = false;  // even braking breaks a limit: softened from the start
  double start_excess_ = 0.0;      // the start point's own excess over the limits (finish())
  std::ostringstream notes_;
  PlanResult result_;
};

PlanResult SpeedPlanner::solve(const SpeedPlannerInput& input, const std::vector<TrajectoryPoint>* warm,
                               double elapsed_s) {
  if (std::string error = validate_input(input); !error.empty()) {
    PlanResult result;
    result.status = PlanStatus::InvalidInput;
    result.message = error;
    return result;
  }
  return Solve(*this, input, warm, elapsed_s).run();
}

}  // namespace inlane
