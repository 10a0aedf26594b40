#include "planner/speed/speed_planner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>


namespace inlane {
namespace {

constexpr int kMaxPoints = 20001;
// The shortest grid step validate_input takes (planning grids are 0.01-1 s).
constexpr double kMinDt = 1e-3;

bool finite(double x) { return std::isfinite(x); }

// Multipliers of an earlier solve moved `shift` grid points earlier, onto a problem with
// the same constraint sets but possibly another number of intervals (the stop task's
// horizon shrinks every step): each per-interval block moves by its rows per interval,
// a longer block repeats its last interval's rows, a block of fixed size is copied.
// Returns false when the blocks do not correspond.
struct BlockShape {
  std::vector<int> begin, rows;
};

bool shift_blocks(const std::vector<double>& values, const BlockShape& from, int from_intervals,
                  const BlockShape& to, int to_intervals, int shift, std::vector<double>& out) {
  if (from.rows.size() != to.rows.size()) return false;
  int total = 0;
  for (int rows : to.rows) total += rows;
  out.assign(total, 0.0);
  for (size_t b = 0; b < to.rows.size(); ++b) {
    const int old_rows = from.rows[b], new_rows = to.rows[b];
    if (old_rows == 0 && new_rows == 0) continue;
    const bool per_interval = old_rows % from_intervals == 0 && new_rows % to_intervals == 0 &&
                              old_rows / from_intervals == new_rows / to_intervals && old_rows >= from_intervals;
    if (!per_interval && old_rows != new_rows) return false;
    const int per = per_interval ? old_rows / from_intervals : old_rows;
    const int step = per_interval ? shift * per : 0;
    for (int r = 0; r < new_rows; ++r) {
      const int source = std::min(r + step, old_rows - per + r % per);
      out[to.begin[b] + r] = values[from.begin[b] + source];
    }
  }
  return true;
}

BlockShape constraint_blocks(const SpeedProblem& problem) {
  BlockShape shape;
  for (size_t k = 0; k < problem.constraint_sets().size(); ++k) {
    shape.begin.push_back(problem.set_row_offsets()[k]);
    shape.rows.push_back(problem.constraint_sets()[k]->rows());
  }
  return shape;
}

BlockShape state_blocks(int n) { return {{0, n, 2 * n}, {n, n, n}}; }

// Lower bound on the time to reach stop_s and rest there (jerk ignored), on an s grid:
// under the speed and centripetal limits, braking at a_min into the line (backward
// pass) and accelerating at a_max from the start (forward pass).
double fastest_arrival_s(const SpeedPlannerInput& in, const CurvatureFunction& curvature) {
  constexpr double kDs = 0.5;
  const double distance = in.stop_s - in.start.s;
  if (distance <= 0.0) return 0.0;
  // Out of reach within the horizon even at v_max: distance / v_max is a valid lower bound,
  // and the s grid below would otherwise grow with a stop line far down the road.
  if (distance > in.limits.v_max_mps * in.horizon_s) return distance / in.limits.v_max_mps;
  const int steps = static_cast<int>(std::ceil(distance / kDs));
  const double ds = distance / steps;
  std::vector<double> v(steps + 1);
  for (int k = 0; k <= steps; ++k) {
    const double kappa = std::abs(curvature(in.start.s + k * ds).kappa);
    v[k] = kappa > 0.0 ? std::min(in.limits.v_max_mps, std::sqrt(in.limits.ac_max_mps2 / kappa)) : in.limits.v_max_mps;
  }
  v[steps] = 0.0;
  for (int k = steps - 1; k >= 0; --k) v[k] = std::min(v[k], std::sqrt(v[k + 1] * v[k + 1] - 2.0 * in.limits.a_min_mps2 * ds));
  v[0] = std::min(v[0], in.start.v);
  double t = 0.0;
  for (int k = 1; k <= steps; ++k) {
    v[k] = std::min(v[k], std::sqrt(v[k - 1] * v[k - 1] + 2.0 * in.limits.a_max_mps2 * ds));
    const double v_mean = 0.5 * (v[k - 1] + v[k]);
    if (v_mean <= 0.0) return kNlpInfinity;
    t += ds / v_mean;
  }
  return t;
}

}  // namespace

const char* to_string(SpeedTask task) {
  switch (task) {
    case SpeedTask::Cruise: return "cruise";
    case SpeedTask::Stop: return "stop";
  }
  return "unknown";
}

int SpeedPlannerInput::num_points() const {
  if (!(dt_s > 0.0) || !finite(horizon_s) || !finite(dt_s)) return 0;
  const double count = std::round(horizon_s / dt_s) + 1.0;  // +-inf for a denormal dt: no int cast then
  if (!(count >= 0.0)) return 0;
  return count > kMaxPoints ? kMaxPoints + 1 : static_cast<int>(count);
}

StagewiseSettings SpeedPlannerSettings::default_stagewise() {
  StagewiseSettings s;
  s.max_iterations = 150;
  s.tolerance = 1e-6;  // as Ipopt's cold settings
  s.acceptable_tolerance = 1e-4;
  return s;
}

StagewiseSettings SpeedPlannerSettings::default_stagewise_warm() {
  StagewiseSettings s = default_stagewise();
  // From the shifted previous plan and its multipliers: a small barrier, a small push.
  s.mu_init = 1e-6;  // closed-loop U-turn, 81 points: 3.0 iterations per replan (1e-4: 3.9)
  s.bound_push = 1e-6;
  s.tolerance = 1e-4;  // as Ipopt's warm settings (feasibility is checked by the planner)
  return s;
}

IpoptSettings SpeedPlannerSettings::default_ipopt() {
  IpoptSettings s;
  s.max_iterations = 150;
  s.tolerance = 1e-6;
  s.acceptable_tolerance = 1e-4;
  s.max_cpu_s = 1.0;
  // Adaptive barrier with the LOQO oracle: on the sport preset, whose optimum rides the
  // acceleration, jerk and centripetal bounds, it needs about as many iterations as the
  // default quality-function oracle at half the linear solves each (cold 81 points:
  // 43 -> 25 ms; 151 points: 117 -> 73 ms).
  s.string_options = {{"mu_strategy", "adaptive"}, {"mu_oracle", "loqo"}};
  s.numeric_options = {{"constr_viol_tol", 1e-6}};
  // MUMPS: AMD ordering suits the banded KKT system, and a smaller workspace margin
  // (default 1000 %) saves the page faults of a large allocation on every solve.
  // No iterative refinement unless the residual asks for it: saves a back-solve per
  // linear system (the KKT systems here are well conditioned).
  s.integer_options = {{"mumps_pivot_order", 0}, {"mumps_mem_percent", 50}, {"min_refinement_steps", 0}};
  return s;
}

IpoptSettings SpeedPlannerSettings::default_ipopt_warm() {
  IpoptSettings s = default_ipopt();
  // Warm: the monotone barrier from a small mu. The adaptive strategy's quality-function
  // oracle spends several extra linear solves per iteration (about three quarters of the
  // time of a warm replan) and saves no iterations from a start this close.
  s.string_options = {{"mu_strategy", "monotone"}, {"warm_start_init_point", "yes"}};
  s.numeric_options.push_back({"warm_start_bound_push", 1e-6});
  s.numeric_options.push_back({"warm_start_mult_bound_push", 1e-6});
  s.numeric_options.push_back({"mu_init", 1e-5});
  // A plan replaced 0.1 s later needs no 1e-6 optimality; feasibility keeps its 1e-6
  // (constr_viol_tol). Saves 1-3 iterations per replan.
  s.tolerance = 1e-4;
  return s;
}

SlsqpSettings SpeedPlannerSettings::default_slsqp() {
  SlsqpSettings s;
  s.max_evaluations = 400;
  s.relative_f_tolerance = 1e-10;
  s.relative_x_tolerance = 1e-8;
  s.max_cpu_s = 5.0;
  s.feasibility_tolerance = 1e-5;
  return s;
}

SpeedPlanner::SpeedPlanner(CurvatureFunction curvature, double road_length_m, SpeedPlannerSettings settings,
                           std::vector<SpeedLimitZone> zones)
    : curvature_(std::move(curvature)), road_length_m_(road_length_m), settings_(std::move(settings)),
      zones_(std::move(zones)) {}

SpeedPlanner::SpeedPlanner(const GuideLine& line, SpeedPlannerSettings settings, std::vector<SpeedLimitZone> zones)
    : SpeedPlanner(curvature_of(line), line.length(), std::move(settings), std::move(zones)) {}

std::string SpeedPlanner::validate_input(const SpeedPlannerInput& in) const {
  std::ostringstream out;
  const int n = in.num_points();
  const auto huge = [](double x) { return !(std::abs(x) <= kMaxLimitMagnitude); };  // NaN too
  if (huge(in.start.s) || huge(in.start.v) || huge(in.start.a))
    out << "start: s, v and a must be finite and at most " << kMaxLimitMagnitude << " in magnitude";
  else if (in.task == SpeedTask::Stop && huge(in.stop_s))
    out << "stop_s must be at most " << kMaxLimitMagnitude << " in magnitude, got " << in.stop_s;
  else if (!finite(in.v_ref_mps) || huge(in.v_ref_mps)) out << "v_ref_mps must be finite and at most " << kMaxLimitMagnitude;
  else if (in.start.v < 0.0) out << "start.v must be >= 0, got " << in.start.v;
  // A grid step of a denormal (1e-310, fuzz_phase_two) squares to 0 and inverts to inf:
  // NaN in the Jacobian, and MUMPS (Ipopt's linear solver) then reads out of bounds.
  else if (!finite(in.dt_s) || !(in.dt_s >= kMinDt)) out << "dt_s must be finite and >= " << kMinDt << " s, got " << in.dt_s;
  else if (!finite(in.horizon_s) || in.horizon_s < in.dt_s) out << "horizon_s must be finite and >= dt_s, got " << in.horizon_s;
  else if (n > kMaxPoints) out << "horizon_s / dt_s gives more than " << kMaxPoints << " grid points";
  else if (!finite(in.v_ref_mps) || in.v_ref_mps < 0.0) out << "v_ref_mps must be finite and >= 0, got " << in.v_ref_mps;
  else if (const std::string e = validate_limits(in.limits); !e.empty()) out << e;
  else if (in.start.a < in.limits.a_min_mps2 || in.start.a > in.limits.a_max_mps2)
    out << "start.a must be within [limits.a_min_mps2, limits.a_max_mps2], got " << in.start.a;
  else if (const std::string e = validate_weights(in.weights); !e.empty()) out << e;
  else if (in.task == SpeedTask::Stop && (!finite(in.stop_s) || in.stop_s < in.start.s))
    out << "stop_s must be finite and >= start.s for the stop task, got " << in.stop_s;
  else if (!in.s_min.empty() && static_cast<int>(in.s_min.size()) != n)
    out << "s_min needs one entry per grid point (" << n << "), got " << in.s_min.size();
  else if (!in.s_max.empty() && static_cast<int>(in.s_max.size()) != n)
    out << "s_max needs one entry per grid point (" << n << "), got " << in.s_max.size();
  else {
    for (int i = 0; i < n && out.tellp() == 0; ++i) {
      const double lo = in.s_min.empty() ? -kNlpInfinity : in.s_min[i];
      const double hi = in.s_max.empty() ? kNlpInfinity : in.s_max[i];
      if (std::isnan(lo) || std::isnan(hi)) out << "s_min/s_max[" << i << "] is NaN";
      else if (lo > hi) out << "s_min[" << i << "] = " << lo << " exceeds s_max[" << i << "] = " << hi;
    }
    if (out.tellp() == 0 && !curvature_) out << "planner has no curvature function";
    if (out.tellp() == 0 && (!finite(road_length_m_) || road_length_m_ <= 0.0))
      out << "planner road length must be > 0, got " << road_length_m_;
    if (out.tellp() == 0) out << validate_zones(zones_);
  }
  return out.str();
}

void SpeedPlanner::ensure_envelopes(const SpeedLimits& limits, double dt_s) {
  const auto same = [](const SpeedLimits& a, const SpeedLimits& b) {
    return a.v_max_mps == b.v_max_mps && a.ac_max_mps2 == b.ac_max_mps2 && a.a_min_mps2 == b.a_min_mps2 &&
           a.a_max_mps2 == b.a_max_mps2;
  };
  if (envelope_limits_ && same(*envelope_limits_, limits) && envelope_dt_s_ == dt_s) return;
  SpeedEnvelopeOptions options = settings_.envelope;
  options.decel_mps2 = std::min(options.decel_mps2, -limits.a_min_mps2);
  envelope_ = SpeedEnvelope(curvature_, road_length_m_, limits, zones_, options);
  if (!zones_.empty()) {
    // The per-point limit rows brake into a zone at the full braking limit: they exclude
    // only speeds that could not be shed in time anyway (the end envelope stays prudent).
    SpeedEnvelopeOptions zone_options = options;
    zone_options.include_curvature = false;
    zone_options.decel_mps2 = -limits.a_min_mps2;
    zone_options.zone_extension_m = limits.v_max_mps * dt_s + 0.5 * limits.a_max_mps2 * dt_s * dt_s;
    limit_envelope_ = SpeedEnvelope(curvature_, road_length_m_, limits, zones_, zone_options);
  }
  envelope_limits_ = limits;
  envelope_dt_s_ = dt_s;
}

const SpeedEnvelope& SpeedPlanner::envelope(const SpeedLimits& limits, double dt_s) {
  ensure_envelopes(limits, dt_s);
  return envelope_;
}

SpeedProblemDefinition SpeedPlanner::make_definition(const SpeedPlannerInput& in) {
  ensure_envelopes(in.limits, in.dt_s);
  SpeedProblemDefinition def;
  def.num_points = in.num_points();
  def.dt_s = in.dt_s;
  def.start = in.start;
  def.v_ref_mps = in.v_ref_mps;
  def.limits = in.limits;
  def.weights = in.weights;
  def.curvature = curvature_;
  def.end_envelope = &envelope_;
  def.limit_envelope = zones_.empty() ? nullptr : &limit_envelope_;
  def.ac_margin_mps2 = settings_.ac_margin_mps2;
  const double dt2_8 = in.dt_s * in.dt_s / 8.0;
  def.v_margin_mps = std::max(-in.limits.jerk_min_mps3, in.limits.jerk_max_mps3) * dt2_8;
  def.s_margin_m = std::max(-in.limits.a_min_mps2, in.limits.a_max_mps2) * dt2_8;
  def.slack_weight = settings_.slack_weight;
  def.s_min = in.s_min;
  def.s_max = in.s_max;
  def.terminal.w_s = in.weights.end_s;
  def.terminal.w_v = in.weights.end_v;
  def.terminal.w_a = in.weights.end_a;
  if (in.task == SpeedTask::Cruise) {
    def.terminal.w_s = 0.0;  // no place to reach when cruising
    def.terminal.v = in.v_ref_mps;
  } else {
    def.terminal.s = in.stop_s;
    if (def.s_max.empty()) def.s_max.assign(def.num_points, kNlpInfinity);
    for (double& hi : def.s_max) hi = std::min(hi, in.stop_s);
    // At rest at the end (hard) only when the line is within reach: the fastest arrival
    // (jerk ignored) fits in the horizon. Otherwise the end of the horizon must still be
    // able to stop before the line.
    def.rest_at_end = fastest_arrival_s(in, curvature_) <= in.horizon_s;
    if (!def.rest_at_end) {
      def.stop_line_s = in.stop_s;
      def.stop_decel_mps2 = std::min(settings_.envelope.decel_mps2, -in.limits.a_min_mps2);
    }
  }
  return def;
}

std::optional<SolveResult> SpeedPlanner::shifted_multipliers(const SpeedProblem& problem, int shift) const {
  const SpeedProblemDefinition& def = problem.definition();
  // Slack variables have no per-interval layout: a softened problem reuses multipliers
  // only at the same size.
  const bool same_size = static_cast<int>(last_ipopt_ ? last_ipopt_->x.size() : 0) == problem.num_variables();
  if (!last_ipopt_ || last_soft_ != def.soft || (def.soft && !same_size)) return std::nullopt;
  const int n = def.num_points, old_n = last_ipopt_n_;
  SolveResult ws;
  ws.x.assign(problem.num_variables(), 0.0);
  problem.initial_point(ws.x.data());
  const bool mapped =
      shift_blocks(last_ipopt_->lambda, {last_ipopt_block_begin_, last_ipopt_block_rows_}, old_n - 1,
                   constraint_blocks(problem), n - 1, shift, ws.lambda) &&
      shift_blocks(last_ipopt_->z_lower, state_blocks(old_n), old_n, state_blocks(n), n, shift, ws.z_lower) &&
      shift_blocks(last_ipopt_->z_upper, state_blocks(old_n), old_n, state_blocks(n), n, shift, ws.z_upper);
  if (!mapped) return std::nullopt;
  if (def.soft) {  // same size: the slacks' bound multipliers as they were
    ws.z_lower.resize(problem.num_variables());
    ws.z_upper.resize(problem.num_variables());
    for (int k = problem.slack_begin(); k < problem.num_variables(); ++k) {
      ws.z_lower[k] = last_ipopt_->z_lower[k];
      ws.z_upper[k] = last_ipopt_->z_upper[k];
    }
  }
  return ws;
}

PlanResult SpeedPlanner::plan(const SpeedPlannerInput& input) { return solve(input, nullptr, 0.0); }

PlanResult SpeedPlanner::replan(const SpeedPlannerInput& input, double elapsed_s) {
  if (last_trajectory_.empty() || !(elapsed_s >= 0.0) || !finite(elapsed_s)) return solve(input, nullptr, 0.0);
  const std::vector<TrajectoryPoint> previous = last_trajectory_;
  return solve(input, &previous, elapsed_s);
}

void SpeedPlanner::remember_ipopt(const SpeedProblem& problem, const SolveResult& solved) {
  // Without multipliers of this problem's sizes (a solve that stopped before Ipopt's
  // finalize_solution reports the start point alone) there is nothing to shift: the
  // next replan starts from the states only (INLANE_FAULT=ipopt_budget found the
  // shift reading past an empty lambda).
  if (static_cast<int>(solved.lambda.size()) != problem.num_constraints() ||
      static_cast<int>(solved.z_lower.size()) != problem.num_variables() ||
      static_cast<int>(solved.z_upper.size()) != problem.num_variables()) {
    last_ipopt_.reset();
    return;
  }
  last_ipopt_ = solved;
  last_ipopt_n_ = problem.definition().num_points;
  const BlockShape blocks = constraint_blocks(problem);
  last_ipopt_block_begin_ = blocks.begin;
  last_ipopt_block_rows_ = blocks.rows;
  last_soft_ = problem.definition().soft;
}

SpeedPlanner::WarmMemory SpeedPlanner::warm_memory() const {
  return {last_trajectory_,        last_ipopt_, last_ipopt_n_, last_ipopt_block_begin_,
          last_ipopt_block_rows_, last_soft_,   last_definition_};
}

void SpeedPlanner::restore_warm_memory(WarmMemory memory) {
  last_trajectory_ = std::move(memory.trajectory);
  last_ipopt_ = std::move(memory.multipliers);
  last_ipopt_n_ = memory.multipliers_n;
  last_ipopt_block_begin_ = std::move(memory.block_begin);
  last_ipopt_block_rows_ = std::move(memory.block_rows);
  last_soft_ = memory.soft;
  last_definition_ = std::move(memory.definition);
}

}  // namespace inlane
