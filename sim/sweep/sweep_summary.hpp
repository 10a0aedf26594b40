#pragma once
// DIR/summary.csv of a sweep: one row per run of runs.csv, its status and the physics and
// timing keys of its summary.json. Written the same for the same run folders whichever
// engine ran them (nothing of the collect's own time or place).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "sim/sweep/run_state.hpp"
#include "sim/sweep/sweep_plan.hpp"

namespace inlane::sim {

struct SweepRow {
  SweepRun run;
  RunState state;
  std::map<std::string, double> metrics;  // summary.json's numbers (true/false as 1/0); absent: missing
};

// Keys that depend on the machine and its load, not on the simulation: they differ
// between two engines running the same runs (everything else must not).
const std::vector<std::string>& sweep_timing_keys();
// The physics keys in column order; the optional ones (max_abs_ac_lane, stalled_s) come
// into summary.csv only when some run's summary.json has them.
const std::vector<std::string>& sweep_physics_keys();

std::vector<SweepRow> read_sweep_rows(const std::filesystem::path& sweep_dir, const std::vector<SweepRun>& runs);

std::string sweep_summary_csv(const std::vector<SweepRow>& rows);

}  // namespace inlane::sim
