#pragma once
// Where one run of a sweep stands, read from its folder, so that any engine, a restarted
// sweep and `--status` agree. The engine that starts a run writes <run>/outcome.json:
// {"state": "started", "command", "host"} before, and the exit code after
// ({"state": "finished", "exit_code", "timed_out", "wall_s"}). The run itself writes
// summary.json. A run counts only for the command it was started with: change the
// sweep's options and its old results are pending again.
#include <filesystem>
#include <string>
#include <vector>

#include "sim/suite/process_pool.hpp"
#include "sim/sweep/sweep_plan.hpp"

namespace inlane::sim {

enum class RunStatus {
  kPending,   // never started with this command (or its record is unreadable)
  kStarted,   // started and not finished: running now, or its engine was stopped
  kComplete,  // exited 0 and summary.json says complete
  kFailed,    // finished otherwise: non-zero exit, killed after its timeout, incomplete
};
const char* status_name(RunStatus status);

struct RunState {
  RunStatus status = RunStatus::kPending;
  std::string reason;  // kFailed: one line, e.g. "exit 1: <last line of sim.log>"; kStarted: the host
};

RunState read_run_state(const std::filesystem::path& sweep_dir, const SweepRun& run);

// Before a run starts: removes what an earlier attempt left (summary.json, outcome.json)
// and creates its folder.
void clear_run(const std::filesystem::path& sweep_dir, const SweepRun& run);
void mark_run_started(const std::filesystem::path& sweep_dir, const SweepRun& run);
void record_run_outcome(const std::filesystem::path& sweep_dir, const SweepRun& run, const ProcessOutcome& outcome,
                        double timeout_s);

// The process job of a run: its command, its sim.log, the timeout.
ProcessJob run_job(const std::filesystem::path& sweep_dir, const SweepRun& run, double timeout_s);

// Which runs an engine starts. kNotStarted: pending and started-but-unfinished ones (what
// an interrupted sweep left); kFailed: the failed ones (--rerun-failed); complete runs never.
enum class RunSelection { kNotStarted, kFailed };
std::vector<size_t> select_runs(const std::vector<RunState>& states, RunSelection selection);

std::vector<RunState> read_run_states(const std::filesystem::path& sweep_dir, const std::vector<SweepRun>& runs);

}  // namespace inlane::sim
