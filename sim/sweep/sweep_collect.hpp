#pragma once
// `inlane sweep --collect DIR` and `--status DIR`: what the runs of DIR/runs.csv left,
// gathered whatever engine ran them and however far they got.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "sim/sweep/sweep_summary.hpp"

namespace inlane::sim {

// Writes DIR/summary.csv and DIR/report.md (atomically), then, when plot_script is not
// empty, runs it with /usr/bin/python3 on DIR (DIR/plots/*.png; its output in
// DIR/plots.log). Returns the rows; a plotting failure is reported on stderr only.
std::vector<SweepRow> collect_sweep(const std::filesystem::path& sweep_dir, const std::filesystem::path& plot_script);

// Counts per status, then each failed run with its reason and each started one with its
// host, and the job ids of the last Slurm submission (DIR/slurm/jobs.txt). Returns 0 when every run is complete, 3 when some failed and none is left to
// run, 4 when some are still pending or started.
int print_sweep_status(const std::filesystem::path& sweep_dir, const std::vector<SweepRow>& rows, std::ostream& out);

}  // namespace inlane::sim
