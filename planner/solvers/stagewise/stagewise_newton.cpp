// The Newton step of the stagewise interior-point solver: assembly of the reduced,
// stage-ordered KKT matrix, its factorisation with inertia correction, and the step.
#include <algorithm>
#include <cmath>

#include "planner/solvers/stagewise/stagewise_work.hpp"

namespace inlane {
namespace {

// Ipopt's inertia-correction constants (Wachter & Biegler 2006, Alg. IC).
constexpr double kDeltaWFirst = 1e-4, kDeltaWMin = 1e-20, kDeltaWMax = 1e40;
constexpr double kDeltaWDecrease = 1.0 / 3.0, kDeltaWGrow = 8.0, kDeltaWGrowFirst = 100.0;
constexpr double kDeltaC = 1e-8;
// Every equality row is factored with at least this on its -D diagonal, so that the
// system is quasi-definite in any order (an equality row pinned by earlier ones meets a
// zero pivot otherwise, e.g. the first continuity rows with the start state fixed); see
// solve_step().
constexpr double kDeltaCFactor = 1e-9;
// Two equations give a row slack's step, equal in exact arithmetic: the row's
// linearisation (ds = J dx + (g - s) - dc dy) and the slack's stationarity (ds = (dy -
// r_s) / Ss). Near its bound (Ss large) the row's form carries the rounding of J dx
// (~1e-16 |J| |dx|) into the bound multiplier's step amplified by Ss (up to 1e15 at
// mu 1e-10): the dual residual then stalls at 1e-5..1e-2 and the solve never ends
// (softened problems, whose active soft rows sit at gaps of 1e-12). The slack's form
// keeps -y - vl + vu exact after a full step; far from the bound (Ss small) it would
// amplify dy's rounding instead, so the row's form is kept there.
constexpr double kSlackFromDual = 1.0;

}  // namespace

void StagewiseWork::evaluate() {
  f = obj_scale * nlp->objective(it.x.data());
  nlp->objective_gradient(it.x.data(), grad.data());
  for (double& gj : grad) gj *= obj_scale;
  nlp->constraints(it.x.data(), g.data());
  nlp->jacobian_values(it.x.data(), jac.data());
  nlp->hessian_values(it.x.data(), obj_scale, it.y.data(), hes.data());
}

// The barrier terms Sx on the primal diagonal; every row with its Jacobian and
// -D on the diagonal: D = dc for an equality, 1 / Ss + dc for an inequality (its slack
// eliminated), so that the matrix is quasi-definite once H + Sx + dw I is.
static void assemble(StagewiseWork& w, double delta_w) {
  BandedLdlt& K = w.kkt;
  const std::vector<int>& vp = w.order.variable_position;
  K.set_zero();
  for (size_t k = 0; k < w.hes_slot.size(); ++k)
    if (w.hes_slot[k] >= 0) K.add_at_slot(w.hes_slot[k], w.hes[k]);
  for (int j = 0; j < w.n; ++j) {
    if (w.fixed[j]) {
      K.add(vp[j], vp[j], 1.0);
      continue;
    }
    double sx = delta_w;
    if (w.has_xl[j]) sx += w.it.zl[j] / (w.it.x[j] - w.xl[j]);
    if (w.has_xu[j]) sx += w.it.zu[j] / (w.xu[j] - w.it.x[j]);
    K.add(vp[j], vp[j], sx);
  }
  for (size_t k = 0; k < w.jac_slot.size(); ++k)
    if (w.jac_slot[k] >= 0) K.add_at_slot(w.jac_slot[k], w.jac[k]);
  for (int r = 0; r < w.m; ++r) {
    const int rp = w.order.row_position[r];
    if (rp < 0) continue;
    const int i = w.ineq_of[r];
    K.add(rp, rp, -(i < 0 ? w.delta_c + kDeltaCFactor : 1.0 / w.sigma_s[i] + w.delta_c));
  }
}

// Sigma_s + dw: the primal regularisation dw is on the slacks too, as Ipopt's delta_s =
// delta_x (Wachter & Biegler 2006, eq. 13); without it, a regularised step moves the
// slacks freely (1 km of OSM lanes: the iterates left Ipopt's at the 2nd step, not the 5th).
static void slack_weights(StagewiseWork& w, double delta_w) {
  for (int i = 0; i < w.ni; ++i) {
    double ss = delta_w;
    if (w.has_sl[i]) ss += w.it.vl[i] / (w.it.s[i] - w.sl[i]);
    if (w.has_su[i]) ss += w.it.vu[i] / (w.su[i] - w.it.s[i]);
    w.sigma_s[i] = ss;
  }
}

bool StagewiseWork::factor_with_inertia_correction() {
  delta_c = 0.0;
  slack_weights(*this, 0.0);
  assemble(*this, 0.0);
  Inertia in = kkt.factor();
  ++factorizations;
  if (in.zero == 0 && in.negative == n_rows) return true;
  if (in.zero > 0) {
    delta_c = kDeltaC * std::pow(mu, 0.25);
    slack_weights(*this, 0.0);
    assemble(*this, 0.0);
    in = kkt.factor();
    ++factorizations;
    if (in.zero == 0 && in.negative == n_rows) return true;
  }
  double delta_w = delta_w_last == 0.0 ? kDeltaWFirst : std::max(kDeltaWMin, kDeltaWDecrease * delta_w_last);
  for (;;) {
    slack_weights(*this, delta_w);
    assemble(*this, delta_w);
    in = kkt.factor();
    ++factorizations;
    if (in.zero == 0 && in.negative == n_rows) break;
    delta_w *= delta_w_last == 0.0 ? kDeltaWGrowFirst : kDeltaWGrow;
    if (delta_w > kDeltaWMax) return false;
  }
  delta_w_last = delta_w;
  return true;
}

// Ipopt's starting multipliers: y minimising |grad f - zl + zu + J^T y|^2 + |vu - vl - y_d|^2,
// from the quasi-definite system [I, J^T; J, -E] [w; y] = [-(grad f - zl + zu); vl - vu]
// (E: 1 on inequality rows, a regularisation on equalities). Kept when no entry exceeds
// kMaxInitialMultiplier (Ipopt's constr_mult_init_max), else y = 0.
constexpr double kMaxInitialMultiplier = 1e3;

void StagewiseWork::least_squares_multipliers() {
  const std::vector<int>& vp = order.variable_position;
  const SparsityPattern& jp = nlp->jacobian_pattern();
  kkt.set_zero();
  std::fill(rhs.begin(), rhs.end(), 0.0);
  for (int j = 0; j < n; ++j) {
    kkt.add(vp[j], vp[j], 1.0);
    if (!fixed[j]) rhs[vp[j]] = -(grad[j] - it.zl[j] + it.zu[j]);
  }
  for (int k = 0; k < jp.nonzeros(); ++k) {
    const int rp = order.row_position[jp.rows[k]];
    if (rp >= 0 && !fixed[jp.cols[k]]) kkt.add(rp, vp[jp.cols[k]], jac[k]);
  }
  for (int r = 0; r < m; ++r)
    if (order.row_position[r] >= 0) kkt.add(order.row_position[r], order.row_position[r], is_eq[r] ? -kDeltaCFactor : -1.0);
  for (int i = 0; i < ni; ++i) rhs[order.row_position[ineq_row[i]]] = it.vl[i] - it.vu[i];
  kkt.factor();
  std::copy(rhs.begin(), rhs.end(), sol.begin());
  kkt.solve(sol.data());
  double largest = 0.0;
  for (int r = 0; r < m; ++r) largest = std::max(largest, order.row_position[r] >= 0 ? std::abs(sol[order.row_position[r]]) : 0.0);
  for (int r = 0; r < m; ++r)
    it.y[r] = largest <= kMaxInitialMultiplier && order.row_position[r] >= 0 ? sol[order.row_position[r]] : 0.0;
}

// Residuals of the barrier problem: r_x (primal), r_s (slacks), and each inequality
// row's right-hand side e = (g - s) + r_s / Ss (its slack step eliminated).
static void reduced_rhs(StagewiseWork& w) {
  const std::vector<int>& vp = w.order.variable_position;
  const SparsityPattern& jp = w.nlp->jacobian_pattern();
  std::fill(w.rhs.begin(), w.rhs.end(), 0.0);
  for (int j = 0; j < w.n; ++j) {
    if (w.fixed[j]) continue;
    double r = w.grad[j];
    if (w.has_xl[j]) r -= w.mu / (w.it.x[j] - w.xl[j]);
    if (w.has_xu[j]) r += w.mu / (w.xu[j] - w.it.x[j]);
    w.rhs[vp[j]] = -r;
  }
  for (int k = 0; k < jp.nonzeros(); ++k)
    if (!w.fixed[jp.cols[k]]) w.rhs[vp[jp.cols[k]]] -= w.jac[k] * w.it.y[jp.rows[k]];
  for (int r = 0; r < w.m; ++r)
    if (w.is_eq[r]) w.rhs[w.order.row_position[r]] = -w.c_resid[r];
  for (int i = 0; i < w.ni; ++i) {
    const int r = w.ineq_row[i];
    double rs = -w.it.y[r];
    if (w.has_sl[i]) rs -= w.mu / (w.it.s[i] - w.sl[i]);
    if (w.has_su[i]) rs += w.mu / (w.su[i] - w.it.s[i]);
    w.r_s[i] = rs;
    w.rhs[w.order.row_position[r]] = -(w.c_resid[r] + rs / w.sigma_s[i]);
  }
}

// The step solves the system with kDeltaCFactor on the equality rows. Iterative
// refinement against the matrix without it (two more solves and products, a sixth of
// an iteration) changed neither the iteration counts of speed_bench nor the agreement
// with Ipopt on 2000 random problems: the Newton step is inexact by 1e-9 |dy| in the
// rows' linearisation, and the stopping test measures the rows themselves.
static void solve_step(StagewiseWork& w) {
  std::copy(w.rhs.begin(), w.rhs.end(), w.sol.begin());
  w.kkt.solve(w.sol.data());
}

void StagewiseWork::constraint_residuals() {
  for (int r = 0; r < m; ++r) c_resid[r] = is_eq[r] ? g[r] - gl[r] : 0.0;
  for (int i = 0; i < ni; ++i) c_resid[ineq_row[i]] = g[ineq_row[i]] - it.s[i];
}

void StagewiseWork::direction() {
  reduced_rhs(*this);
  solve_step(*this);
  const std::vector<int>& vp = order.variable_position;
  const SparsityPattern& jp = nlp->jacobian_pattern();
  for (int j = 0; j < n; ++j) d.x[j] = fixed[j] ? 0.0 : sol[vp[j]];
  for (int r = 0; r < m; ++r) d.y[r] = order.row_position[r] >= 0 ? sol[order.row_position[r]] : 0.0;
  for (int i = 0; i < ni; ++i) {
    const int r = ineq_row[i];
    if (sigma_s[i] > kSlackFromDual) {  // the slack's own equation Ss ds - dy = -r_s
      d.s[i] = (d.y[r] - r_s[i]) / sigma_s[i];
      continue;
    }
    double jd = 0.0;  // the row's linearisation J dx - ds - dc dy = -(g - s)
    for (int k = row_begin[r]; k < row_begin[r + 1]; ++k) jd += jac[row_entry[k]] * d.x[jp.cols[row_entry[k]]];
    d.s[i] = jd + c_resid[r] - delta_c * d.y[r];
  }
  for (int j = 0; j < n; ++j) {
    d.zl[j] = has_xl[j] ? (mu - it.zl[j] * d.x[j]) / (it.x[j] - xl[j]) - it.zl[j] : 0.0;
    d.zu[j] = has_xu[j] ? (mu + it.zu[j] * d.x[j]) / (xu[j] - it.x[j]) - it.zu[j] : 0.0;
  }
  for (int i = 0; i < ni; ++i) {
    d.vl[i] = has_sl[i] ? (mu - it.vl[i] * d.s[i]) / (it.s[i] - sl[i]) - it.vl[i] : 0.0;
    d.vu[i] = has_su[i] ? (mu + it.vu[i] * d.s[i]) / (su[i] - it.s[i]) - it.vu[i] : 0.0;
  }
}

}  // namespace inlane
