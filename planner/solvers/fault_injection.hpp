#pragma once
// Test-only faults for the closed loop (issue 15 §4), switched on by the environment
// variable INLANE_FAULT and by nothing else; unset (always, outside tests) every query
// below is false. The variable is read and parsed once, here:
//
//   INLANE_FAULT=NAME[@t=T[+D]][,NAME[@t=T[+D]]...]
//
// active from SUMO time T (default 0) for D seconds (default: to the end). NAME:
//   ipopt_fail      every Ipopt solve of Phase II fails (status Injected_Failure)
//   ipopt_nan       every Ipopt solve "succeeds" with NaN everywhere in its answer
//   ipopt_budget    every Ipopt solve stops at its budget (wall-clock budget: after
//                   sleeping through it; iteration budget: at its last iteration)
//   slsqp_fail      every SLSQP solve fails (with ipopt_fail: the ladder's last solver too)
//   guide_fail      every guide-line build fails; at T a build is asked for (as a
//                   reroute would), so that the fault bites mid-run
//   leader_removed  SUMO removes the ego's leader (once, at T)
//   ego_teleported  SUMO moves the ego 30 m on along its lane (once, at T)
//   sim_end         SUMO closes (the simulation ends early, at T)
//   neighbour_route_empty  the ego's neighbours are read with empty routes (T to T+D)
//
// Solver faults hit Phase II only: guide-line builds run under SolverFaultsSuspended.
// What was injected is listed in summary.json ("injected_faults").
#include <optional>
#include <string>
#include <vector>

#include "planner/solvers/solve_result.hpp"

namespace inlane {
class NlpProblem;
}

namespace inlane::fault {

enum class Kind {
  IpoptFail, IpoptNan, IpoptBudget, SlsqpFail, GuideFail,
  LeaderRemoved, EgoTeleported, SimEnd, NeighbourRouteEmpty,
};
const char* to_string(Kind kind);

// True when INLANE_FAULT names at least one fault (parsed or not).
bool enabled();
// The one-line error of a malformed INLANE_FAULT ("" when it is fine or unset).
const std::string& spec_error();

// The closed loop's SUMO time, set after each SUMO step; faults are timed by it.
void set_time(double t_s);
double time_s();

// A timed fault is on now.
bool active(Kind kind);
// An event fault's time has come and it has not fired yet: true once (then it counts
// as fired).
bool take_event(Kind kind);
// Records one injection ("what" describes it, e.g. the vehicle removed), for the summary.
void note(Kind kind, const std::string& what = "");
// What was injected so far, one line per fault: "ipopt_fail: 153 times from t = 5 s".
std::vector<std::string> log();

// While one lives on this thread, solver faults are off (Phase I's builds).
class SolverFaultsSuspended {
 public:
  SolverFaultsSuspended();
  ~SolverFaultsSuspended();
  SolverFaultsSuspended(const SolverFaultsSuspended&) = delete;
  SolverFaultsSuspended& operator=(const SolverFaultsSuspended&) = delete;
};

// What a solver adapter returns instead of solving when one of its faults is on
// (nullopt: solve as usual). warm: the start the solver was given (may be null).
std::optional<SolveResult> injected_ipopt(const NlpProblem& problem, const SolveResult* warm, int max_iterations,
                                          double max_wall_ms);
std::optional<SolveResult> injected_slsqp(const NlpProblem& problem);

}  // namespace inlane::fault
