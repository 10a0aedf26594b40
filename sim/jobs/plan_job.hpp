#pragma once
// `inlane plan` as one function: knots CSV -> Phase I guide line -> s bounds (a lead
// vehicle, predicted obstacles through the path-time graph) -> Phase II from s = 0 ->
// TRAJ.csv (t,s,v,a,jerk,kappa,ac; written to a temporary name and renamed) and a
// one-line JSON summary. The paper's experiments run through it.
#include <optional>
#include <stdexcept>
#include <string>

#include "planner/obstacles/path_time_graph.hpp"
#include "planner/speed/speed_planner.hpp"

namespace inlane::sim {

// A vehicle whose rear is gap0_m ahead of the ego's front, driving at speed_mps until
// until_s, then gone (the paper's slow lead).
struct LeadVehicle {
  double gap0_m = 0.0;
  double speed_mps = 0.0;
  double until_s = 0.0;
};

struct PlanJob {
  std::string knots_path;
  std::string out_path;
  std::string obstacles_path;  // empty: no predicted obstacles
  SpeedPlannerInput input;     // start.s is set to 0 (the first knot)
  SpeedPlannerSettings settings;
  std::optional<LeadVehicle> lead;
  double buffer_m = 5.0;    // gap kept behind the lead / obstacles
  double time_gap_s = 0.0;  // obstacles: buffer + time gap x v
  EgoGeometry ego;
};

// Bad input (an option's value that only the guide line shows wrong, a knots or obstacles
// file missing or malformed, the output not writable): exit 2. The message names the
// option or file.
struct PlanInputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// No plan could be made (Phase I gave no line, Phase II no trajectory): exit 1.
struct PlanRunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The summary line (rung, status, iterations, solve_ms, distance, max_abs_ac,
// max_abs_jerk, max_violation, objective, message, phase1_status, obstacles' decisions).
// Throws PlanInputError or PlanRunError.
std::string run_plan_job(PlanJob job);

}  // namespace inlane::sim
