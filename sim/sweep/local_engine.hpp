#pragma once
// The sweep's local engine: the chosen runs of runs.csv as child processes on this
// machine, `jobs` at once (sim/suite/process_pool.hpp), each recorded in its outcome.json.
#include <filesystem>
#include <vector>

#include "sim/sweep/sweep_plan.hpp"

namespace inlane::sim {

struct LocalEngineOptions {
  int jobs = 1;                 // runs at once, >= 1
  double run_timeout_s = 900.0; // a run still going after this is killed and counted failed
};

struct EngineTally {
  int started = 0, complete = 0, failed = 0;
  int interrupted_by = 0;  // SIGINT/SIGTERM/SIGHUP that stopped the engine; 0: ran to the end
};

// Runs runs[i] for every i in `chosen` (indices into runs), prints a line per finished
// run to stderr, and returns how they ended. Interrupted (Ctrl-C, Slurm's SIGTERM), it
// stops: the runs it had to kill are left pending, not failed, so that starting the
// sweep again runs them.
EngineTally run_local(const std::filesystem::path& sweep_dir, const std::vector<SweepRun>& runs,
                      const std::vector<size_t>& chosen, const LocalEngineOptions& options);

}  // namespace inlane::sim
