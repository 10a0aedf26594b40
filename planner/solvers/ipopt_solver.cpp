#include "planner/solvers/ipopt_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "planner/solvers/fault_injection.hpp"
#include "planner/solvers/thread_cpu_time.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <optional>
#include <regex>
#include <sstream>
#include <unistd.h>

namespace inlane {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Thin TNLP over an NlpProblem; keeps the final point and multipliers.
class TnlpAdapter : public Ipopt::TNLP {
 public:
  using Clock = std::chrono::steady_clock;
  TnlpAdapter(const NlpProblem& problem, const SolveResult* warm_start, std::optional<Clock::time_point> deadline,
              double max_thread_cpu_s)
      : problem_(problem), warm_start_(warm_start), deadline_(deadline),
        cpu_limit_s_(thread_cpu_s() + max_thread_cpu_s) {}
  // Ipopt's own max_cpu_time counted the other planning threads' CPU time too in the
  // clean room (a fresh Debian 12; not on the development machine): a solve's cap
  // depended on the fleet beside it. This thread's CPU time is checked here instead.

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = problem_.num_variables();
    m = problem_.num_constraints();
    nnz_jac_g = problem_.jacobian_pattern().nonzeros();
    nnz_h_lag = problem_.hessian_pattern().nonzeros();
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    problem_.variable_bounds(x_l, x_u);
    if (m > 0) problem_.constraint_bounds(g_l, g_u);
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_l,
                          Number* z_u, Index m, bool init_lambda, Number* lambda) override {
    const bool warm = warm_start_ != nullptr;
    if (init_x) {
      if (warm) std::copy_n(warm_start_->x.begin(), n, x);
      else problem_.initial_point(x);
    }
    if (init_z) {
      if (!warm || static_cast<Index>(warm_start_->z_lower.size()) != n) return false;
      std::copy_n(warm_start_->z_lower.begin(), n, z_l);
      std::copy_n(warm_start_->z_upper.begin(), n, z_u);
    }
    if (init_lambda) {
      if (!warm || static_cast<Index>(warm_start_->lambda.size()) != m) return false;
      std::copy_n(warm_start_->lambda.begin(), m, lambda);
    }
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    obj_value = problem_.objective(x);
    return std::isfinite(obj_value);
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* grad_f) override {
    problem_.objective_gradient(x, grad_f);
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    problem_.constraints(x, g);
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* i_row, Index* j_col,
                  Number* values) override {
    if (values == nullptr) {
      const auto& pattern = problem_.jacobian_pattern();
      std::copy(pattern.rows.begin(), pattern.rows.end(), i_row);
      std::copy(pattern.cols.begin(), pattern.cols.end(), j_col);
    } else {
      problem_.jacobian_values(x, values);
    }
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda,
              bool, Index, Index* i_row, Index* j_col, Number* values) override {
    if (values == nullptr) {
      const auto& pattern = problem_.hessian_pattern();
      std::copy(pattern.rows.begin(), pattern.rows.end(), i_row);
      std::copy(pattern.cols.begin(), pattern.cols.end(), j_col);
    } else {
      problem_.hessian_values(x, obj_factor, lambda, values);
    }
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number, Number,
                             Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (deadline_ && Clock::now() >= *deadline_) out_of_time = true;
    if (thread_cpu_s() >= cpu_limit_s_) out_of_cpu_time = true;
    return !out_of_time && !out_of_cpu_time;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_l,
                         const Number* z_u, Index m, const Number*, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    result.x.assign(x, x + n);
    result.z_lower.assign(z_l, z_l + n);
    result.z_upper.assign(z_u, z_u + n);
    result.lambda.assign(lambda, lambda + m);
    result.objective = obj_value;
  }

  SolveResult result;
  bool out_of_time = false;
  bool out_of_cpu_time = false;

 private:
  const NlpProblem& problem_;
  const SolveResult* warm_start_;
  std::optional<Clock::time_point> deadline_;
  double cpu_limit_s_;
};

const char* status_name(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown_Status";
}

// Ipopt's only linear solver here, MUMPS, keeps global state (coin-or/Ipopt #298, #733):
// solves from several threads (a fleet planning in parallel) take turns.
std::mutex& ipopt_mutex() {
  static std::mutex mutex;
  return mutex;
}

Ipopt::SmartPtr<Ipopt::IpoptApplication> make_application(const IpoptSettings& settings) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto options = app->Options();
  options->SetStringValue("sb", "yes");  // no banner on stdout: CLI stdout is JSON
  options->SetIntegerValue("print_level", settings.print_level);
  options->SetIntegerValue("max_iter", settings.max_iterations);
  options->SetNumericValue("tol", settings.tolerance);
  options->SetNumericValue("acceptable_tol", settings.acceptable_tolerance);
  options->SetNumericValue("max_cpu_time", 1e20);  // the adapter counts this thread's CPU time instead
  for (const auto& [name, value] : settings.string_options) options->SetStringValue(name, value);
  for (const auto& [name, value] : settings.numeric_options) options->SetNumericValue(name, value);
  for (const auto& [name, value] : settings.integer_options) options->SetIntegerValue(name, value);
  return app;
}

}  // namespace

SolveResult solve_ipopt(const NlpProblem& problem, const IpoptSettings& settings,
                        const SolveResult* warm_start) {
  const std::lock_guard<std::mutex> lock(ipopt_mutex());
  const auto started = std::chrono::steady_clock::now();
  const bool warm = warm_start != nullptr &&
                    static_cast<int>(warm_start->x.size()) == problem.num_variables();
  // Test-only (INLANE_FAULT, fault_injection.hpp): a failure instead of a solve.
  if (fault::enabled())
    if (auto injected = fault::injected_ipopt(problem, warm ? warm_start : nullptr, settings.max_iterations,
                                              settings.max_wall_ms))
      return *injected;
  std::optional<std::chrono::steady_clock::time_point> deadline;
  if (settings.max_wall_ms > 0.0)
    deadline = started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double, std::milli>(settings.max_wall_ms));
  Ipopt::SmartPtr<TnlpAdapter> tnlp = new TnlpAdapter(problem, warm ? warm_start : nullptr, deadline, settings.max_cpu_s);
  auto app = make_application(settings);
  if (warm && static_cast<int>(warm_start->lambda.size()) == problem.num_constraints() &&
      static_cast<int>(warm_start->z_lower.size()) == problem.num_variables()) {
    app->Options()->SetStringValue("warm_start_init_point", "yes");
  }
  SolveResult result;
  result.solver = SolverKind::Ipopt;
  Ipopt::ApplicationReturnStatus status = app->Initialize();
  if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(tnlp);
  result = std::move(tnlp->result);
  result.solver = SolverKind::Ipopt;
  result.status = tnlp->out_of_time       ? "Maximum_WallTime_Exceeded"
                  : tnlp->out_of_cpu_time ? "Maximum_CpuTime_Exceeded"
                                          : status_name(status);
  result.success = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  if (Ipopt::IsValid(app->Statistics())) result.iterations = app->Statistics()->IterationCount();
  if (result.x.empty()) {  // Ipopt stopped before finalize_solution: report the start point
    result.x.resize(problem.num_variables());
    problem.initial_point(result.x.data());
    result.objective = problem.objective(result.x.data());
    result.success = false;
  }
  result.max_violation = max_violation(problem, result.x);
  result.solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return result;
}

DerivativeCheckReport ipopt_derivative_check(const NlpProblem& problem, double tolerance) {
  DerivativeCheckReport report;
  char path[] = "/tmp/inlane-derivcheck-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) return report;
  close(fd);
  IpoptSettings settings;
  settings.max_iterations = 0;
  settings.string_options = {{"derivative_test", "second-order"},
                             {"output_file", path},
                             {"derivative_test_print_all", "no"}};
  settings.numeric_options = {{"derivative_test_tol", tolerance}};
  settings.integer_options = {{"file_print_level", 5}};
  {
    const std::lock_guard<std::mutex> lock(ipopt_mutex());
    Ipopt::SmartPtr<TnlpAdapter> tnlp = new TnlpAdapter(problem, nullptr, std::nullopt, settings.max_cpu_s);
    auto app = make_application(settings);
    if (app->Initialize() == Ipopt::Solve_Succeeded) app->OptimizeTNLP(tnlp);
  }  // the application closes its output file here
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(path);
  report.output = text.str();
  std::smatch match;
  if (report.output.find("No errors detected by derivative checker") != std::string::npos) {
    report.errors = 0;
  } else if (std::regex_search(report.output, match,
                               std::regex("Derivative checker detected ([0-9]+) error"))) {
    report.errors = std::stoi(match[1]);
  }
  return report;
}

}  // namespace inlane
