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
};

}  // namespace inlane::sim
