#include "planner/solvers/fault_injection.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "planner/solvers/nlp.hpp"

namespace inlane::fault {
namespace {

struct Fault {
  Kind kind;
  double from_s = 0.0;
  double until_s = std::numeric_limits<double>::infinity();
  bool fired = false;  // events only
};

const std::pair<const char*, Kind> kNames[] = {
    {"ipopt_fail", Kind::IpoptFail},         {"ipopt_nan", Kind::IpoptNan},
    {"ipopt_budget", Kind::IpoptBudget},     {"slsqp_fail", Kind::SlsqpFail},
    {"guide_fail", Kind::GuideFail},         {"leader_removed", Kind::LeaderRemoved},
    {"ego_teleported", Kind::EgoTeleported}, {"sim_end", Kind::SimEnd},
    {"neighbour_route_empty", Kind::NeighbourRouteEmpty},
};

bool parse_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out) && out >= 0.0 && out < 1e9;
}

// One item NAME[@t=T[+D]]; "" when fine, else what is wrong.
std::string parse_item(const std::string& item, Fault& fault) {
  const size_t at = item.find('@');
  const std::string name = item.substr(0, at);
  const auto known = std::find_if(std::begin(kNames), std::end(kNames), [&](const auto& n) { return name == n.first; });
  if (known == std::end(kNames)) return "unknown fault '" + name + "'";
  fault.kind = known->second;
  if (at == std::string::npos) return "";
  std::string when = item.substr(at + 1);
  if (when.rfind("t=", 0) != 0) return "'" + item + "': expected NAME@t=SECONDS[+DURATION]";
  when = when.substr(2);
  const size_t plus = when.find('+');
  double duration = 0.0;
  if (!parse_number(when.substr(0, plus), fault.from_s) ||
      (plus != std::string::npos && (!parse_number(when.substr(plus + 1), duration) || duration <= 0.0)))
    return "'" + item + "': expected NAME@t=SECONDS[+DURATION], times >= 0 s";
  if (plus != std::string::npos) fault.until_s = fault.from_s + duration;
  return "";
}

struct State {
  std::vector<Fault> faults;
  std::string error;
  bool enabled = false;
  std::mutex mutex;  // faults[].fired and the log
  struct Entry {
    int count = 0;
    double first_s = 0.0;
    std::string what;
  };
  std::map<Kind, Entry> log;
};

State& state() {
  static State* s = [] {
    auto* st = new State;
    const char* spec = std::getenv("INLANE_FAULT");
    if (spec == nullptr || *spec == '\0') return st;
    st->enabled = true;
    std::stringstream in(spec);
    std::string item;
    while (std::getline(in, item, ',')) {
      if (item.empty()) continue;
      Fault fault{Kind::IpoptFail};
      if (std::string e = parse_item(item, fault); !e.empty()) {
        st->error = "INLANE_FAULT: " + e.substr(0, 200) +
                    " (faults: ipopt_fail, ipopt_nan, ipopt_budget, slsqp_fail, guide_fail, leader_removed, "
                    "ego_teleported, sim_end, neighbour_route_empty)";
        st->faults.clear();
        return st;
      }
      st->faults.push_back(fault);
    }
    return st;
  }();
  return *s;
}

std::atomic<double> g_time_s{0.0};
thread_local int t_suspended = 0;

bool solver_fault(Kind kind) { return t_suspended == 0 && active(kind); }

SolveResult start_point_result(const NlpProblem& problem, SolverKind solver, const SolveResult* warm) {
  SolveResult r;
  r.solver = solver;
  r.x.resize(problem.num_variables());
  if (warm != nullptr && static_cast<int>(warm->x.size()) == problem.num_variables()) r.x = warm->x;
  else problem.initial_point(r.x.data());
  r.objective = problem.objective(r.x.data());
  r.max_violation = max_violation(problem, r.x);
  return r;
}

std::string format_s(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", t);
  return buf;
}

}  // namespace

const char* to_string(Kind kind) {
  for (const auto& [name, k] : kNames)
    if (k == kind) return name;
  return "unknown";
}

bool enabled() { return state().enabled; }
const std::string& spec_error() { return state().error; }

void set_time(double t_s) { g_time_s.store(t_s, std::memory_order_relaxed); }
double time_s() { return g_time_s.load(std::memory_order_relaxed); }

bool active(Kind kind) {
  State& s = state();
  if (s.faults.empty()) return false;
  const double t = time_s();
  for (const Fault& f : s.faults)
    if (f.kind == kind && t + 1e-9 >= f.from_s && t < f.until_s) return true;
  return false;
}

bool take_event(Kind kind) {
  State& s = state();
  if (s.faults.empty()) return false;
  const double t = time_s();
  std::lock_guard<std::mutex> lock(s.mutex);
  for (Fault& f : s.faults)
    if (f.kind == kind && !f.fired && t + 1e-9 >= f.from_s) return f.fired = true;
  return false;
}

void note(Kind kind, const std::string& what) {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  State::Entry& e = s.log[kind];
  if (e.count++ == 0) e.first_s = time_s();
  if (!what.empty() && e.what.empty()) e.what = what;
}

std::vector<std::string> log() {
  State& s = state();
  std::lock_guard<std::mutex> lock(s.mutex);
  std::vector<std::string> out;
  for (const auto& [kind, e] : s.log) {
    std::string line = std::string(to_string(kind)) + ": " + std::to_string(e.count) +
                       (e.count == 1 ? " time" : " times") + " from t = " + format_s(e.first_s) + " s";
    if (!e.what.empty()) line += " (" + e.what + ")";
    out.push_back(line);
  }
  return out;
}

SolverFaultsSuspended::SolverFaultsSuspended() { ++t_suspended; }
SolverFaultsSuspended::~SolverFaultsSuspended() { --t_suspended; }

std::optional<SolveResult> injected_ipopt(const NlpProblem& problem, const SolveResult* warm, int max_iterations,
                                          double max_wall_ms) {
  if (solver_fault(Kind::IpoptNan)) {
    note(Kind::IpoptNan);
    SolveResult r;
    r.solver = SolverKind::Ipopt;
    r.success = true;  // the worst case: a solver that claims success
    r.status = "Solve_Succeeded";
    r.iterations = 1;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    r.x.assign(problem.num_variables(), nan);
    r.lambda.assign(problem.num_constraints(), nan);
    r.z_lower.assign(problem.num_variables(), nan);
    r.z_upper.assign(problem.num_variables(), nan);
    r.objective = nan;
    r.max_violation = nan;
    return r;
  }
  if (solver_fault(Kind::IpoptFail)) {
    note(Kind::IpoptFail);
    SolveResult r = start_point_result(problem, SolverKind::Ipopt, warm);
    r.status = "Injected_Failure";
    r.iterations = 1;
    return r;
  }
  if (solver_fault(Kind::IpoptBudget)) {
    note(Kind::IpoptBudget);
    SolveResult r = start_point_result(problem, SolverKind::Ipopt, warm);
    if (max_wall_ms > 0.0) {
      std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(std::min(max_wall_ms, 1000.0)));
      r.status = "Maximum_WallTime_Exceeded";
      r.solve_ms = max_wall_ms;
    } else {
      r.status = "Maximum_Iterations_Exceeded";
    }
    r.iterations = std::max(1, max_iterations);
    return r;
  }
  return std::nullopt;
}

std::optional<SolveResult> injected_slsqp(const NlpProblem& problem) {
  if (!solver_fault(Kind::SlsqpFail)) return std::nullopt;
  note(Kind::SlsqpFail);
  SolveResult r = start_point_result(problem, SolverKind::Slsqp, nullptr);
  r.status = "FAILURE: injected fault";
  r.iterations = 1;
  return r;
}

}  // namespace inlane::fault
