#include "sim/sweep/sweep_driver.hpp"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "sim/sweep/runs_csv.hpp"
#include "sim/sweep/sweep_collect.hpp"

namespace inlane::sim {
namespace {

namespace fs = std::filesystem;

void say_plan(const SweepSettings& settings, const std::vector<SweepRun>& runs, const std::vector<RunState>& states,
              size_t chosen) {
  int complete = 0, failed = 0;
  for (const auto& s : states) {
    complete += s.status == RunStatus::kComplete;
    failed += s.status == RunStatus::kFailed;
  }
  std::cerr << "inlane sweep: " << runs.size() << " runs in " << (settings.sweep_dir / "runs.csv").string() << "; "
            << chosen << " to run";
  if (complete > 0) std::cerr << ", " << complete << " complete (skipped)";
  if (failed > 0 && settings.selection == RunSelection::kNotStarted)
    std::cerr << ", " << failed << " failed (skipped: --rerun-failed runs them)";
  std::cerr << '\n';
}

int run_locally(const SweepSettings& settings, const std::vector<SweepRun>& runs, const std::vector<size_t>& chosen) {
  if (!chosen.empty())
    std::cerr << "inlane sweep: local engine, " << std::min<size_t>(settings.local.jobs, chosen.size()) << " at once\n";
  const EngineTally tally = run_local(settings.sweep_dir, runs, chosen, settings.local);
  if (tally.interrupted_by != 0) return 128 + tally.interrupted_by;
  const auto rows = collect_sweep(settings.sweep_dir, settings.plot_script);
  const auto complete = std::count_if(rows.begin(), rows.end(), [](const SweepRow& r) { return r.state.status == RunStatus::kComplete; });
  std::cerr << "inlane sweep: " << complete << " of " << rows.size() << " runs complete; report: "
            << (settings.sweep_dir / "report.md").string() << '\n';
  return complete == static_cast<long>(rows.size()) ? 0 : 3;
}

int hand_to_slurm(const SweepSettings& settings, const std::vector<SweepRun>& runs, const std::vector<size_t>& chosen) {
  const int chunk = settings.slurm.chunk;
  const int tasks = slurm_task_count(static_cast<int>(runs.size()), chunk);
  if (!settings.submit) {
    write_slurm_scripts(settings.sweep_dir, settings.inlane_exe, static_cast<int>(runs.size()), settings.slurm);
    std::cout << "wrote " << (settings.sweep_dir / "sweep.sbatch").string() << " (" << tasks << " array tasks) and "
              << (settings.sweep_dir / "collect.sbatch").string() << "; submit with:\n"
              << "  id=$(sbatch --parsable " << (settings.sweep_dir / "sweep.sbatch").string() << ")\n"
              << "  sbatch --dependency=afterany:$id " << (settings.sweep_dir / "collect.sbatch").string() << '\n';
    return 0;
  }
  if (chosen.empty()) {
    std::cerr << "inlane sweep: nothing to submit; collecting\n";
    collect_sweep(settings.sweep_dir, settings.plot_script);
    return 0;
  }
  std::vector<int> task_ids;
  for (const size_t i : chosen)
    if (task_ids.empty() || task_ids.back() != static_cast<int>(i) / chunk) task_ids.push_back(static_cast<int>(i) / chunk);
  const std::string array = static_cast<int>(task_ids.size()) == tasks && settings.selection == RunSelection::kNotStarted
                                ? ""
                                : slurm_array_spec(task_ids, settings.slurm.max_running);
  const auto submission = submit_sweep(settings.sweep_dir, settings.inlane_exe, static_cast<int>(runs.size()),
                                       settings.slurm, array, settings.selection == RunSelection::kFailed);
  std::ofstream(settings.sweep_dir / "slurm" / "jobs.txt", std::ios::app)
      << "array " << submission.array_job_id << " collect " << submission.collect_job_id << '\n';
  std::cout << "submitted array job " << submission.array_job_id << " (" << task_ids.size() << " of " << tasks
            << " tasks, " << chunk << " run(s) each) and collect job " << submission.collect_job_id << " (after it)\n"
            << "  progress: inlane sweep --status " << settings.sweep_dir.string() << '\n';
  return 0;
}

}  // namespace

int execute_sweep(const SweepSettings& settings, const std::vector<SweepRun>& runs) {
  const auto states = read_run_states(settings.sweep_dir, runs);
  const auto chosen = select_runs(states, settings.selection);
  say_plan(settings, runs, states, chosen.size());
  return settings.engine == SweepEngine::kLocal ? run_locally(settings, runs, chosen)
                                                : hand_to_slurm(settings, runs, chosen);
}

int run_slurm_task(const fs::path& sweep_dir, int task_id, int chunk, double run_timeout_s, RunSelection selection) {
  const auto runs = read_runs_csv(sweep_dir / "runs.csv");
  const int first = task_id * chunk;
  if (task_id < 0 || chunk < 1 || first >= static_cast<int>(runs.size()))
    throw std::invalid_argument("--task-id: " + std::to_string(task_id) + " with --chunk " + std::to_string(chunk) +
                                " is past the " + std::to_string(runs.size()) + " runs of runs.csv");
  const int last = std::min<int>(first + chunk, static_cast<int>(runs.size()));
  std::vector<RunState> states;
  for (int i = first; i < last; ++i) states.push_back(read_run_state(sweep_dir, runs[i]));
  std::vector<size_t> chosen;
  for (const size_t k : select_runs(states, selection)) chosen.push_back(first + k);
  std::cerr << "inlane sweep: task " << task_id << ": runs " << first << "-" << last - 1 << " of runs.csv, "
            << chosen.size() << " to run\n";
  LocalEngineOptions options;
  options.jobs = 1;
  options.run_timeout_s = run_timeout_s;
  const EngineTally tally = run_local(sweep_dir, runs, chosen, options);
  return tally.failed == 0 && tally.interrupted_by == 0 ? 0 : 1;
}

}  // namespace inlane::sim
