#pragma once
// Child processes run N at once (the suite's and the sweep's local engine): each job's
// stdout and stderr go to its log, stdin is /dev/null, a job past its timeout is killed.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace inlane::sim {

struct ProcessJob {
  std::vector<std::string> argv;  // argv[0] is a path to the executable (no PATH lookup)
  std::filesystem::path log;      // stdout + stderr, truncated at start
  double timeout_s = 0.0;         // wall seconds; 0: no limit
};

struct ProcessOutcome {
  int exit_code = -1;      // the process's exit status; 128 + signal when killed by one; -1: never started
  bool timed_out = false;  // killed after timeout_s
  double wall_s = 0.0;
};

// Runs every job, at most `parallel` (>= 1) at once, starting them in index order.
// on_start / on_finish are called on the calling thread (never concurrently), so a
// progress display needs no locking. Returns the outcomes in job order.
std::vector<ProcessOutcome> run_processes(
    const std::vector<ProcessJob>& jobs, int parallel,
    const std::function<void(std::size_t index)>& on_start = {},
    const std::function<void(std::size_t index, const ProcessOutcome& outcome)>& on_finish = {});

}  // namespace inlane::sim
