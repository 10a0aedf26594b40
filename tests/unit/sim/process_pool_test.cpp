// The process pool with real children (/bin/sh scripts): exit codes, signals, timeouts,
// start failures, and how many run at once, observed through files the children write.
#include "sim/suite/process_pool.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

namespace inlane::sim {
namespace {

namespace fs = std::filesystem;

class ProcessPoolTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("inlane_process_pool_test_" + std::to_string(getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  ProcessJob shell(const std::string& script, const std::string& name, double timeout_s = 0.0) const {
    return ProcessJob{{"/bin/sh", "-c", script}, dir_ / (name + ".log"), timeout_s};
  }
  static std::string read(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  fs::path dir_;
};

TEST_F(ProcessPoolTest, OutcomesComeInJobOrderWithTheirExitCodes) {
  // Job 0 ends last: it waits for the file the pool's on_finish writes once jobs 1 and 2
  // have both finished (written at job 2 alone, job 1 could be reaped after job 0 under
  // load). Yet its outcome comes first.
  const fs::path flag = dir_ / "others_finished";
  const std::vector<ProcessJob> jobs = {
      shell("i=0; while [ ! -e " + flag.string() + " ] && [ $i -lt 500 ]; do sleep 0.02; i=$((i+1)); done; exit 3", "a"),
      shell("exit 0", "b"),
      shell("exit 7", "c"),
  };
  std::vector<std::size_t> started, finished;
  const auto outcomes = run_processes(
      jobs, 3, [&](std::size_t i) { started.push_back(i); },
      [&](std::size_t i, const ProcessOutcome& o) {
        finished.push_back(i);
        EXPECT_GE(o.wall_s, 0.0);
        if (finished.size() == 2) std::ofstream(flag) << "done\n";
      });
  ASSERT_EQ(outcomes.size(), 3u);
  EXPECT_EQ(outcomes[0].exit_code, 3);
  EXPECT_EQ(outcomes[1].exit_code, 0);
  EXPECT_EQ(outcomes[2].exit_code, 7);
  for (const auto& o : outcomes) EXPECT_FALSE(o.timed_out);
  EXPECT_EQ(started, (std::vector<std::size_t>{0, 1, 2}));
  ASSERT_EQ(finished.size(), 3u);
  EXPECT_EQ(finished.back(), 0u);
}

TEST_F(ProcessPoolTest, LogHoldsStdoutAndStderrAndStdinIsEmpty) {
  // `read` fails at once on /dev/null; on a terminal it would wait.
  const auto outcomes = run_processes({shell("echo to-out; echo to-err >&2; read line; echo read=$?", "log")}, 1);
  EXPECT_EQ(outcomes[0].exit_code, 0);
  EXPECT_EQ(read(dir_ / "log.log"), "to-out\nto-err\nread=1\n");
}

TEST_F(ProcessPoolTest, AChildKilledByASignalReports128PlusTheSignal) {
  const auto outcomes = run_processes({shell("kill -TERM $$; sleep 5", "term")}, 1);
  EXPECT_EQ(outcomes[0].exit_code, 128 + SIGTERM);
  EXPECT_FALSE(outcomes[0].timed_out);
}

bool process_is_gone(pid_t pid) {
  // Gone, or a zombie nobody reaps (PID 1 of a container may not): either way not running.
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return true;
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');
  return close != std::string::npos && close + 2 < text.size() &&
         (text[close + 2] == 'Z' || text[close + 2] == 'X');
}

TEST_F(ProcessPoolTest, ATimeoutKillsTheChildAndItsChildren) {
  const fs::path pid_file = dir_ / "grandchild.pid";
  const std::vector<ProcessJob> jobs = {
      shell("sleep 60 & echo $! > " + pid_file.string() + "; wait", "slow", 0.5),
      shell("exit 4", "quick", 0.5),
  };
  const auto outcomes = run_processes(jobs, 2);
  EXPECT_TRUE(outcomes[0].timed_out);
  EXPECT_EQ(outcomes[0].exit_code, 128 + SIGKILL);
  EXPECT_GE(outcomes[0].wall_s, 0.5);
  EXPECT_LT(outcomes[0].wall_s, 30.0);
  EXPECT_FALSE(outcomes[1].timed_out);
  EXPECT_EQ(outcomes[1].exit_code, 4);
  const pid_t grandchild = std::stoi(read(pid_file));
  // SIGKILL to the group is delivered before waitpid returns for the leader; the
  // grandchild's exit may lag a moment.
  for (int i = 0; i < 200 && !process_is_gone(grandchild); ++i) usleep(10000);
  EXPECT_TRUE(process_is_gone(grandchild)) << "sleep 60 (pid " << grandchild << ") survived the timeout";
}

TEST_F(ProcessPoolTest, SigtermToThePoolEndsItAndItsChildren) {
  // A pool in a forked process runs `sleep 60`; SIGTERM to the pool (a Ctrl-C alike)
  // must end the pool by that signal and take the child along, though the child leads
  // its own process group.
  const fs::path pid_file = dir_ / "child.pid";
  const pid_t pool = fork();
  ASSERT_GE(pool, 0);
  if (pool == 0) {
    run_processes({shell("echo $$ > " + pid_file.string() + ".tmp; mv " + pid_file.string() + ".tmp " +
                             pid_file.string() + "; exec sleep 60",
                         "sleepy")},
                  1);
    _exit(0);
  }
  for (int i = 0; i < 1000 && !fs::exists(pid_file); ++i) usleep(10000);
  ASSERT_TRUE(fs::exists(pid_file));
  const pid_t child = std::stoi(read(pid_file));
  kill(pool, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(pool, &status, 0), pool);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  for (int i = 0; i < 200 && !process_is_gone(child); ++i) usleep(10000);
  EXPECT_TRUE(process_is_gone(child)) << "sleep 60 (pid " << child << ") outlived its pool";
}

TEST_F(ProcessPoolTest, AMissingExecutableGivesMinusOneAndSaysSoInItsLog) {
  const std::vector<ProcessJob> jobs = {
      ProcessJob{{(dir_ / "no-such-program").string()}, dir_ / "missing.log", 0.0},
      ProcessJob{{}, dir_ / "empty.log", 0.0},
      shell("exit 0", "after"),
  };
  std::size_t finished = 0;
  const auto outcomes = run_processes(jobs, 1, {}, [&](std::size_t, const ProcessOutcome&) { ++finished; });
  EXPECT_EQ(outcomes[0].exit_code, -1);
  EXPECT_FALSE(outcomes[0].timed_out);
  EXPECT_EQ(outcomes[1].exit_code, -1);
  EXPECT_EQ(outcomes[2].exit_code, 0);
  EXPECT_EQ(finished, 3u);
  EXPECT_NE(read(dir_ / "missing.log").find("no-such-program"), std::string::npos);
}

// Each child marks itself running (a file in running/), counts the marks, stays a
// moment and unmarks: no count may exceed `parallel`.
std::vector<ProcessJob> counting_jobs(const fs::path& dir, int count) {
  const fs::path running = dir / "running";
  fs::create_directories(running);
  std::vector<ProcessJob> jobs;
  for (int i = 0; i < count; ++i) {
    const std::string mark = (running / std::to_string(i)).string();
    const std::string seen = (dir / ("seen_" + std::to_string(i))).string();
    jobs.push_back(ProcessJob{{"/bin/sh", "-c",
                               "touch " + mark + "; ls " + running.string() + " | wc -l > " + seen +
                                   "; sleep 0.2; ls " + running.string() + " | wc -l >> " + seen + "; rm " + mark},
                              dir / ("job_" + std::to_string(i) + ".log"), 0.0});
  }
  return jobs;
}

int most_seen_running(const fs::path& dir, int count) {
  int most = 0;
  for (int i = 0; i < count; ++i) {
    std::ifstream in(dir / ("seen_" + std::to_string(i)));
    for (int n = 0; in >> n;) most = std::max(most, n);
  }
  return most;
}

TEST_F(ProcessPoolTest, AtMostParallelRunAtOnce) {
  constexpr int kJobs = 8;
  for (int parallel : {1, 3}) {
    const fs::path dir = dir_ / std::to_string(parallel);
    int running = 0, most_running = 0;
    const auto outcomes = run_processes(
        counting_jobs(dir, kJobs), parallel, [&](std::size_t) { most_running = std::max(most_running, ++running); },
        [&](std::size_t, const ProcessOutcome&) { --running; });
    for (const auto& o : outcomes) EXPECT_EQ(o.exit_code, 0);
    EXPECT_LE(most_seen_running(dir, kJobs), parallel) << "parallel " << parallel;
    EXPECT_EQ(most_running, parallel);
    EXPECT_EQ(running, 0);
  }
}

TEST_F(ProcessPoolTest, ParallelJobsDoRunTogether) {
  // Two children that each wait for the other's file: they finish only when both run at
  // once (a serial pool would leave the first waiting until its 10 s give-up).
  const std::string a = (dir_ / "a").string(), b = (dir_ / "b").string();
  auto meet = [&](const std::string& mine, const std::string& other, const std::string& name) {
    return shell("touch " + mine + "; i=0; while [ ! -e " + other + " ]; do i=$((i+1)); [ $i -gt 500 ] && exit 9; sleep 0.02; done",
                 name);
  };
  const auto outcomes = run_processes({meet(a, b, "a"), meet(b, a, "b")}, 2);
  EXPECT_EQ(outcomes[0].exit_code, 0);
  EXPECT_EQ(outcomes[1].exit_code, 0);
}

TEST_F(ProcessPoolTest, ParallelBelowOneIsRejected) {
  EXPECT_THROW(run_processes({shell("exit 0", "x")}, 0), std::invalid_argument);
}

TEST_F(ProcessPoolTest, NoJobsIsNoWork) { EXPECT_TRUE(run_processes({}, 2).empty()); }

}  // namespace
}  // namespace inlane::sim
