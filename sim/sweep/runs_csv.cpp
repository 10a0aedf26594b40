#include "sim/sweep/runs_csv.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/io/atomic_file.hpp"
#include "sim/io/text_excerpt.hpp"
#include "sim/sweep/csv_quoting.hpp"
#include "sim/sweep/shell_words.hpp"

namespace inlane::sim {
namespace {

constexpr int kFields = 7;

[[noreturn]] void fail(const std::filesystem::path& path, int line, const std::string& what) {
  throw RunsCsvError(path.string() + ":" + std::to_string(line) + ": " + what);
}

int whole_number(const std::filesystem::path& path, int line, const char* field, const std::string& text) {
  size_t used = 0;
  int value = -1;
  try {
    value = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || value < 0)
    fail(path, line, std::string("field '") + field + "': expected a whole number >= 0, got '" + text + "'");
  return value;
}

SweepRun parse_row(const std::filesystem::path& path, int line, const std::vector<std::string>& f, int expected_index) {
  SweepRun run;
  run.index = whole_number(path, line, "index", f[0]);
  if (run.index != expected_index)
    fail(path, line, "field 'index': expected " + std::to_string(expected_index) + ", got '" + f[0] + "'");
  run.scenario = f[1];
  run.controller = f[2];
  run.preset = f[3];
  run.seed = whole_number(path, line, "seed", f[4]);
  run.run_dir = f[5];
  if (run.scenario.empty()) fail(path, line, "field 'scenario': expected a name, got ''");
  if (run.controller != "planner" && run.controller != "sumo")
    fail(path, line, "field 'controller': expected planner or sumo, got '" + run.controller + "'");
  if (run.run_dir.empty() || run.run_dir.front() == '/' || run.run_dir.find("..") != std::string::npos)
    fail(path, line, "field 'run_dir': expected a folder inside the sweep's, got '" + run.run_dir + "'");
  try {
    run.argv = shell_split(f[6]);
  } catch (const std::invalid_argument& e) {
    fail(path, line, std::string("field 'command': ") + e.what());
  }
  if (run.argv.size() < 2 || run.argv[0].empty() || run.argv[0].front() != '/')
    fail(path, line, "field 'command': expected an absolute path to inlane and its options, got '" + f[6] + "'");
  return run;
}

}  // namespace

std::string runs_csv_text(const std::vector<SweepRun>& runs) {
  std::ostringstream out;
  out << kRunsCsvHeader << '\n';
  for (const auto& run : runs)
    out << run.index << ',' << csv_field(run.scenario) << ',' << run.controller << ',' << csv_field(run.preset)
        << ',' << run.seed << ',' << csv_field(run.run_dir) << ',' << csv_field(shell_join(run.argv)) << '\n';
  return out.str();
}

void write_runs_csv(const std::filesystem::path& path, const std::vector<SweepRun>& runs) {
  write_file_atomically(path, runs_csv_text(runs));
}

std::vector<SweepRun> read_runs_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw RunsCsvError(path.string() + ": cannot open for reading (is it a sweep folder?)");
  std::vector<SweepRun> runs;
  std::string text;
  int line = 0;
  bool header_seen = false;
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.empty()) continue;
    if (!header_seen) {
      if (text != kRunsCsvHeader) fail(path, line, std::string("expected the header ") + kRunsCsvHeader + ", got '" + text_excerpt(text) + "'");
      header_seen = true;
      continue;
    }
    std::vector<std::string> fields;
    try {
      fields = csv_split(text);
    } catch (const std::invalid_argument& e) {
      fail(path, line, e.what());
    }
    if (fields.size() != kFields)
      fail(path, line, "expected " + std::to_string(kFields) + " fields like the header, got " + std::to_string(fields.size()));
    runs.push_back(parse_row(path, line, fields, static_cast<int>(runs.size())));
  }
  if (!header_seen) throw RunsCsvError(path.string() + ": empty file, expected the header " + kRunsCsvHeader);
  if (runs.empty()) throw RunsCsvError(path.string() + ": no runs after the header");
  return runs;
}

}  // namespace inlane::sim
