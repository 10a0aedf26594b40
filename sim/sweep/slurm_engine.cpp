#include "sim/sweep/slurm_engine.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "sim/io/atomic_file.hpp"
#include "sim/sweep/seed_list.hpp"
#include "sim/sweep/shell_words.hpp"

namespace inlane::sim {
namespace {

namespace fs = std::filesystem;

void add_directive(std::ostringstream& out, const std::string& name, const std::string& value) {
  if (!value.empty()) out << "#SBATCH --" << name << '=' << value << '\n';
}

void add_common_directives(std::ostringstream& out, const SlurmOptions& options) {
  add_directive(out, "partition", options.partition);
  add_directive(out, "account", options.account);
  add_directive(out, "time", options.time);
  add_directive(out, "mem", options.mem);
}

std::string seconds_text(double seconds) {
  std::ostringstream out;
  out.precision(12);
  out << seconds;
  return out.str();
}

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path == nullptr ? "" : path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

// Runs argv, returns its exit code and what it printed (stdout and stderr).
int capture(const std::vector<std::string>& argv, std::string& output) {
  FILE* pipe = popen((shell_join(argv) + " 2>&1 </dev/null").c_str(), "r");
  if (pipe == nullptr) return -1;
  std::array<char, 512> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  const int status = pclose(pipe);
  while (!output.empty() && std::isspace(static_cast<unsigned char>(output.back()))) output.pop_back();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// `sbatch --parsable` prints "<id>" or "<id>;<cluster>".
std::string submit(const std::string& sbatch, const std::vector<std::string>& arguments) {
  std::vector<std::string> argv = {sbatch, "--parsable"};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  std::string output;
  const int code = capture(argv, output);
  const std::string id = output.substr(0, output.find(';'));
  const bool numeric = !id.empty() && id.find_first_not_of("0123456789") == std::string::npos;
  if (code != 0 || !numeric) {
    std::replace(output.begin(), output.end(), '\n', ' ');
    throw std::runtime_error("sbatch failed (exit " + std::to_string(code) + "): " + output);
  }
  return id;
}

}  // namespace

void validate_slurm_options(const SlurmOptions& options) {
  if (options.chunk < 1) throw std::invalid_argument("--chunk: expected runs per task >= 1");
  if (options.cpus_per_task < 1) throw std::invalid_argument("--cpus-per-task: expected >= 1");
  if (options.max_running < 0) throw std::invalid_argument("--max-running: expected >= 0 (0: no limit)");
  if (!(options.run_timeout_s > 0)) throw std::invalid_argument("--run-timeout: expected seconds > 0");
  for (const auto* text : {&options.partition, &options.time, &options.mem, &options.account})
    if (text->find_first_of(" \t\n'\"") != std::string::npos)
      throw std::invalid_argument("--partition/--time/--mem/--account: '" + *text + "' has a blank or a quote");
}

int slurm_task_count(int run_count, int chunk) { return (run_count + chunk - 1) / chunk; }

std::string slurm_array_spec(const std::vector<int>& task_ids, int max_running) {
  // Slurm's --array takes the same ranges-and-lists syntax as --seeds.
  std::string spec = seed_list_text(task_ids);
  if (max_running > 0) spec += "%" + std::to_string(max_running);
  return spec;
}

std::string sweep_sbatch_text(const fs::path& sweep_dir, const fs::path& inlane_exe, int run_count,
                              const SlurmOptions& options) {
  const int tasks = slurm_task_count(run_count, options.chunk);
  std::vector<int> all(tasks);
  for (int i = 0; i < tasks; ++i) all[i] = i;
  std::ostringstream out;
  out << "#!/bin/bash\n"
      << "# inlane sweep: " << run_count << " runs of runs.csv, " << options.chunk << " per array task.\n"
      << "# Written by `inlane sweep --engine slurm`; `sbatch " << (sweep_dir / "sweep.sbatch").string()
      << "` submits it again (completed runs are skipped).\n"
      << "#SBATCH --job-name=inlane-sweep\n"
      << "#SBATCH --array=" << slurm_array_spec(all, options.max_running) << '\n'
      << "#SBATCH --ntasks=1\n"
      << "#SBATCH --cpus-per-task=" << options.cpus_per_task << '\n'
      << "#SBATCH --output=" << (sweep_dir / "slurm" / "task-%A_%a.out").string() << '\n';
  add_common_directives(out, options);
  out << "exec " << shell_join({inlane_exe.string(), "sweep", "--run-task", sweep_dir.string()})
      << " --task-id \"$SLURM_ARRAY_TASK_ID\" --chunk " << options.chunk << " --run-timeout "
      << seconds_text(options.run_timeout_s) << " \"$@\"\n";
  return out.str();
}

std::string collect_sbatch_text(const fs::path& sweep_dir, const fs::path& inlane_exe, const SlurmOptions& options) {
  std::ostringstream out;
  out << "#!/bin/bash\n"
      << "# inlane sweep: summary.csv, report.md and plots/ over whatever runs finished.\n"
      << "#SBATCH --job-name=inlane-sweep-collect\n"
      << "#SBATCH --ntasks=1\n"
      << "#SBATCH --cpus-per-task=1\n"
      << "#SBATCH --output=" << (sweep_dir / "slurm" / "collect-%j.out").string() << '\n';
  add_common_directives(out, options);
  out << "exec " << shell_join({inlane_exe.string(), "sweep", "--collect", sweep_dir.string()}) << '\n';
  return out.str();
}

void write_slurm_scripts(const fs::path& sweep_dir, const fs::path& inlane_exe, int run_count,
                         const SlurmOptions& options) {
  fs::create_directories(sweep_dir / "slurm");
  write_file_atomically(sweep_dir / "sweep.sbatch", sweep_sbatch_text(sweep_dir, inlane_exe, run_count, options));
  write_file_atomically(sweep_dir / "collect.sbatch", collect_sbatch_text(sweep_dir, inlane_exe, options));
}

SlurmSubmission submit_sweep(const fs::path& sweep_dir, const fs::path& inlane_exe, int run_count,
                             const SlurmOptions& options, const std::string& array_override, bool rerun_failed) {
  const std::string sbatch = find_on_path("sbatch");
  if (sbatch.empty()) throw SlurmUnavailable("sbatch not found on PATH (is this a Slurm login node? --no-submit writes the scripts only)");
  write_slurm_scripts(sweep_dir, inlane_exe, run_count, options);
  SlurmSubmission submission;
  std::vector<std::string> array_args;
  if (!array_override.empty()) array_args.push_back("--array=" + array_override);
  array_args.push_back((sweep_dir / "sweep.sbatch").string());
  if (rerun_failed) array_args.push_back("--rerun-failed");
  submission.array_job_id = submit(sbatch, array_args);
  submission.collect_job_id =
      submit(sbatch, {"--dependency=afterany:" + submission.array_job_id, (sweep_dir / "collect.sbatch").string()});
  return submission;
}

}  // namespace inlane::sim
