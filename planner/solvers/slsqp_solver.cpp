#include "planner/solvers/slsqp_solver.hpp"

#include <nlopt.hpp>

#include "planner/solvers/fault_injection.hpp"
#include "planner/solvers/thread_cpu_time.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>

namespace inlane {
namespace {

constexpr double kHuge = std::numeric_limits<double>::infinity();

bool finite_bound(double b) { return std::abs(b) < kNlpInfinity; }

// NLopt wants separate equality and "c(x) <= 0" constraint groups with dense Jacobians;
// this splits two-sided rows g_L <= g <= g_U into one or two such rows.
class SlsqpAdapter {
 public:
  SlsqpAdapter(const NlpProblem& problem, double max_cpu_s)
      : problem_(problem),
        cpu_limit_s_(thread_cpu_s() + max_cpu_s),
        n_(problem.num_variables()),
        m_(problem.num_constraints()),
        g_(m_),
        g_lo_(m_),
        g_hi_(m_),
        jac_values_(problem.jacobian_pattern().nonzeros()),
        dense_jac_(static_cast<size_t>(m_) * n_) {
    if (m_ > 0) problem.constraint_bounds(g_lo_.data(), g_hi_.data());
    for (int j = 0; j < m_; ++j) {
      if (g_lo_[j] == g_hi_[j]) {
        equality_rows_.push_back(j);
      } else {
        if (finite_bound(g_hi_[j])) upper_rows_.push_back(j);
        if (finite_bound(g_lo_[j])) lower_rows_.push_back(j);
      }
    }
  }

  unsigned num_equalities() const { return static_cast<unsigned>(equality_rows_.size()); }
  unsigned num_inequalities() const {
    return static_cast<unsigned>(upper_rows_.size() + lower_rows_.size());
  }

  bool out_of_cpu_time = false;

  static double objective(unsigned, const double* x, double* grad, void* data) {
    auto* self = static_cast<SlsqpAdapter*>(data);
    if (thread_cpu_s() >= self->cpu_limit_s_) {
      self->out_of_cpu_time = true;
      throw nlopt::forced_stop();  // NLopt stops and optimize() rethrows it
    }
    if (grad != nullptr) self->problem_.objective_gradient(x, grad);
    return self->problem_.objective(x);
  }

  static void equalities(unsigned, double* result, unsigned, const double* x, double* grad,
                         void* data) {
    auto* self = static_cast<SlsqpAdapter*>(data);
    self->evaluate(x, grad != nullptr);
    int row = 0;
    for (int j : self->equality_rows_) self->write_row(row++, j, self->g_[j] - self->g_lo_[j], 1.0, result, grad);
  }

  static void inequalities(unsigned, double* result, unsigned, const double* x, double* grad,
                           void* data) {
    auto* self = static_cast<SlsqpAdapter*>(data);
    self->evaluate(x, grad != nullptr);
    int row = 0;
    for (int j : self->upper_rows_) self->write_row(row++, j, self->g_[j] - self->g_hi_[j], 1.0, result, grad);
    for (int j : self->lower_rows_) self->write_row(row++, j, self->g_lo_[j] - self->g_[j], -1.0, result, grad);
  }

 private:
  void evaluate(const double* x, bool with_jacobian) {
    problem_.constraints(x, g_.data());
    if (!with_jacobian) return;
    problem_.jacobian_values(x, jac_values_.data());
    std::fill(dense_jac_.begin(), dense_jac_.end(), 0.0);
    const auto& pattern = problem_.jacobian_pattern();
    for (int k = 0; k < pattern.nonzeros(); ++k)
      dense_jac_[static_cast<size_t>(pattern.rows[k]) * n_ + pattern.cols[k]] += jac_values_[k];
  }

  void write_row(int out_row, int row, double value, double sign, double* result, double* grad) const {
    result[out_row] = value;
    if (grad == nullptr) return;
    const double* source = &dense_jac_[static_cast<size_t>(row) * n_];
    double* target = grad + static_cast<size_t>(out_row) * n_;
    for (int i = 0; i < n_; ++i) target[i] = sign * source[i];
  }

  const NlpProblem& problem_;
  double cpu_limit_s_;
  int n_;
  int m_;
  std::vector<double> g_, g_lo_, g_hi_, jac_values_, dense_jac_;
  std::vector<int> equality_rows_, upper_rows_, lower_rows_;
};

const char* result_name(nlopt::result r) {
  switch (r) {
    case nlopt::FAILURE: return "FAILURE";
    case nlopt::INVALID_ARGS: return "INVALID_ARGS";
    case nlopt::OUT_OF_MEMORY: return "OUT_OF_MEMORY";
    case nlopt::ROUNDOFF_LIMITED: return "ROUNDOFF_LIMITED";
    case nlopt::FORCED_STOP: return "FORCED_STOP";
    case nlopt::SUCCESS: return "SUCCESS";
    case nlopt::STOPVAL_REACHED: return "STOPVAL_REACHED";
    case nlopt::FTOL_REACHED: return "FTOL_REACHED";
    case nlopt::XTOL_REACHED: return "XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED: return "MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED: return "MAXTIME_REACHED";
    default: return "UNKNOWN";
  }
}

}  // namespace

SolveResult solve_slsqp(const NlpProblem& problem, const SlsqpSettings& settings) {
  // Test-only (INLANE_FAULT, fault_injection.hpp): a failure instead of a solve.
  if (fault::enabled())
    if (auto injected = fault::injected_slsqp(problem)) return *injected;
  const auto started = std::chrono::steady_clock::now();
  const int n = problem.num_variables();
  SolveResult result;
  result.solver = SolverKind::Slsqp;

  std::vector<double> lo(n), hi(n), x(n);
  problem.variable_bounds(lo.data(), hi.data());
  problem.initial_point(x.data());
  for (int i = 0; i < n; ++i) {
    if (!finite_bound(lo[i])) lo[i] = -kHuge;
    if (!finite_bound(hi[i])) hi[i] = kHuge;
    x[i] = std::clamp(x[i], lo[i], hi[i]);  // SLSQP requires a start inside the box
  }

  SlsqpAdapter adapter(problem, settings.max_cpu_s);
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(&SlsqpAdapter::objective, &adapter);
  if (adapter.num_equalities() > 0)
    opt.add_equality_mconstraint(&SlsqpAdapter::equalities, &adapter,
                                 std::vector<double>(adapter.num_equalities(), settings.constraint_tolerance));
  if (adapter.num_inequalities() > 0)
    opt.add_inequality_mconstraint(&SlsqpAdapter::inequalities, &adapter,
                                   std::vector<double>(adapter.num_inequalities(), settings.constraint_tolerance));
  opt.set_maxeval(settings.max_evaluations);
  opt.set_xtol_rel(settings.relative_x_tolerance);
  opt.set_ftol_rel(settings.relative_f_tolerance);
  if (settings.max_time_s > 0.0) opt.set_maxtime(settings.max_time_s);

  double objective = 0.0;
  nlopt::result status = nlopt::FAILURE;
  try {
    status = opt.optimize(x, objective);
    result.status = result_name(status);
  } catch (const nlopt::forced_stop&) {
    status = nlopt::FORCED_STOP;  // x holds the last iterate
    result.status = adapter.out_of_cpu_time ? "Maximum_CpuTime_Exceeded" : result_name(status);
  } catch (const nlopt::roundoff_limited&) {
    status = nlopt::ROUNDOFF_LIMITED;  // x holds the last iterate; judged by violation below
    result.status = result_name(status);
  } catch (const std::exception& e) {
    result.status = std::string("FAILURE: ") + e.what();
  }
  result.iterations = opt.get_numevals();
  result.x = x;
  result.objective = problem.objective(x.data());
  result.max_violation = max_violation(problem, result.x);
  const bool stopped_cleanly = status > 0 || status == nlopt::ROUNDOFF_LIMITED;
  result.success = stopped_cleanly && status != nlopt::MAXTIME_REACHED &&
                   status != nlopt::MAXEVAL_REACHED &&
                   std::isfinite(result.objective) &&
                   result.max_violation <= settings.feasibility_tolerance;
  result.solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace inlane
