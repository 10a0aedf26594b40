#pragma once
// DIR/runs.csv: the plan of a sweep, one row per run. Every engine reads it (a Slurm task
// finds its runs by row), so it is the one record of what the sweep is.
//   index,scenario,controller,preset,seed,run_dir,command
// run_dir is relative to DIR; command is the run's `inlane sim` line (shell-quoted).
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/sweep/sweep_plan.hpp"

namespace inlane::sim {

inline constexpr const char* kRunsCsvHeader = "index,scenario,controller,preset,seed,run_dir,command";

std::string runs_csv_text(const std::vector<SweepRun>& runs);

// Written to a temporary name and renamed.
void write_runs_csv(const std::filesystem::path& path, const std::vector<SweepRun>& runs);

// A runs.csv that cannot be read as one (bad input: exit 2 for the CLI).
struct RunsCsvError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws RunsCsvError "FILE:LINE: field 'x': expected ..., got '...'" when the file is not
// a runs.csv as written above (header, indices 0, 1, 2, ..., a seed, a command).
std::vector<SweepRun> read_runs_csv(const std::filesystem::path& path);

}  // namespace inlane::sim
