// `inlane attach` as a process: its options, and what it leaves when there is no SUMO to
// attach to (the attached runs themselves: tests/smoke/attach.cmake).
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

fs::path inlane_binary() { return fs::canonical("/proc/self/exe").parent_path().parent_path() / "sim" / "inlane"; }

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// A port nobody listens on: the kernel's pick for a socket closed again.
int unused_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
  socklen_t length = sizeof address;
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  close(fd);
  return ntohs(address.sin_port);
}

class AttachCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("inlane_attach_cli_test_" + std::to_string(::getpid()) + "_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int run(const std::string& args) {
    const std::string cmd = "SUMO_HOME=/usr/share/sumo " + inlane_binary().string() + " attach " + args + " >" +
                            (dir_ / "stdout").string() + " 2>" + (dir_ / "stderr").string();
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string err() const { return slurp(dir_ / "stderr"); }
  fs::path dir_;
};

TEST_F(AttachCli, HelpListsTheOptions) {
  EXPECT_EQ(run("--help"), 0);
  const std::string out = slurp(dir_ / "stdout");
  for (const char* option : {"--port", "--host", "--client-order", "--end", "--ego", "--preset", "--out"})
    EXPECT_NE(out.find(option), std::string::npos) << option;
}

TEST_F(AttachCli, MissingPortIsAUsageError) {
  EXPECT_EQ(run("--out " + (dir_ / "run").string()), 2);
  const std::string text = err();
  EXPECT_EQ(text.rfind("inlane attach: --port", 0), 0u) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << "one line: " << text;
  EXPECT_FALSE(fs::exists(dir_ / "run" / "summary.json"));
}

TEST_F(AttachCli, BadPlannerOptionsNameTheOption) {
  EXPECT_EQ(run("--port 8813 --out " + (dir_ / "run").string() + " --preset lazy"), 2);
  EXPECT_NE(err().find("--preset"), std::string::npos) << err();
}

TEST_F(AttachCli, NoSumoAtThePortIsAnIncompleteRunThatSaysSo) {
  const int port = unused_port();
  EXPECT_EQ(run("--port " + std::to_string(port) + " --connect-retries 0 --out " + (dir_ / "run").string()), 1);
  const std::string text = err();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << "one line: " << text;
  const auto summary = nlohmann::json::parse(slurp(dir_ / "run" / "summary.json"));
  EXPECT_FALSE(summary["complete"].get<bool>());
  const std::string reason = summary["reason"].get<std::string>();
  EXPECT_NE(reason.find("cannot attach to SUMO at localhost:" + std::to_string(port)), std::string::npos) << reason;
}

}  // namespace
