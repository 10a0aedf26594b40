#pragma once
// What an online replan answers when Ipopt stopped at its budget (time or iterations).
// The candidates are trajectories rolled out from the measured start with their own
// jerks (an interior-point iterate keeps the kinematic rows only to within its residual),
// judged by how far they break the real limits (without the between-grid margins).
#include <functional>
#include <string>
#include <vector>

#include "planner/speed/plan_result.hpp"

namespace inlane {

enum class DeadlineAnswer {
  Iterate,       // Ipopt's current iterate keeps every limit
  PreviousPlan,  // the previous plan, replayed from the start, keeps every limit
  // Softened problem (no plan keeps every limit): the candidate that breaks them least,
  // when it does no worse than braking; else braking.
  LeastViolatingIterate,
  LeastViolatingReplay,
  Braking,
  SolveOn,  // hard problem and neither keeps every limit: Ipopt goes on past the budget
};

struct DeadlineCandidates {
  std::vector<TrajectoryPoint> iterate;  // empty when Ipopt made no iteration
  std::vector<TrajectoryPoint> replay;
  std::vector<TrajectoryPoint> braking;
};

struct DeadlineChoice {
  DeadlineAnswer answer = DeadlineAnswer::SolveOn;
  double violation = 0.0;  // of the chosen candidate
  std::string note;        // for PlanResult::message, e.g. ": its current iterate keeps every limit"
  // The chosen trajectory (nullptr for SolveOn).
  const std::vector<TrajectoryPoint>* trajectory = nullptr;
};

// violation(trajectory): the largest breach of the real limits (0 when kept).
// A trajectory keeps the limits when its violation is at most feasible_tolerance.
DeadlineChoice choose_at_deadline(const DeadlineCandidates& candidates, bool softened,
                                  const std::function<double(const std::vector<TrajectoryPoint>&)>& violation,
                                  double feasible_tolerance);

}  // namespace inlane
