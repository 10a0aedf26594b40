#include "sim/sweep/local_engine.hpp"

#include <signal.h>

#include <array>
#include <iomanip>
#include <iostream>

#include "sim/suite/process_pool.hpp"
#include "sim/sweep/run_state.hpp"

namespace inlane::sim {
namespace {

// The pool kills its children on these signals, reports them as finished (exit 128 + 9,
// or 128 + 15 when Slurm's SIGTERM reached them first) and raises the signal again once
// its own handlers are gone: this catches it there.
volatile sig_atomic_t g_interrupted = 0;
void note_interrupt(int signal) { g_interrupted = signal; }

class InterruptCatcher {
 public:
  InterruptCatcher() {
    g_interrupted = 0;
    struct sigaction action {};
    action.sa_handler = note_interrupt;
    sigemptyset(&action.sa_mask);
    for (size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &action, &saved_[i]);
  }
  ~InterruptCatcher() {
    for (size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &saved_[i], nullptr);
  }
  int signal() const { return g_interrupted; }

 private:
  static constexpr std::array<int, 3> kSignals = {SIGINT, SIGTERM, SIGHUP};
  std::array<struct sigaction, 3> saved_{};
};

constexpr int kSignalExit = 128;  // exit codes above it: ended by signal (code - 128)

}  // namespace

EngineTally run_local(const std::filesystem::path& sweep_dir, const std::vector<SweepRun>& runs,
                      const std::vector<size_t>& chosen, const LocalEngineOptions& options) {
  std::vector<ProcessJob> jobs;
  for (const size_t i : chosen) {
    clear_run(sweep_dir, runs[i]);  // before any child starts: nothing of an old attempt counts
    jobs.push_back(run_job(sweep_dir, runs[i], options.run_timeout_s));
  }
  EngineTally tally;
  std::vector<size_t> killed;  // ended by a signal, not by their timeout: maybe the interrupt's
  const InterruptCatcher interrupts;
  const auto on_start = [&](size_t job) {
    mark_run_started(sweep_dir, runs[chosen[job]]);
    ++tally.started;
  };
  const auto on_finish = [&](size_t job, const ProcessOutcome& outcome) {
    const SweepRun& run = runs[chosen[job]];
    record_run_outcome(sweep_dir, run, outcome, options.run_timeout_s);
    if (outcome.exit_code > kSignalExit && !outcome.timed_out) killed.push_back(chosen[job]);
    const RunState state = read_run_state(sweep_dir, run);
    const bool complete = state.status == RunStatus::kComplete;
    ++(complete ? tally.complete : tally.failed);
    std::cerr << "[" << tally.complete + tally.failed << "/" << jobs.size() << "] " << run.scenario << ' '
              << run.label() << " seed " << run.seed << ": " << (complete ? "complete" : "FAILED, " + state.reason)
              << " (" << std::fixed << std::setprecision(1) << outcome.wall_s << " s)\n"
              << std::defaultfloat;
  };
  run_processes(jobs, options.jobs, on_start, on_finish);
  tally.interrupted_by = interrupts.signal();
  if (tally.interrupted_by != 0) {
    for (const size_t i : killed) clear_run(sweep_dir, runs[i]);  // pending again
    tally.failed -= static_cast<int>(killed.size());
    std::cerr << "inlane sweep: interrupted (signal " << tally.interrupted_by << "); " << killed.size()
              << " killed runs are pending again: start the sweep again to go on\n";
  }
  return tally;
}

}  // namespace inlane::sim
