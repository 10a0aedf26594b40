#include "planner/solvers/stagewise/stagewise_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "planner/solvers/stagewise/stagewise_restoration.hpp"
#include "planner/solvers/stagewise/stagewise_work.hpp"

namespace inlane {
namespace {

constexpr double kArmijo = 1e-4;
constexpr double kMinStep = 1e-12;
constexpr double kPenaltyRho = 0.1;
constexpr double kEps = 2.2e-16;
constexpr size_t kFilterCapacity = 256;
// Shortened l1 steps in a row after which the filter line search takes over: on warm
// hard replans from an infeasible shifted plan (theta 0.1) the l1 merit function took
// steps of 1e-3 for 60 iterations (the closed loop's p99: Ipopt behind it), where the
// filter's watchdog and magic step converge.
constexpr int kL1Shortened = 5;

bool finite_side(double v) { return std::abs(v) < kNlpInfinity * 0.99999; }

}  // namespace

namespace {

// The pattern of a problem's Jacobian and Hessian in one vector, to tell whether
// another problem has the same (StagewiseSolver::reuse).
std::vector<int> pattern_key(const NlpProblem& problem) {
  std::vector<int> key{problem.num_variables(), problem.num_constraints()};
  for (const SparsityPattern* p : {&problem.jacobian_pattern(), &problem.hessian_pattern()}) {
    key.push_back(p->nonzeros());
    key.insert(key.end(), p->rows.begin(), p->rows.end());
    key.insert(key.end(), p->cols.begin(), p->cols.end());
  }
  return key;
}

// Which variables the bounds fix, which rows are equalities and which are in the
// system: what the ordering depends on besides the patterns.
std::vector<char> bound_structure(const std::vector<double>& xl, const std::vector<double>& xu,
                                  const std::vector<double>& gl, const std::vector<double>& gu) {
  std::vector<char> key;
  key.reserve(xl.size() + gl.size());
  for (size_t j = 0; j < xl.size(); ++j) key.push_back(xl[j] == xu[j]);
  for (size_t r = 0; r < gl.size(); ++r)
    key.push_back(gl[r] == gu[r] ? 1 : !finite_side(gl[r]) && !finite_side(gu[r]) ? 2 : 0);
  return key;
}

}  // namespace

void StagewiseWork::read_bounds() {
  xl.resize(n), xu.resize(n), gl.resize(m), gu.resize(m);
  nlp->variable_bounds(xl.data(), xu.data());
  nlp->constraint_bounds(gl.data(), gu.data());
  fixed.assign(n, 0), has_xl.assign(n, 0), has_xu.assign(n, 0);
  for (int j = 0; j < n; ++j) {
    fixed[j] = xl[j] == xu[j];
    has_xl[j] = !fixed[j] && finite_side(xl[j]);
    has_xu[j] = !fixed[j] && finite_side(xu[j]);
  }
  is_eq.assign(m, 0), ineq_of.assign(m, -1);
  n_rows = ni = 0;
  ineq_row.clear(), sl.clear(), su.clear(), has_sl.clear(), has_su.clear();
  for (int r = 0; r < m; ++r) {
    is_eq[r] = gl[r] == gu[r];
    if (!is_eq[r] && !finite_side(gl[r]) && !finite_side(gu[r])) continue;  // a free row is left out
    ++n_rows;
    if (is_eq[r]) continue;
    ineq_of[r] = ni++;
    ineq_row.push_back(r);
    sl.push_back(gl[r]), su.push_back(gu[r]);
    has_sl.push_back(finite_side(gl[r])), has_su.push_back(finite_side(gu[r]));
  }
}

StagewiseWork::StagewiseWork(const NlpProblem& problem, const std::vector<int>& variable_stage,
                            const StagewiseSettings& settings)
    : nlp(&problem), set(settings), n(problem.num_variables()), m(problem.num_constraints()),
      stage(variable_stage), kkt(1, 0) {
  read_bounds();
  pattern = pattern_key(problem);
  bounds_key = bound_structure(xl, xu, gl, gu);
  const SparsityPattern& jp = nlp->jacobian_pattern();
  row_begin.assign(m + 1, 0);
  for (int k = 0; k < jp.nonzeros(); ++k) ++row_begin[jp.rows[k] + 1];
  for (int r = 0; r < m; ++r) row_begin[r + 1] += row_begin[r];
  row_entry.assign(jp.nonzeros(), 0);
  std::vector<int> cursor(row_begin.begin(), row_begin.end() - 1);
  for (int k = 0; k < jp.nonzeros(); ++k) row_entry[cursor[jp.rows[k]]++] = k;
  std::vector<char> in_kkt(m, 0);
  for (int r = 0; r < m; ++r) in_kkt[r] = is_eq[r] || ineq_of[r] >= 0;
  order = order_kkt(*nlp, variable_stage, fixed, in_kkt, set.max_half_bandwidth);
  kkt = BandedLdlt(order.size, order.half_bandwidth, order.first_column);
  const SparsityPattern& hp = nlp->hessian_pattern();
  hes_slot.assign(hp.nonzeros(), -1), jac_slot.assign(jp.nonzeros(), -1);
  for (int k = 0; k < hp.nonzeros(); ++k)
    if (!fixed[hp.rows[k]] && !fixed[hp.cols[k]])
      hes_slot[k] = kkt.slot(order.variable_position[hp.rows[k]], order.variable_position[hp.cols[k]]);
  for (int k = 0; k < jp.nonzeros(); ++k)
    if (order.row_position[jp.rows[k]] >= 0 && !fixed[jp.cols[k]])
      jac_slot[k] = kkt.slot(order.row_position[jp.rows[k]], order.variable_position[jp.cols[k]]);
  it.resize(n, ni, m), d.resize(n, ni, m), d_saved.resize(n, ni, m);
  watchdog.start.resize(n, ni, m), watchdog.direction.resize(n, ni, m), best.resize(n, ni, m);
  c_resid.assign(m, 0.0);
  filter.reserve(kFilterCapacity);
  xt.assign(n, 0.0), st.assign(ni, 0.0), gt.assign(m, 0.0);
  grad.assign(n, 0.0), g.assign(m, 0.0), jac.assign(jp.nonzeros(), 0.0);
  hes.assign(nlp->hessian_pattern().nonzeros(), 0.0), grad_lagrangian.assign(n, 0.0);
  rhs.assign(order.size, 0.0), sol.assign(order.size, 0.0);
  for (auto* v : {&sigma_s, &r_s}) v->assign(ni, 0.0);
}

StagewiseWork::~StagewiseWork() = default;

StagewiseSolver::StagewiseSolver(const NlpProblem& problem, const std::vector<int>& variable_stage,
                                 StagewiseSettings settings)
    : w_(std::make_unique<StagewiseWork>(problem, variable_stage, settings)) {}

StagewiseSolver::~StagewiseSolver() = default;

const KktOrdering& StagewiseSolver::ordering() const { return w_->order; }

bool StagewiseSolver::reuse(const NlpProblem& problem, const StagewiseSettings& settings) {
  StagewiseWork& w = *w_;
  if (problem.num_variables() != w.n || problem.num_constraints() != w.m) return false;
  // (always compared: a new problem may sit where the last one was)
  if (pattern_key(problem) != w.pattern) return false;
  std::vector<double> xl(w.n), xu(w.n), gl(w.m), gu(w.m);
  problem.variable_bounds(xl.data(), xu.data());
  problem.constraint_bounds(gl.data(), gu.data());
  if (bound_structure(xl, xu, gl, gu) != w.bounds_key) return false;
  w.nlp = &problem;
  w.set = settings;
  w.read_bounds();
  return true;
}

size_t StagewiseSolver::workspace_bytes() const {
  const StagewiseWork& w = *w_;
  const size_t doubles = w.xl.capacity() * 2 + w.gl.capacity() * 2 + w.sl.capacity() * 2 +
                         (w.it.x.capacity() * 3 + w.it.s.capacity() * 3 + w.it.y.capacity()) * 2 +
                         w.xt.capacity() + w.st.capacity() + w.gt.capacity() + w.grad.capacity() * 2 +
                         w.g.capacity() + w.jac.capacity() + w.hes.capacity() + w.rhs.capacity() * 3 +
                         w.sigma_s.capacity() * 2 +
                         static_cast<size_t>(w.order.size) * (w.order.half_bandwidth + 1) * 2;
  return doubles * sizeof(double);
}

namespace {

// Largest residual of a row: |c(x)| of an equality, |g(x) - s| of an inequality.
double max_residual(const StagewiseWork& w) {
  double worst = 0.0;
  for (int i = 0; i < w.ni; ++i) worst = std::max(worst, std::abs(w.g[w.ineq_row[i]] - w.it.s[i]));
  for (int r = 0; r < w.m; ++r)
    if (w.is_eq[r]) worst = std::max(worst, std::abs(w.g[r] - w.gl[r]));
  return worst;
}

// The trial point x + alpha d (and its constraints); its merit.
double trial(StagewiseWork& w, double alpha) {
  for (int j = 0; j < w.n; ++j) w.xt[j] = w.it.x[j] + alpha * w.d.x[j];
  for (int i = 0; i < w.ni; ++i) w.st[i] = w.it.s[i] + alpha * w.d.s[i];
  w.nlp->constraints(w.xt.data(), w.gt.data());
  return w.merit(w.xt.data(), w.st.data(), w.gt.data());
}

bool armijo(double trial_merit, double merit0, double alpha, double dmerit) {
  return std::isfinite(trial_merit) &&
         trial_merit <= merit0 + kArmijo * alpha * std::min(dmerit, 0.0) + 10.0 * kEps * std::abs(merit0);
}

// Second-order correction (Ipopt's): the full step was rejected with the constraints
// worse; the same factor with the residuals alpha c(x) + c(x + alpha d) gives a step
// that bends along the nonlinear rows. Keeps it (returns its step length) when its
// trial point passes the Armijo test, else restores d and returns 0.
double second_order_correction(StagewiseWork& w, double alpha, double merit0, double dmerit, double tau) {
  w.d_saved = w.d;
  for (int r = 0; r < w.m; ++r) w.c_resid[r] = alpha * w.c_resid[r] + (w.is_eq[r] ? w.gt[r] - w.gl[r] : 0.0);
  for (int i = 0; i < w.ni; ++i) w.c_resid[w.ineq_row[i]] += w.gt[w.ineq_row[i]] - w.st[i];
  w.direction();
  const double alpha_soc = w.max_step_primal(tau);
  if (armijo(trial(w, alpha_soc), merit0, alpha_soc, dmerit)) return alpha_soc;
  w.d = w.d_saved;
  return 0.0;
}

// Armijo backtracking on the l1 merit function from alpha_max; returns the accepted
// step, or 0 when none is found. The penalty nu grows first so that d is a descent
// direction (Nocedal & Wright, eq. 18.36, without the curvature term).
double line_search(StagewiseWork& w, double alpha_max, double tau) {
  const double theta = w.infeasibility(w.g.data(), w.it.s.data());
  const double slope = w.merit_slope();
  if (theta > 0.0) {
    const double nu_needed = slope / ((1.0 - kPenaltyRho) * theta);
    if (w.nu < nu_needed) w.nu = nu_needed + 1.0;
  }
  const double dmerit = slope - w.nu * theta;
  const double m0 = w.barrier_at_iterate() + w.nu * theta;
  double step_size = 0.0;
  for (int j = 0; j < w.n; ++j) step_size = std::max(step_size, std::abs(w.d.x[j]) / (1.0 + std::abs(w.it.x[j])));
  if (step_size < 10.0 * kEps) return alpha_max;  // nothing left to decide
  for (double alpha = alpha_max; alpha >= kMinStep; alpha *= 0.5) {
    if (armijo(trial(w, alpha), m0, alpha, dmerit)) return alpha;
    if (alpha == alpha_max && w.infeasibility(w.gt.data(), w.st.data()) >= theta) {
      const double alpha_soc = second_order_correction(w, alpha, m0, dmerit, tau);
      if (alpha_soc > 0.0) return alpha_soc;
    }
  }
  return 0.0;
}

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

bool finite_point(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

namespace {

// An iterate within the acceptable tolerance and feasible is kept when it is the best so far.
void remember_acceptable(StagewiseWork& w, double error, bool feasible, int iter) {
  if (!feasible || error > w.set.acceptable_tolerance || error >= w.best_error) return;
  w.best = w.it;
  w.best_error = error;
  w.best_iteration = iter;
}

// With the barrier at its floor, an acceptable point not bettered for this many
// iterations ends the solve (as Ipopt's acceptable_iter, without "in a row").
constexpr int kStallIterations = 10;

// Why the iteration ends at this point, or nullptr to go on (Ipopt's tests and names);
// success tells whether the point counts as a solution.
const char* stop_reason(const StagewiseWork& w, double error, bool feasible, int iter, int& acceptable,
                        std::chrono::steady_clock::time_point t0, bool& success) {
  success = false;
  if (error <= w.set.tolerance && feasible) {
    success = true;
    return "Solve_Succeeded";
  }
  acceptable = error <= w.set.acceptable_tolerance && feasible ? acceptable + 1 : 0;
  if (w.set.acceptable_iterations > 0 && acceptable >= w.set.acceptable_iterations) {
    success = true;
    return "Solved_To_Acceptable_Level";
  }
  if (w.monotone && w.mu <= w.set.tolerance / 10.0 && w.best_error < kNlpInfinity &&
      iter - w.best_iteration >= kStallIterations)
    return "Stalled";
  if (iter >= w.set.max_iterations) return "Maximum_Iterations_Exceeded";
  if (w.set.max_wall_ms > 0.0 && elapsed_ms(t0) > w.set.max_wall_ms) return "Maximum_WallTime_Exceeded";
  return nullptr;
}

// A solve ending without convergence returns the best acceptable iterate when it has
// one (Ipopt returns its current point as acceptable when its line search or
// restoration fails there). Softened problems need this: their active soft rows pair a
// row slack and an L1 slack at gaps of 1e-12..1e-13 near the end, below the rounding
// of the rows' values (1e-14), and the dual residuals then jump between 1e-9 and 1.
void fall_back_to_best(StagewiseWork& w, SolveResult& result) {
  if (result.success || w.best_error >= kNlpInfinity) return;
  if (result.status == "Maximum_WallTime_Exceeded") return;  // the planner's budget rules decide
  w.it = w.best;
  result.success = true;
  result.status = "Solved_To_Acceptable_Level";
}

// A warm start not converged after this many iterations starts again from its x with
// the cold barrier, push and multipliers. Closed-loop warm starts whose start state's
// acceleration is far from the shifted plan's (the first jerk row violated by 16) crept
// with the warm barrier (1e-5) and ran out of the planner's 60 iterations (braunschweig
// sport: 19 handovers to Ipopt); warm replans converge in 3-11 iterations.
constexpr int kWarmRestartIteration = 20;

void report_iteration(StagewiseWork& w, int iter, double error, double alpha, double tau) {
  StagewiseIteration log{iter, w.mu, error, alpha, w.max_step_primal(tau), w.delta_w_last, w.nu, w.f, 0.0};
  log.infeasibility = w.infeasibility(w.g.data(), w.it.s.data());
  w.set.on_iteration(log);
}

// The iterate in the caller's units (multipliers of the unscaled objective).
void fill_result(const StagewiseWork& w, SolveResult& result) {
  result.x = w.it.x;
  result.lambda = w.it.y;
  result.z_lower = w.it.zl;
  result.z_upper = w.it.zu;
  for (auto* v : {&result.lambda, &result.z_lower, &result.z_upper})
    for (double& value : *v) value /= w.obj_scale;
  result.objective = w.nlp->objective(w.it.x.data());
  result.max_violation = max_violation(*w.nlp, result.x);
}

}  // namespace

SolveResult StagewiseSolver::solve(const SolveResult* warm_start) { return solve_work(*w_, warm_start); }

SolveResult solve_work(StagewiseWork& w, const SolveResult* warm_start) {
  const auto t0 = std::chrono::steady_clock::now();
  SolveResult result;
  result.solver = SolverKind::Stagewise;
  w.initialise(warm_start);
  w.factorizations = 0;
  w.best_error = kNlpInfinity;
  w.best_iteration = 0;
  int iter = 0, acceptable = 0;
  bool warm_restarted = false;
  for (;; ++iter) {
    w.evaluate();
    if (!std::isfinite(w.f) || !finite_point(w.g) || !finite_point(w.grad)) {
      result.status = "Invalid_Number_Detected";
      break;
    }
    const double error = w.kkt_error(0.0);
    const bool feasible = max_residual(w) <= w.set.constraint_violation_tolerance;
    if (w.finished_early && iter > 0 && w.finished_early(w)) {  // a restoration phase's exit
      result.success = true;
      result.status = "Restoration_Succeeded";
      break;
    }
    remember_acceptable(w, error, feasible, iter);
    if (const char* reason = stop_reason(w, error, feasible, iter, acceptable, t0, result.success)) {
      result.status = reason;
      break;
    }
    if (warm_start && iter >= kWarmRestartIteration && !warm_restarted) {
      warm_restarted = true;  // from the warm x again, with the cold barrier
      w.initialise(warm_start, true);
      continue;
    }
    w.update_mu();
    if (!w.factor_with_inertia_correction()) {
      result.status = "Regularization_Failed";
      break;
    }
    w.constraint_residuals();
    w.direction();
    const double tau = std::max(0.99, 1.0 - w.mu);
    const double alpha_max = w.max_step_primal(tau);
    const double alpha = w.filter_mode ? w.filter_line_search(alpha_max, tau) : line_search(w, alpha_max, tau);
    if (!w.filter_mode) w.l1_shortened = alpha > 0.0 && alpha < alpha_max ? w.l1_shortened + 1 : 0;
    if (!w.filter_mode && (alpha == 0.0 || w.l1_shortened >= kL1Shortened)) {
      w.filter_mode = true;  // the l1 merit function stalls: the filter and its watchdog from here
      if (alpha == 0.0) continue;
    }
    if (alpha == 0.0 && !w.monotone) {  // adaptive barrier lost: go on monotone from here
      w.monotone = true;
      continue;
    }
    if (alpha == 0.0 && w.filter_mode && w.set.restoration) {
      // Ipopt's restoration phase (stagewise_restoration.cpp): least infeasibility from
      // here, back to this problem at a point its filter accepts.
      if (restore(w, iter, t0)) continue;
      result.status = "Restoration_Failed";
      break;
    }
    if (alpha == 0.0) {
      result.status = "Line_Search_Failed";
      break;
    }
    if (w.set.on_iteration) report_iteration(w, iter, error, alpha, tau);
    w.take_step(alpha, w.max_step_dual(tau));
  }
  result.iterations = iter;
  fall_back_to_best(w, result);
  fill_result(w, result);
  result.solve_ms = elapsed_ms(t0);
  return result;
}

}  // namespace inlane
