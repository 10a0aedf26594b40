#pragma once
// The sweep's Slurm engine: DIR/sweep.sbatch, a job array over runs.csv whose task k
// runs rows [k*chunk, (k+1)*chunk) through `inlane sweep --run-task`, and
// DIR/collect.sbatch, `inlane sweep --collect DIR` once the array has ended (afterany).
// Task logs go to DIR/slurm/.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace inlane::sim {

struct SlurmOptions {
  std::string partition;     // empty: the cluster's default
  std::string time;          // per task, Slurm's syntax (e.g. 30, 1:00:00, 1-0); empty: the partition's
  std::string mem;           // per node, Slurm's syntax (e.g. 2G); empty: the cluster's default
  std::string account;       // empty: the user's default
  int cpus_per_task = 1;     // a run is one process with one solver thread
  int chunk = 1;             // runs per array task (run one after another)
  int max_running = 0;       // the array's %throttle; 0: no limit
  double run_timeout_s = 900.0;  // each run is killed after this inside its task
};

// Throws std::invalid_argument naming the option (--chunk, --cpus-per-task, --max-running).
void validate_slurm_options(const SlurmOptions& options);

int slurm_task_count(int run_count, int chunk);

// The --array value of these task ids, ranges where they are consecutive: "0-K" for every
// task, "3,7-9" when only some are resubmitted; "%M" added when max_running > 0.
std::string slurm_array_spec(const std::vector<int>& task_ids, int max_running);

std::string sweep_sbatch_text(const std::filesystem::path& sweep_dir, const std::filesystem::path& inlane_exe,
                              int run_count, const SlurmOptions& options);
std::string collect_sbatch_text(const std::filesystem::path& sweep_dir, const std::filesystem::path& inlane_exe,
                                const SlurmOptions& options);

// sbatch is not on PATH (exit 2 for the CLI: the machine cannot run this engine).
struct SlurmUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SlurmSubmission {
  std::string array_job_id, collect_job_id;
};

// Writes both scripts into sweep_dir and submits them with sbatch; `array_override` (an
// --array spec) resubmits only those tasks, `rerun_failed` makes them rerun their failed
// runs (the script passes its arguments on to the task). Throws SlurmUnavailable without sbatch,
// std::runtime_error with sbatch's message when it refuses.
SlurmSubmission submit_sweep(const std::filesystem::path& sweep_dir, const std::filesystem::path& inlane_exe,
                             int run_count, const SlurmOptions& options, const std::string& array_override,
                             bool rerun_failed);

// Writes both scripts and submits nothing (--no-submit).
void write_slurm_scripts(const std::filesystem::path& sweep_dir, const std::filesystem::path& inlane_exe,
                         int run_count, const SlurmOptions& options);

}  // namespace inlane::sim
