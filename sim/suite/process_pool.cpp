#include "sim/suite/process_pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace inlane::sim {
namespace {

using Clock = std::chrono::steady_clock;

// How long the pool sleeps between waitpid polls: short next to any run, long enough
// that a pool of idle waits costs no measurable CPU.
constexpr auto kPollInterval = std::chrono::milliseconds(10);

struct Running {
  std::size_t index = 0;
  pid_t pid = 0;  // also the child's process group (it leads its own)
  Clock::time_point started;
};

// Ctrl-C or a kill of the pool's process: the children lead their own process groups
// (so that a timeout kills their children too), hence the terminal's SIGINT does not
// reach them; the pool passes it on.
volatile sig_atomic_t g_signal = 0;
void note_signal(int signal) { g_signal = signal; }

class SignalForwarding {
 public:
  SignalForwarding() {
    g_signal = 0;
    struct sigaction action {};
    action.sa_handler = note_signal;
    sigemptyset(&action.sa_mask);
    for (std::size_t i = 0; i < kSignals.size(); ++i) {
      sigaction(kSignals[i], nullptr, &saved_[i]);
      // An ignored signal stays ignored (a shell's background job ignores SIGINT).
      if (saved_[i].sa_handler != SIG_IGN) sigaction(kSignals[i], &action, nullptr);
    }
  }
  ~SignalForwarding() { restore(); }
  void restore() {
    for (std::size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &saved_[i], nullptr);
  }

 private:
  static constexpr std::array<int, 3> kSignals = {SIGINT, SIGTERM, SIGHUP};
  std::array<struct sigaction, 3> saved_{};
};

// Starts argv in a process group of its own; 0 and errno-style code on failure.
int spawn(const ProcessJob& job, pid_t& pid) {
  if (job.argv.empty()) return EINVAL;
  std::vector<char*> raw;
  for (const auto& a : job.argv) raw.push_back(const_cast<char*>(a.c_str()));
  raw.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, job.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setpgroup(&attributes, 0);
  // (exec resets the pool's own signal handlers to the default; ignored signals stay ignored.)
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  const int error = posix_spawn(&pid, raw[0], &actions, &attributes, raw.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  return error;
}

// A job that could not start says why in its log (when the log itself can be written).
void log_start_failure(const ProcessJob& job, int error) {
  std::ofstream log(job.log, std::ios::trunc);
  log << "cannot start " << (job.argv.empty() ? std::string("(empty command)") : job.argv[0]) << ": "
      << std::strerror(error) << '\n';
}

// waitpid, retried when a signal (the pool's own Ctrl-C handler) interrupts it.
pid_t wait_for(pid_t pid, int* status, int flags) {
  pid_t done = 0;
  do {
    done = waitpid(pid, status, flags);
  } while (done == -1 && errno == EINTR);
  return done;
}

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

std::vector<ProcessOutcome> run_processes(
    const std::vector<ProcessJob>& jobs, int parallel, const std::function<void(std::size_t index)>& on_start,
    const std::function<void(std::size_t index, const ProcessOutcome& outcome)>& on_finish) {
  if (parallel < 1) throw std::invalid_argument("run_processes: parallel must be >= 1");
  std::vector<ProcessOutcome> outcomes(jobs.size());
  std::vector<Running> running;
  SignalForwarding forwarding;
  // Whatever ends this function early (a callback's exception, a signal) takes the
  // children with it: nothing is left running unseen.
  struct KillRunning {
    std::vector<Running>& running;
    ~KillRunning() {
      for (const auto& r : running) kill(-r.pid, SIGKILL);
      for (const auto& r : running) wait_for(r.pid, nullptr, 0);
    }
  } kill_running{running};

  auto finish = [&](std::size_t index, const ProcessOutcome& outcome) {
    outcomes[index] = outcome;
    if (on_finish) on_finish(index, outcome);
  };
  std::size_t next = 0;
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && running.size() < static_cast<std::size_t>(parallel)) {
      const std::size_t index = next++;
      if (on_start) on_start(index);
      pid_t pid = 0;
      const auto started = Clock::now();
      if (const int error = spawn(jobs[index], pid); error != 0) {
        log_start_failure(jobs[index], error);
        finish(index, ProcessOutcome{});
        continue;
      }
      running.push_back({index, pid, started});
    }
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      const ProcessJob& job = jobs[it->index];
      int status = 0;
      ProcessOutcome outcome;
      pid_t done = wait_for(it->pid, &status, WNOHANG);
      if (done == 0 && job.timeout_s > 0 && seconds_since(it->started) > job.timeout_s) {
        kill(-it->pid, SIGKILL);  // the group: SUMO or a shell's children go too
        done = wait_for(it->pid, &status, 0);
        outcome.timed_out = true;
      }
      if (done == 0) {
        ++it;
        continue;
      }
      outcome.exit_code = done == it->pid ? exit_code_of(status) : -1;
      outcome.wall_s = seconds_since(it->started);
      const std::size_t index = it->index;
      it = running.erase(it);
      reaped = true;
      finish(index, outcome);
    }
    if (g_signal != 0) {
      // Stop: no new job starts, the running ones are killed (and reported so).
      const int signal = g_signal;
      for (const auto& r : running) kill(-r.pid, SIGKILL);
      for (const auto& r : running) {
        int status = 0;
        ProcessOutcome outcome;
        outcome.exit_code = wait_for(r.pid, &status, 0) == r.pid ? exit_code_of(status) : -1;
        outcome.wall_s = seconds_since(r.started);
        finish(r.index, outcome);
      }
      running.clear();
      forwarding.restore();
      raise(signal);  // the caller's disposition: by default the pool's process ends here
      return outcomes;  // the caller handles the signal: jobs never started stay at -1
    }
    if (!reaped && !running.empty()) std::this_thread::sleep_for(kPollInterval);
  }
  return outcomes;
}

}  // namespace inlane::sim
