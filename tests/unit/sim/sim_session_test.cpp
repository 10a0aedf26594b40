// The SUMO command line: our defaults only where neither the config nor the user set
// the option, the user's arguments last and unchanged, unreadable configs named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "sim/sumo/sumo_session.hpp"

namespace inlane::sim {
namespace {

namespace fs = std::filesystem;

class SessionCommandLine : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per process: ctest runs the cases of this file in parallel.
    dir_ = fs::temp_directory_path() / ("inlane_sim_session_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write_config(const std::string& body) {
    const fs::path path = dir_ / "scenario.sumocfg";
    std::ofstream(path) << "<configuration>\n" << body << "</configuration>\n";
    return path.string();
  }
  static bool has_pair(const std::vector<std::string>& cmd, const std::string& option, const std::string& value) {
    for (size_t i = 0; i + 1 < cmd.size(); ++i)
      if (cmd[i] == option && cmd[i + 1] == value) return true;
    return false;
  }
  static int count(const std::vector<std::string>& cmd, const std::string& option) {
    return static_cast<int>(std::count(cmd.begin(), cmd.end(), option));
  }
  fs::path dir_;
};

TEST_F(SessionCommandLine, AddsStepLengthBallisticAndSeedWhenUnset) {
  SumoSessionOptions options;
  options.config_path = write_config("<input><net-file value=\"x.net.xml\"/></input>\n");
  const auto cmd = sumo_command_line(options);
  EXPECT_EQ(cmd[0], "sumo");
  EXPECT_TRUE(has_pair(cmd, "-c", options.config_path));
  EXPECT_TRUE(has_pair(cmd, "--step-length", "0.1"));
  EXPECT_TRUE(has_pair(cmd, "--step-method.ballistic", "true"));
  EXPECT_TRUE(has_pair(cmd, "--seed", "42"));
}

TEST_F(SessionCommandLine, LeavesWhatTheConfigSets) {
  SumoSessionOptions options;
  options.config_path = write_config(
      "<time><step-length value=\"0.2\"/></time>\n<processing><step-method.ballistic value=\"false\"/></processing>\n"
      "<random_number><seed value=\"7\"/></random_number>\n");
  const auto cmd = sumo_command_line(options);
  EXPECT_EQ(count(cmd, "--step-length"), 0);
  EXPECT_EQ(count(cmd, "--step-method.ballistic"), 0);
  EXPECT_EQ(count(cmd, "--seed"), 0);
}

TEST_F(SessionCommandLine, UserArgumentsWinAndComeLastUnchanged) {
  SumoSessionOptions options;
  options.config_path = write_config("");
  options.sumo_args = {"--seed", "3", "--fcd-output", "f.xml", "--step-length=0.05"};
  const auto cmd = sumo_command_line(options);
  EXPECT_EQ(count(cmd, "--seed"), 1);
  EXPECT_EQ(count(cmd, "--step-length"), 0);
  ASSERT_GE(cmd.size(), options.sumo_args.size());
  EXPECT_TRUE(std::equal(options.sumo_args.begin(), options.sumo_args.end(), cmd.end() - options.sumo_args.size()));
}

TEST_F(SessionCommandLine, UnreadableOrForeignFilesAreNamed) {
  SumoSessionOptions options;
  options.config_path = (dir_ / "missing.sumocfg").string();
  try {
    sumo_command_line(options);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("missing.sumocfg"), std::string::npos);
  }
  const fs::path net = dir_ / "not_a_config.xml";
  std::ofstream(net) << "<net/>\n";
  options.config_path = net.string();
  EXPECT_THROW(sumo_command_line(options), std::invalid_argument);
}

}  // namespace
}  // namespace inlane::sim
