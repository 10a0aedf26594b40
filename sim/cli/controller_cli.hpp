#pragma once
// The options `inlane sim` and `inlane attach` share: which vehicle, who drives it, the
// planner's settings and the output folder, parsed into inlane::ControllerOptions.
#include <boost/program_options.hpp>

#include <limits>
#include <string>

#include "sim/inlane/controller.hpp"

namespace inlane::cli {

struct ControllerCli {
  inlane::ControllerOptions run;
  std::string ego = "ego";       // comma-separated ids
  std::string control_vtype;     // comma-separated vType ids
  double penetration = kPenetrationNotGiven;  // NaN until --penetration is given
  static constexpr double kPenetrationNotGiven = std::numeric_limits<double>::quiet_NaN();
  unsigned seed = 42;
  std::string controller = "planner";
  std::string preset = "comfort";
  std::string solver = "auto";
  std::string prediction = "constant-speed";
};

// --ego, --controller, --preset, --solver, --horizon, --out and the planner's tuning.
void add_controller_options(boost::program_options::options_description& desc, ControllerCli& cli);
// After parsing: one line naming the bad option, or empty with cli.run filled in
// (command_line recorded in summary.json).
std::string check_controller_options(ControllerCli& cli, const std::string& command_line);
// Creates --out and checks it is writable: empty, or one line naming the option.
std::string check_out_folder(const std::string& dir);

}  // namespace inlane::cli
