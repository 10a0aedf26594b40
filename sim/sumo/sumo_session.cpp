#include "sim/sumo/sumo_session.hpp"

#include <libsumo/libsumo.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "sim/sumo/sumo_home.hpp"

namespace inlane::sim {
namespace {

bool args_contain(const std::vector<std::string>& args, const std::string& option) {
  return std::any_of(args.begin(), args.end(), [&](const std::string& arg) {
    return arg == option || arg.rfind(option + "=", 0) == 0;
  });
}

// A .sumocfg names its options as elements (<step-length value="0.2"/>); a plain text
// search is enough to know whether the user set one.
bool config_sets(const std::string& config_text, const std::string& option) {
  return config_text.find("<" + option + " ") != std::string::npos ||
         config_text.find("<" + option + "/") != std::string::npos ||
         config_text.find("<" + option + ">") != std::string::npos;
}

template <typename F>
auto sumo_call(const char* what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const libsumo::TraCIException& e) {
    throw SumoError(std::string("SUMO ") + what + ": " + e.what());
  } catch (const std::exception& e) {
    throw SumoError(std::string("SUMO ") + what + ": " + e.what());
  }
}

// SUMO prints its start errors to stderr over several lines ("Error: ..." and indented
// continuations) and then throws a bare "Process Error": capture them so that the
// reason in the summary says what SUMO refused, on one line.
class StderrCapture {
 public:
  StderrCapture() {
    std::cerr.flush();
    std::fflush(stderr);
    file_ = std::tmpfile();
    saved_fd_ = file_ ? dup(STDERR_FILENO) : -1;
    if (saved_fd_ >= 0) dup2(fileno(file_), STDERR_FILENO);
  }
  ~StderrCapture() { release(); }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  // Restores stderr and returns what was written to it meanwhile.
  std::string release() {
    if (saved_fd_ < 0) return {};
    std::cerr.flush();
    std::fflush(stderr);
    dup2(saved_fd_, STDERR_FILENO);
    close(saved_fd_);
    saved_fd_ = -1;
    std::string text;
    std::rewind(file_);
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file_)) > 0;) text.append(buffer, n);
    std::fclose(file_);
    file_ = nullptr;
    return text;
  }

 private:
  std::FILE* file_ = nullptr;
  int saved_fd_ = -1;
};

// "Error: a\n b\nError: c\n" -> "a b; c" (warnings and other lines dropped).
std::string sumo_errors_on_one_line(const std::string& text) {
  std::istringstream in(text);
  std::string line, joined;
  bool in_error = false;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const std::string body = line.substr(first, line.find_last_not_of(" \t\r") - first + 1);
    if (body.rfind("Error: ", 0) == 0) {
      in_error = true;
      joined += (joined.empty() ? "" : "; ") + body.substr(7);
    } else if (in_error && first > 0) {
      joined += " " + body;  // an indented continuation of the error above
    } else {
      in_error = false;
    }
  }
  return joined;
}

}  // namespace

std::vector<std::string> sumo_command_line(const SumoSessionOptions& options) {
  std::ifstream in(options.config_path);
  if (!in) throw std::invalid_argument(options.config_path + ": cannot read the SUMO config (--config)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.find("<configuration") == std::string::npos && text.find("<sumoConfiguration") == std::string::npos)
    throw std::invalid_argument(options.config_path + ": not a SUMO config (expected a <configuration> element)");

  std::vector<std::string> cmd = {options.binary, "-c", options.config_path};
  const auto& user = options.sumo_args;
  if (!config_sets(text, "step-length") && !args_contain(user, "--step-length")) {
    std::ostringstream step;
    step << options.default_step_length_s;
    cmd.insert(cmd.end(), {"--step-length", step.str()});
  }
  if (!config_sets(text, "step-method.ballistic") && !args_contain(user, "--step-method.ballistic"))
    cmd.insert(cmd.end(), {"--step-method.ballistic", "true"});
  if (!config_sets(text, "seed") && !config_sets(text, "random") && !args_contain(user, "--seed") &&
      !args_contain(user, "--random"))
    cmd.insert(cmd.end(), {"--seed", std::to_string(options.default_seed)});
  if (!config_sets(text, "no-step-log") && !args_contain(user, "--no-step-log"))
    cmd.insert(cmd.end(), {"--no-step-log", "true"});
  if (!options.traffic_outputs_dir.empty())
    cmd.insert(cmd.end(), {"--tripinfo-output", options.traffic_outputs_dir + "/tripinfo.xml",
                           "--tripinfo-output.write-unfinished", "true", "--device.emissions.probability", "1"});
  cmd.insert(cmd.end(), user.begin(), user.end());
  return cmd;
}

SumoSession::SumoSession(const SumoSessionOptions& options) {
  ensure_sumo_home();
  const auto cmd = sumo_command_line(options);
  StderrCapture capture;
  try {
    libsumo::Simulation::start(cmd);
  } catch (const std::exception& e) {
    const std::string errors = sumo_errors_on_one_line(capture.release());
    throw SumoError("SUMO start: " + (errors.empty() ? std::string(e.what()) : errors));
  }
  std::cerr << capture.release();  // SUMO's warnings while loading, unchanged
  open_ = true;
  step_length_s_ = sumo_call("getDeltaT", [] { return libsumo::Simulation::getDeltaT(); });
}

SumoSession::~SumoSession() {
  try {
    close();
  } catch (...) {
    // Closing during unwinding must not throw; SUMO's own message was already reported.
  }
}

void SumoSession::step() {
  sumo_call("step", [] {
    libsumo::Simulation::step();
    return 0;
  });
}

double SumoSession::time_s() const {
  return sumo_call("getTime", [] { return libsumo::Simulation::getTime(); });
}

double SumoSession::step_length_s() const { return step_length_s_; }

double SumoSession::end_time_s() const {
  return sumo_call("getEndTime", [] { return libsumo::Simulation::getEndTime(); });
}

void SumoSession::close() {
  if (!open_) return;
  open_ = false;
  sumo_call("close", [] {
    libsumo::Simulation::close();
    return 0;
  });
}

}  // namespace inlane::sim
