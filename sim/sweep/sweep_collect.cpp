#include "sim/sweep/sweep_collect.hpp"

#include <fstream>
#include <iostream>
#include <map>

#include "sim/io/atomic_file.hpp"
#include "sim/suite/process_pool.hpp"
#include "sim/sweep/runs_csv.hpp"
#include "sim/sweep/sweep_report.hpp"

namespace inlane::sim {

namespace fs = std::filesystem;

std::vector<SweepRow> collect_sweep(const fs::path& sweep_dir, const fs::path& plot_script) {
  const auto rows = read_sweep_rows(sweep_dir, read_runs_csv(sweep_dir / "runs.csv"));
  write_file_atomically(sweep_dir / "summary.csv", sweep_summary_csv(rows));
  write_file_atomically(sweep_dir / "report.md", sweep_report_markdown(rows));
  if (!plot_script.empty()) {
    ProcessJob job;
    job.argv = {"/usr/bin/python3", plot_script.string(), sweep_dir.string()};
    job.log = sweep_dir / "plots.log";
    job.timeout_s = 600.0;
    const auto outcome = run_processes({job}, 1);
    if (outcome.empty() || outcome[0].exit_code != 0)
      std::cerr << "inlane sweep: plotting failed, see " << job.log.string() << '\n';
  }
  return rows;
}

int print_sweep_status(const fs::path& sweep_dir, const std::vector<SweepRow>& rows, std::ostream& out) {
  std::map<RunStatus, int> counts;
  for (const auto& row : rows) ++counts[row.state.status];
  out << sweep_dir.string() << ": " << rows.size() << " runs: " << counts[RunStatus::kComplete] << " complete, "
      << counts[RunStatus::kFailed] << " failed, " << counts[RunStatus::kStarted] << " started, "
      << counts[RunStatus::kPending] << " pending\n";
  for (const RunStatus shown : {RunStatus::kFailed, RunStatus::kStarted}) {
    if (counts[shown] == 0) continue;
    out << (shown == RunStatus::kFailed ? "failed (--rerun-failed runs them again):\n"
                                        : "started, not finished (running now, or their engine was stopped):\n");
    for (const auto& row : rows)
      if (row.state.status == shown)
        out << "  " << row.run.index << ' ' << row.run.scenario << ' ' << row.run.label() << " seed " << row.run.seed
            << " (" << row.run.run_dir << "): " << row.state.reason << '\n';
  }
  std::ifstream jobs(sweep_dir / "slurm" / "jobs.txt");
  std::string line, last;
  while (std::getline(jobs, line)) last = line;
  if (!last.empty()) out << "last Slurm submission: " << last << " (squeue -j <id> shows them)\n";
  if (counts[RunStatus::kComplete] == static_cast<int>(rows.size())) return 0;
  return counts[RunStatus::kPending] + counts[RunStatus::kStarted] > 0 ? 4 : 3;
}

}  // namespace inlane::sim
