#include "sim/sumo_session.hpp"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "sim/sumo_home.hpp"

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

}  // namespace

std::vector<std::string> sumo_command_line(const SumoSessionOptions& options) {
  std::ifstream in(options.config_path);
  if (!in) throw std::invalid_argument(options.config_path + ": cannot read the SUMO config (--config)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.find("<configuration") == std::string::npos && text.find("<sumoConfiguration") == std::string::npos)
    throw std::invalid_argument(options.config_path + ": not a SUMO config (expected a <configuration> element)");

  std::vector<std::string> cmd = {"sumo", "-c", options.config_path};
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
  cmd.insert(cmd.end(), user.begin(), user.end());
  return cmd;
}

SumoSession::SumoSession(const SumoSessionOptions& options) {
  ensure_sumo_home();
  const auto cmd = sumo_command_line(options);
  sumo_call("start", [&] {
    libsumo::Simulation::start(cmd);
    return 0;
  });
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
