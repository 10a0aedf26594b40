#include "sim/sweep/run_state.hpp"

#include <unistd.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "sim/io/atomic_file.hpp"
#include "sim/sweep/shell_words.hpp"

namespace inlane::sim {
namespace {

namespace fs = std::filesystem;

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    nlohmann::json j;
    in >> j;
    return j.is_object() ? j : nlohmann::json(nullptr);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

// The last non-empty line a failed run printed: its one-line reason.
std::string last_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) last = line;
  }
  return last.substr(0, 300);
}

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

std::string failure_reason(const fs::path& dir, const nlohmann::json& outcome, const nlohmann::json& summary) {
  if (outcome.value("timed_out", false)) {
    const double timeout_s = outcome.value("timeout_s", 0.0);
    return "killed after its timeout (" + std::to_string(static_cast<long>(std::lround(timeout_s))) + " s)";
  }
  const int exit_code = outcome.value("exit_code", -1);
  std::string why = last_line(dir / "sim.log");
  if (why.empty() && summary.is_object() && summary.value("reason", std::string()) != "")
    why = summary.value("reason", std::string());
  if (exit_code == -1) return "could not start " + why;
  if (exit_code == 0) return "exit 0 but summary.json does not say complete" + (why.empty() ? "" : ": " + why);
  return "exit " + std::to_string(exit_code) + (why.empty() ? "" : ": " + why);
}

}  // namespace

const char* status_name(RunStatus status) {
  switch (status) {
    case RunStatus::kPending: return "pending";
    case RunStatus::kStarted: return "started";
    case RunStatus::kComplete: return "complete";
    case RunStatus::kFailed: return "failed";
  }
  return "pending";
}

RunState read_run_state(const fs::path& sweep_dir, const SweepRun& run) {
  const fs::path dir = sweep_dir / run.run_dir;
  const nlohmann::json outcome = read_json(dir / "outcome.json");
  RunState state;
  if (!outcome.is_object() || outcome.value("command", std::string()) != shell_join(run.argv)) return state;
  if (outcome.value("state", std::string()) != "finished") {
    state.status = RunStatus::kStarted;
    state.reason = "on " + outcome.value("host", std::string("unknown"));
    return state;
  }
  const nlohmann::json summary = read_json(dir / "summary.json");
  const bool complete = summary.is_object() && summary.value("complete", false) == true;
  if (outcome.value("exit_code", -1) == 0 && complete && !outcome.value("timed_out", false)) {
    state.status = RunStatus::kComplete;
    return state;
  }
  state.status = RunStatus::kFailed;
  state.reason = failure_reason(dir, outcome, summary);
  return state;
}

std::vector<RunState> read_run_states(const fs::path& sweep_dir, const std::vector<SweepRun>& runs) {
  std::vector<RunState> states;
  states.reserve(runs.size());
  for (const auto& run : runs) states.push_back(read_run_state(sweep_dir, run));
  return states;
}

void clear_run(const fs::path& sweep_dir, const SweepRun& run) {
  const fs::path dir = sweep_dir / run.run_dir;
  fs::create_directories(dir);
  std::error_code ignored;
  fs::remove(dir / "summary.json", ignored);
  fs::remove(dir / "outcome.json", ignored);
}

void mark_run_started(const fs::path& sweep_dir, const SweepRun& run) {
  const nlohmann::json j = {{"state", "started"}, {"command", shell_join(run.argv)}, {"host", host_name()}};
  write_file_atomically(sweep_dir / run.run_dir / "outcome.json", j.dump(2) + "\n");
}

void record_run_outcome(const fs::path& sweep_dir, const SweepRun& run, const ProcessOutcome& outcome,
                        double timeout_s) {
  nlohmann::json j = {{"state", "finished"},      {"command", shell_join(run.argv)},
                      {"host", host_name()},      {"exit_code", outcome.exit_code},
                      {"timed_out", outcome.timed_out}, {"timeout_s", timeout_s},
                      {"wall_s", std::isfinite(outcome.wall_s) ? outcome.wall_s : 0.0}};
  write_file_atomically(sweep_dir / run.run_dir / "outcome.json", j.dump(2) + "\n");
}

ProcessJob run_job(const fs::path& sweep_dir, const SweepRun& run, double timeout_s) {
  ProcessJob job;
  job.argv = run.argv;
  job.log = sweep_dir / run.run_dir / "sim.log";
  job.timeout_s = timeout_s;
  return job;
}

std::vector<size_t> select_runs(const std::vector<RunState>& states, RunSelection selection) {
  std::vector<size_t> chosen;
  for (size_t i = 0; i < states.size(); ++i) {
    const RunStatus s = states[i].status;
    const bool wanted = selection == RunSelection::kFailed
                            ? s == RunStatus::kFailed
                            : s == RunStatus::kPending || s == RunStatus::kStarted;
    if (wanted) chosen.push_back(i);
  }
  return chosen;
}

}  // namespace inlane::sim
