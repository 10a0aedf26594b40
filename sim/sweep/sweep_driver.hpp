#pragma once
// What `inlane sweep` does once its plan is in DIR/runs.csv: run the chosen runs with the
// local engine and collect, or hand them to Slurm; and the Slurm task's side of it.
#include <filesystem>
#include <string>
#include <vector>

#include "sim/sweep/local_engine.hpp"
#include "sim/sweep/run_state.hpp"
#include "sim/sweep/slurm_engine.hpp"
#include "sim/sweep/sweep_plan.hpp"

namespace inlane::sim {

enum class SweepEngine { kLocal, kSlurm };

struct SweepSettings {
  std::filesystem::path sweep_dir;    // absolute
  std::filesystem::path inlane_exe;   // absolute
  std::filesystem::path plot_script;  // tools/sweep_plots.py; empty: no plots
  SweepEngine engine = SweepEngine::kLocal;
  RunSelection selection = RunSelection::kNotStarted;
  LocalEngineOptions local;
  SlurmOptions slurm;       // slurm.run_timeout_s is local.run_timeout_s
  bool submit = true;       // false: write the Slurm scripts only (--no-submit)
};

// Exit status: local 0 when every run of the sweep is complete, 3 when some are not;
// slurm 0 once submitted (or written). Throws SlurmUnavailable without sbatch.
int execute_sweep(const SweepSettings& settings, const std::vector<SweepRun>& runs);

// One Slurm array task: runs.csv rows [task_id * chunk, (task_id + 1) * chunk) that the
// selection picks, one after another. 0 when they all completed, 1 otherwise.
int run_slurm_task(const std::filesystem::path& sweep_dir, int task_id, int chunk, double run_timeout_s,
                   RunSelection selection);

}  // namespace inlane::sim
