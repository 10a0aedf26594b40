#include "sim/suite.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace inlane::sim {
namespace {

namespace fs = std::filesystem;

std::vector<SuiteRun> plan_runs(const SuiteOptions& options, const std::vector<std::string>& scenarios) {
  std::vector<SuiteRun> runs;
  for (const auto& scenario : scenarios) {
    auto add = [&](const std::string& controller, const std::string& preset) {
      SuiteRun run;
      run.scenario = scenario;
      run.controller = controller;
      run.preset = preset;
      runs.push_back(run);
    };
    for (const auto& preset : options.presets) add("planner", preset);
    add("sumo", "");
  }
  for (auto& run : runs) run.dir = options.out_dir / run.scenario / run.label();
  return runs;
}

std::vector<std::string> sim_arguments(const SuiteOptions& options, const SuiteRun& run) {
  std::vector<std::string> args = {options.inlane_exe.string(), "sim",
                                   "--config", (options.routes_dir / (run.scenario + ".sumocfg")).string(),
                                   "--controller", run.controller, "--out", run.dir.string()};
  if (!run.preset.empty()) args.insert(args.end(), {"--preset", run.preset});
  if (options.end_s > 0) args.insert(args.end(), {"--end", std::to_string(options.end_s)});
  if (run.controller == "planner") args.insert(args.end(), options.planner_args.begin(), options.planner_args.end());
  args.insert(args.end(), {"--", "--seed", std::to_string(options.seed)});
  return args;
}

// Runs argv with stdout and stderr into log; returns the exit code, or -1 after a
// timeout (the process is killed) or when it could not start.
int run_process(const std::vector<std::string>& argv, const fs::path& log, double timeout_s, bool& timed_out) {
  std::vector<char*> raw;
  for (const auto& a : argv) raw.push_back(const_cast<char*>(a.c_str()));
  raw.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, raw[0], &actions, nullptr, raw.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      timed_out = true;
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// The last non-empty line a failed run printed: usually its one-line reason.
std::string last_line(const fs::path& log) {
  FILE* file = std::fopen(log.c_str(), "r");
  if (file == nullptr) return "";
  std::string line, last;
  char buffer[1024];
  while (std::fgets(buffer, sizeof buffer, file) != nullptr) {
    line = buffer;
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    if (!line.empty()) last = line;
  }
  std::fclose(file);
  return last.substr(0, 200);
}

void show_progress(size_t done, size_t total, const std::string& current, bool terminal) {
  constexpr int kWidth = 30;
  const int filled = total == 0 ? kWidth : static_cast<int>(kWidth * done / total);
  std::string bar(filled, '#');
  bar += std::string(kWidth - filled, '.');
  if (terminal)
    std::cerr << "\r\033[K[" << bar << "] " << done << '/' << total << ' ' << current << std::flush;
  else
    std::cerr << '[' << bar << "] " << done << '/' << total << ' ' << current << '\n';
}

}  // namespace

std::vector<std::string> discover_scenarios(const fs::path& routes_dir) {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(routes_dir, error))
    if (entry.path().extension() == ".sumocfg") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

void validate_suite_options(const SuiteOptions& options) {
  if (options.out_dir.empty()) throw std::invalid_argument("--out: a folder is required");
  if (!fs::is_directory(options.routes_dir))
    throw std::invalid_argument("--routes-dir: " + options.routes_dir.string() + " is not a folder");
  for (const auto& scenario : options.scenarios)
    if (!fs::is_regular_file(options.routes_dir / (scenario + ".sumocfg")))
      throw std::invalid_argument("--scenarios: no " + (options.routes_dir / (scenario + ".sumocfg")).string());
  for (const auto& preset : options.presets)
    if (preset != "comfort" && preset != "sport")
      throw std::invalid_argument("--presets: '" + preset + "' is not comfort or sport");
  if (options.end_s < 0) throw std::invalid_argument("--end: expected seconds >= 0");
  if (!(options.run_timeout_s > 0)) throw std::invalid_argument("--run-timeout: expected seconds > 0");
}

std::vector<SuiteRun> run_suite(const SuiteOptions& options) {
  validate_suite_options(options);
  const auto scenarios = options.scenarios.empty() ? discover_scenarios(options.routes_dir) : options.scenarios;
  if (scenarios.empty()) throw std::invalid_argument("--routes-dir: no .sumocfg in " + options.routes_dir.string());
  auto runs = plan_runs(options, scenarios);
  const bool terminal = isatty(STDERR_FILENO) != 0;
  for (size_t i = 0; i < runs.size(); ++i) {
    auto& run = runs[i];
    show_progress(i, runs.size(), run.scenario + " " + run.label(), terminal);
    fs::create_directories(run.dir);
    run.exit_code = run_process(sim_arguments(options, run), run.dir / "sim.log", options.run_timeout_s, run.timed_out);
    if (run.timed_out)
      run.failure = "killed after " + std::to_string(static_cast<int>(options.run_timeout_s)) + " s";
    else if (run.exit_code != 0)
      run.failure = "exit " + std::to_string(run.exit_code) + ": " + last_line(run.dir / "sim.log");
  }
  show_progress(runs.size(), runs.size(), "done", terminal);
  if (terminal) std::cerr << '\n';
  return runs;
}

bool draw_report_plots(const SuiteOptions& options) {
  bool timed_out = false;
  const int code = run_process({"/usr/bin/python3", options.report_script.string(), options.out_dir.string()},
                               options.out_dir / "report.log", options.run_timeout_s, timed_out);
  return code == 0;
}

}  // namespace inlane::sim
