#pragma once
// Everything summary.json says about one closed-loop run.
#include <string>

#include "planner/speed/speed_limits.hpp"
#include "sim/io/metrics.hpp"

namespace inlane::sim {

struct RunSummary {
  bool complete = false;
  std::string reason;        // why the run ended (or failed)
  std::string controller;    // planner | sumo
  std::string preset;        // comfort | sport
  std::string config;        // the .sumocfg
  std::string command;  // the command line that started the run
  std::string ego_id;
  double horizon_s = 0.0;
  double ac_limit_mps2 = 0.0;  // a_c,max of the preset (seconds_over_ac is against it)
  SpeedLimits limits;          // the planner's bounds (also used for the baseline's envelope)
  double step_s = 0.0;
  RunMetrics metrics;
  int collisions = 0;          // SUMO collisions involving the ego
  int sumo_clipped_steps = 0;  // planner steps where SUMO drove a different speed than commanded
  int guide_line_builds = 0;   // Phase I runs (once per lane sequence)
  // Continuing rebuilds taken later than due, once the ego could keep a_c,max on them.
  int guide_line_deferred = 0;
  // Time SUMO's non-strategic lane changes were held (a neighbour lane too tight ahead).
  double lane_changes_held_s = 0.0;
  double guide_line_ms_max = 0.0;
  // Builds that failed (the last line kept, or braking: guide_line_tracker.hpp) and the
  // last one's message.
  int guide_line_failures = 0;
  std::string guide_line_error;
  double wall_s = 0.0;
  double sim_time_s = 0.0;     // SUMO time covered by the loop
  double realtime_factor = 0.0;  // sim_time_s / wall_s
  // Liveness (stall_log.hpp) and the lane-relation filter (neighbour_relations.hpp).
  double stalled_s = 0.0;
  int stalls = 0;
  double neighbours_per_step = 0.0;          // mean over driving steps, in the radius
  double neighbours_dropped_per_step = 0.0;  // of those, relation None (never predicted)
  // A fleet: neighbour predictions over the run, and those made from a controlled
  // neighbour's own shared plan (shared_plans.hpp).
  long predictions = 0;
  long shared_plan_predictions = 0;
  // SUMO may insert a vehicle faster than a bend ahead allows (departSpeed="max" in a
  // curve, or too close before one): even braking at once breaks the lateral limit
  // (insertion_check.hpp). From its first step within the limit from which braking keeps
  // it, it is "settled": the maxima from then on, and how long it took to get there (0
  // when it was inserted where the limit can be kept).
  double inserted_over_limit_s = 0.0;
  double max_abs_ac_settled = 0.0;
  double max_abs_ac_lane_settled = 0.0;
};

}  // namespace inlane::sim
