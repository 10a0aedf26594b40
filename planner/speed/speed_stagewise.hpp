#pragma once
// The Phase II problem for the stagewise interior-point solver: grid point i is stage i
// (s_i, v_i, a_i), and each slack joins the latest grid point of the rows it appears in
// (read from the Jacobian pattern, so any softened variant of SpeedProblem maps).
#include <vector>

#include "planner/solvers/stagewise/stagewise_solver.hpp"
#include "planner/speed/speed_problem.hpp"

namespace inlane {

std::vector<int> speed_variable_stages(const SpeedProblem& problem);

// One solve; a solver kept across solves of one problem saves its set-up.
SolveResult solve_stagewise(const SpeedProblem& problem, const StagewiseSettings& settings,
                            const SolveResult* warm_start = nullptr);

}  // namespace inlane
