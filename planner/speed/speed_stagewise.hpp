#pragma once
// The Phase II problem for the stagewise interior-point solver: grid point i is stage i
// (s_i, v_i, a_i), and each slack joins the latest grid point of the rows it appears in
// (read from the Jacobian pattern, so any softened variant of SpeedProblem maps).
#include <memory>
#include <vector>

#include "planner/solvers/stagewise/stagewise_solver.hpp"
#include "planner/speed/speed_problem.hpp"

namespace inlane {

std::vector<int> speed_variable_stages(const SpeedProblem& problem);

// A stagewise solver kept from one solve to the next (a SpeedPlanner's): the next
// problem of the same structure reuses its ordering and storage (StagewiseSolver::reuse),
// another one gets a new solver. A copy starts empty: a solver serves one owner, so
// copies of a planner used in different threads share nothing.
class StagewiseSlot {
 public:
  StagewiseSlot() = default;
  StagewiseSlot(const StagewiseSlot&) {}
  StagewiseSlot& operator=(const StagewiseSlot&) {
    solver_.reset();
    return *this;
  }
  StagewiseSlot(StagewiseSlot&&) = default;
  StagewiseSlot& operator=(StagewiseSlot&&) = default;

  StagewiseSolver& for_problem(const SpeedProblem& problem, const StagewiseSettings& settings);

 private:
  std::unique_ptr<StagewiseSolver> solver_;
};

// One solve (with a failed warm start retried cold); with a slot, its solver is reused.
SolveResult solve_stagewise(const SpeedProblem& problem, const StagewiseSettings& settings,
                            const SolveResult* warm_start = nullptr, StagewiseSlot* slot = nullptr);

}  // namespace inlane
