// sim/sweep: where runs stand (resume, skip, rerun), the local engine on stand-in
// commands, the Slurm scripts, and summary.csv / report.md from run folders.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/sweep/local_engine.hpp"
#include "sim/sweep/run_state.hpp"
#include "sim/sweep/slurm_engine.hpp"
#include "sim/sweep/sweep_driver.hpp"
#include "sim/sweep/sweep_report.hpp"
#include "sim/sweep/sweep_summary.hpp"
#include "sim/sweep/runs_csv.hpp"

namespace inlane::sim {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A run whose "simulation" is a shell line: it writes the summary.json a real run would.
SweepRun shell_run(int index, const std::string& label_seed, const std::string& script, int seed = 1,
                   const std::string& controller = "planner", const std::string& preset = "comfort") {
  SweepRun run;
  run.index = index;
  run.scenario = "uturn";
  run.controller = controller;
  run.preset = preset;
  run.seed = seed;
  run.run_dir = "runs/uturn/" + label_seed;
  run.argv = {"/bin/sh", "-c", script};
  return run;
}

class SweepDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("inlane_sweep_engine_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string summary_cmd(const std::string& run_dir, const std::string& json) {
    return "printf '%s\\n' '" + json + "' > '" + (dir_ / run_dir / "summary.json").string() + "'";
  }
  fs::path dir_;
};

TEST_F(SweepDirTest, StatesFollowTheOutcomeAndTheSummary) {
  SweepRun run = shell_run(0, "seed-1", "true");
  EXPECT_EQ(read_run_state(dir_, run).status, RunStatus::kPending);
  clear_run(dir_, run);
  mark_run_started(dir_, run);
  EXPECT_EQ(read_run_state(dir_, run).status, RunStatus::kStarted);
  std::ofstream(dir_ / run.run_dir / "summary.json") << R"({"complete": true, "travel_time_s": 10})";
  ProcessOutcome ok;
  ok.exit_code = 0;
  record_run_outcome(dir_, run, ok, 60);
  EXPECT_EQ(read_run_state(dir_, run).status, RunStatus::kComplete);
  // The same folder under another command (the sweep's options changed) is not this run's.
  SweepRun changed = run;
  changed.argv.back() = "true --end 30";
  EXPECT_EQ(read_run_state(dir_, changed).status, RunStatus::kPending);
  // Exit 0 with an incomplete summary, a non-zero exit, a timeout: failed, with the reason.
  std::ofstream(dir_ / run.run_dir / "summary.json") << R"({"complete": false, "reason": "ego never departed"})";
  EXPECT_EQ(read_run_state(dir_, run).status, RunStatus::kFailed);
  std::ofstream(dir_ / run.run_dir / "sim.log") << "loading\ninlane sim: routes/x.sumocfg: cannot open\n\n";
  ProcessOutcome bad;
  bad.exit_code = 2;
  record_run_outcome(dir_, run, bad, 60);
  EXPECT_EQ(read_run_state(dir_, run).reason, "exit 2: inlane sim: routes/x.sumocfg: cannot open");
  ProcessOutcome slow;
  slow.exit_code = 137;
  slow.timed_out = true;
  record_run_outcome(dir_, run, slow, 60);
  EXPECT_EQ(read_run_state(dir_, run).reason, "killed after its timeout (60 s)");
  clear_run(dir_, run);
  EXPECT_FALSE(fs::exists(dir_ / run.run_dir / "summary.json"));
  EXPECT_EQ(read_run_state(dir_, run).status, RunStatus::kPending);
}

TEST(SelectRuns, RestartSkipsCompleteAndFailedRerunFailedTakesOnlyFailed) {
  std::vector<RunState> states(5);
  states[0].status = RunStatus::kComplete;
  states[1].status = RunStatus::kFailed;
  states[2].status = RunStatus::kPending;
  states[3].status = RunStatus::kStarted;  // its engine was interrupted
  states[4].status = RunStatus::kFailed;
  EXPECT_EQ(select_runs(states, RunSelection::kNotStarted), (std::vector<size_t>{2, 3}));
  EXPECT_EQ(select_runs(states, RunSelection::kFailed), (std::vector<size_t>{1, 4}));
}

// The local engine end to end on stand-in commands: one completes, one fails, one times
// out; started again it runs nothing; --rerun-failed runs only the two failures.
TEST_F(SweepDirTest, LocalEngineRecordsOutcomesAndResumes) {
  std::vector<SweepRun> runs = {
      shell_run(0, "ok/seed-1", ""), shell_run(1, "bad/seed-1", "echo 'no such net' >&2; exit 1"),
      shell_run(2, "slow/seed-1", "sleep 30"), shell_run(3, "count/seed-1", "")};
  runs[0].argv[2] = summary_cmd(runs[0].run_dir, R"({"complete": true})");
  // Counts its own starts, so that a second start would show.
  runs[3].argv[2] = "echo x >> '" + (dir_ / "count_starts").string() + "'; " + summary_cmd(runs[3].run_dir, R"({"complete": true})");
  LocalEngineOptions options;
  options.jobs = 2;
  options.run_timeout_s = 1.0;
  const auto first = run_local(dir_, runs, select_runs(read_run_states(dir_, runs), RunSelection::kNotStarted), options);
  EXPECT_EQ(first.complete, 2);
  EXPECT_EQ(first.failed, 2);
  const auto states = read_run_states(dir_, runs);
  EXPECT_EQ(states[0].status, RunStatus::kComplete);
  EXPECT_EQ(states[1].reason, "exit 1: no such net");
  EXPECT_EQ(states[2].reason, "killed after its timeout (1 s)");
  EXPECT_EQ(states[3].status, RunStatus::kComplete);
  // Started again: nothing left to run. --rerun-failed: the two failures only.
  EXPECT_TRUE(select_runs(states, RunSelection::kNotStarted).empty());
  const auto failed = select_runs(states, RunSelection::kFailed);
  EXPECT_EQ(failed, (std::vector<size_t>{1, 2}));
  runs[1].argv[2] = summary_cmd(runs[1].run_dir, R"({"complete": true})");  // "fixed"; a new command...
  EXPECT_EQ(read_run_state(dir_, runs[1]).status, RunStatus::kPending);       // ...is a new run
  runs[1].argv[2] = "echo 'no such net' >&2; exit 1";
  const auto again = run_local(dir_, runs, failed, options);
  EXPECT_EQ(again.started, 2);
  EXPECT_EQ(again.failed, 2);
  EXPECT_EQ(read_run_state(dir_, runs[0]).status, RunStatus::kComplete);
  EXPECT_EQ(read_text(dir_ / "count_starts"), "x\n");  // the complete runs were not run again
}

TEST_F(SweepDirTest, SlurmTaskRunsItsChunkOnly) {
  std::vector<SweepRun> runs;
  for (int i = 0; i < 5; ++i) {
    runs.push_back(shell_run(i, "seed-" + std::to_string(i), "", i));
    runs.back().argv[2] = summary_cmd(runs.back().run_dir, R"({"complete": true})");
  }
  write_runs_csv(dir_ / "runs.csv", runs);
  EXPECT_EQ(run_slurm_task(dir_, 1, 2, 10.0, RunSelection::kNotStarted), 0);  // rows 2 and 3
  const auto states = read_run_states(dir_, runs);
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(states[i].status, i == 2 || i == 3 ? RunStatus::kComplete : RunStatus::kPending) << i;
  EXPECT_EQ(run_slurm_task(dir_, 2, 2, 10.0, RunSelection::kNotStarted), 0);  // the short last chunk: row 4
  EXPECT_EQ(read_run_state(dir_, runs[4]).status, RunStatus::kComplete);
  EXPECT_THROW(run_slurm_task(dir_, 3, 2, 10.0, RunSelection::kNotStarted), std::invalid_argument);
}

TEST(SlurmScripts, ArrayChunksAndOptions) {
  EXPECT_EQ(slurm_task_count(40, 1), 40);
  EXPECT_EQ(slurm_task_count(40, 3), 14);
  EXPECT_EQ(slurm_array_spec({0, 1, 2, 3}, 0), "0-3");
  EXPECT_EQ(slurm_array_spec({0, 1, 2, 3}, 2), "0-3%2");
  EXPECT_EQ(slurm_array_spec({1, 3}, 0), "1,3");
  EXPECT_EQ(slurm_array_spec({0, 4, 5, 6, 9}, 3), "0,4-6,9%3");
  SlurmOptions options;
  options.chunk = 3;
  options.max_running = 8;
  options.partition = "short";
  options.time = "0:30:00";
  options.mem = "2G";
  options.cpus_per_task = 2;
  options.run_timeout_s = 600;
  const std::string text = sweep_sbatch_text("/scratch/sw", "/opt/inlane", 40, options);
  EXPECT_EQ(text.rfind("#!/bin/bash\n", 0), 0u);
  for (const char* line :
       {"#SBATCH --array=0-13%8\n", "#SBATCH --cpus-per-task=2\n", "#SBATCH --partition=short\n",
        "#SBATCH --time=0:30:00\n", "#SBATCH --mem=2G\n", "#SBATCH --output=/scratch/sw/slurm/task-%A_%a.out\n",
        "exec /opt/inlane sweep --run-task /scratch/sw --task-id \"$SLURM_ARRAY_TASK_ID\" --chunk 3 --run-timeout 600 \"$@\"\n"})
    EXPECT_NE(text.find(line), std::string::npos) << line << " in\n" << text;
  EXPECT_EQ(text.find("--account"), std::string::npos);  // unset options are left to the cluster
  const std::string collect = collect_sbatch_text("/scratch/sw", "/opt/inlane", options);
  EXPECT_NE(collect.find("exec /opt/inlane sweep --collect /scratch/sw\n"), std::string::npos);
  EXPECT_NE(collect.find("#SBATCH --partition=short\n"), std::string::npos);
  EXPECT_EQ(collect.find("--array"), std::string::npos);
  options.partition = "a b";
  EXPECT_THROW(validate_slurm_options(options), std::invalid_argument);
  options.partition = "";
  options.chunk = 0;
  EXPECT_THROW(validate_slurm_options(options), std::invalid_argument);
}

TEST_F(SweepDirTest, SummaryAndReportFromRunFolders) {
  // Two seeds of planner-comfort with known numbers, one failed seed, one pending.
  std::vector<SweepRun> runs = {shell_run(0, "planner-comfort/seed-1", "true", 1),
                                shell_run(1, "planner-comfort/seed-2", "true", 2),
                                shell_run(2, "planner-comfort/seed-3", "true", 3),
                                shell_run(3, "sumo/seed-1", "true", 1, "sumo", "")};
  const char* summaries[] = {
      R"({"complete": true, "travel_time_s": 20.0, "max_abs_ac": 1.5, "rms_jerk": 0.5, "min_gap_m": null, "collisions": 0, "solve_ms_p99": 3.25, "stalled_s": 0.5})",
      R"({"complete": true, "travel_time_s": 24.0, "max_abs_ac": 1.9, "rms_jerk": 0.7, "min_gap_m": 8.0, "collisions": 0, "solve_ms_p99": 4.75})",
      R"({"complete": false, "reason": "teleported", "travel_time_s": 3.0})"};
  for (int i = 0; i < 3; ++i) {
    clear_run(dir_, runs[i]);
    std::ofstream(dir_ / runs[i].run_dir / "summary.json") << summaries[i];
    ProcessOutcome outcome;
    outcome.exit_code = i == 2 ? 1 : 0;
    record_run_outcome(dir_, runs[i], outcome, 60);
  }
  std::ofstream(dir_ / runs[2].run_dir / "sim.log") << "inlane sim: the ego was teleported at t = 3.0 s, ends\n";
  const auto rows = read_sweep_rows(dir_, runs);
  const std::string csv = sweep_summary_csv(rows);
  std::istringstream lines(csv);
  std::string header, row0, row1, row2, row3;
  std::getline(lines, header);
  std::getline(lines, row0);
  std::getline(lines, row1);
  std::getline(lines, row2);
  std::getline(lines, row3);
  EXPECT_EQ(header.rfind("index,scenario,controller,preset,seed,status,reason,travel_time_s,", 0), 0u) << header;
  EXPECT_NE(header.find(",stalled_s,"), std::string::npos);           // present in one run
  EXPECT_EQ(header.find("max_abs_ac_lane"), std::string::npos);      // in none
  EXPECT_EQ(row0.rfind("0,uturn,planner,comfort,1,complete,,20,", 0), 0u) << row0;
  EXPECT_EQ(row2.rfind("2,uturn,planner,comfort,3,failed,\"exit 1: inlane sim: the ego was teleported at t = 3.0 s, ends\",3,", 0), 0u) << row2;
  EXPECT_EQ(row3.rfind("3,uturn,sumo,,1,pending,,", 0), 0u) << row3;

  const std::string report = sweep_report_markdown(rows);
  // travel time over the two complete seeds: mean 22, sd sqrt(8) = 2.83,
  // CI 22 -/+ 12.7062 * 2.828427 / sqrt(2) = 22 -/+ 25.41.
  EXPECT_NE(report.find("| travel time [s] | planner-comfort | 2 | 22.00 | 2.83 | 20.00 | 24.00 | [-3.41, 47.41] |"),
            std::string::npos) << report;
  EXPECT_NE(report.find("| min gap [m] | planner-comfort | 1 | 8.00 | – | 8.00 | 8.00 | – |"), std::string::npos);
  EXPECT_NE(report.find("| travel time [s] | sumo | 0 | – |"), std::string::npos);
  EXPECT_NE(report.find("stalled [s]"), std::string::npos);
  EXPECT_NE(report.find("4 runs: 2 complete, 1 failed, 0 started and unfinished, 1 pending"), std::string::npos);
  EXPECT_NE(report.find("- 2: uturn planner-comfort seed 3 (runs/uturn/planner-comfort/seed-3): exit 1:"), std::string::npos);
  EXPECT_NE(report.find("![box plots over seeds](plots/uturn.png)"), std::string::npos);
  // Collecting the same folders again gives the same bytes.
  EXPECT_EQ(sweep_summary_csv(read_sweep_rows(dir_, runs)), csv);
  EXPECT_EQ(sweep_report_markdown(read_sweep_rows(dir_, runs)), report);
}

}  // namespace
}  // namespace inlane::sim
