// `inlane sim` as a process (one libsumo simulation per process): options, bad input,
// a short real run, and the failure paths (ego never departs, SUMO refuses an option,
// SUMO teleports or removes the ego), which must keep the rows so far and write a
// complete=false summary.
#include <gtest/gtest.h>
#include <unistd.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

// The checkout (a compile definition: __FILE__ is relative under ccache's base_dir).
fs::path repo_root() { return fs::path(INLANE_SOURCE_DIR); }

// The test binary lives in BUILD/tests, the CLI in BUILD/sim.
fs::path inlane_binary() { return fs::canonical("/proc/self/exe").parent_path().parent_path() / "sim" / "inlane"; }

struct Result {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

class SimCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("inlane_sim_cli_test_" + std::to_string(::getpid()) + "_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // `inlane sim ARGS` from the checkout, its output into dir_/stdout and dir_/stderr.
  Result run(const std::string& args) { return run_shell(inlane_binary().string() + " sim " + args); }
  // Starts the run, sends `signal` once it is stepping (steps.csv has rows: not a fixed
  // delay, which a loaded machine can spend before the run has even started), and waits.
  Result run_and_signal(const std::string& args, const std::string& signal) {
    const std::string steps = (fs::path(out_dir()) / "steps.csv").string();
    const std::string script = inlane_binary().string() + " sim " + args + " & pid=$!; i=0; " +
                               "while [ \"$(wc -l < " + steps + " 2>/dev/null || echo 0)\" -lt 3 ] && [ $i -lt 3000 ]; " +
                               "do sleep 0.1; i=$((i+1)); done; kill -" + signal + " $pid; wait $pid";
    return run_shell("sh -c '" + script + "'");
  }
  Result run_shell(const std::string& command) {
    const std::string cmd = "cd " + repo_root().string() + " && SUMO_HOME=/usr/share/sumo " + command + " >" +
                            (dir_ / "stdout").string() + " 2>" + (dir_ / "stderr").string();
    const int status = std::system(cmd.c_str());
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(dir_ / "stdout");
    r.err = slurp(dir_ / "stderr");
    return r;
  }
  std::string out_dir() const { return (dir_ / "run").string(); }
  fs::path dir_;
};

int count_lines(const fs::path& path) {
  std::ifstream in(path);
  int n = 0;
  std::string line;
  while (std::getline(in, line)) ++n;
  return n;
}

TEST_F(SimCli, HelpListsTheOptions) {
  const Result r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option : {"--config", "--ego", "--controller", "--preset", "--solver", "--horizon", "--end", "--out"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
}

TEST_F(SimCli, HelpShowsDefaultsAsWrittenAndTheExitCodes) {
  const Result r = run("--help");
  EXPECT_NE(r.out.find("--plan-dt arg (=0.1)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--horizon arg (=8)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("0000000"), std::string::npos) << "binary noise in a default: " << r.out;
  EXPECT_NE(r.out.find("2 on bad options or input"), std::string::npos) << r.out;
}

TEST_F(SimCli, OutFolderThatCannotBeCreatedIsAUsageError) {
  const fs::path file = dir_ / "a_file";
  std::ofstream(file) << "not a folder\n";
  for (const fs::path& out : {file, file / "below"}) {
    const Result r = run("--config routes/uturn.sumocfg --end 1 --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << out;
    EXPECT_EQ(r.err.rfind("inlane sim: --out: cannot create or write the folder '" + out.string() + "'", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  }
}

TEST_F(SimCli, MissingConfigIsAUsageError) {
  const Result r = run("--out " + out_dir());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--config"), std::string::npos) << r.err;
}

TEST_F(SimCli, UnreadableConfigNamesTheFile) {
  const Result r = run("--config /nonexistent/scenario.sumocfg --out " + out_dir());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/scenario.sumocfg"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(fs::path(out_dir()) / "summary.json"));
}

TEST_F(SimCli, BadOptionValuesNameTheOption) {
  for (const std::string& bad : {std::string("--controller pid"), std::string("--preset lazy"),
                                 std::string("--horizon -1"), std::string("--end -5"),
                                 std::string("--prediction psychic"), std::string("--horizon abc"),
                                 std::string("--plan-dt 0.00001"), std::string("--knot-spacing 0.01"),
                                 std::string("--end nan"), std::string("--neighbour-radius -1"),
                                 std::string("--replan-iterations -3"), std::string("--replan-budget -5"),
                                 std::string("--replan-budget inf"), std::string("--right-of-way maybe"),
                                 std::string("--solver slsqp")}) {
    const Result r = run("--config routes/uturn.sumocfg --out " + out_dir() + " " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad;
    const std::string option = bad.substr(0, bad.find(' '));
    EXPECT_NE(r.err.find(option), std::string::npos) << bad << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  }
}

TEST_F(SimCli, ShortBaselineRunWritesEveryFile) {
  const Result r = run("--config routes/uturn.sumocfg --controller sumo --end 5 --out " + out_dir() + " -- --seed 42");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path dir(out_dir());
  for (const char* file : {"steps.csv", "summary.json", "guide_line.csv", "knots.csv", "plans.csv", "path_time.csv"})
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  EXPECT_EQ(count_lines(dir / "steps.csv"), 1 + 50);  // header + one row per 0.1 s step
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_TRUE(summary["complete"].get<bool>());
  EXPECT_EQ(summary["steps"].get<int>(), 50);
  EXPECT_EQ(summary["rung_counts"]["sumo"].get<int>(), 50);
  EXPECT_GT(summary["realtime_factor"].get<double>(), 0.0);
  EXPECT_EQ(summary["command"].get<std::string>().rfind("inlane sim --config routes/uturn.sumocfg --controller sumo", 0), 0u)
      << summary["command"];
  // No progress line when stderr is not a terminal.
  EXPECT_EQ(r.err.find("inlane sim: t "), std::string::npos);
}

TEST_F(SimCli, EgoThatNeverDepartsIsAnIncompleteRun) {
  const Result r = run("--config routes/uturn.sumocfg --ego nobody --depart-timeout 2 --out " + out_dir() +
                       " -- --seed 42");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nobody"), std::string::npos) << r.err;
  const fs::path dir(out_dir());
  EXPECT_EQ(count_lines(dir / "steps.csv"), 1);  // the header, no rows
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_FALSE(summary["complete"].get<bool>());
  EXPECT_NE(summary["reason"].get<std::string>().find("nobody"), std::string::npos);
}

TEST_F(SimCli, SumoErrorsEndTheRunWithSumosMessage) {
  const Result r = run("--config routes/uturn.sumocfg --out " + out_dir() + " -- --no-such-sumo-option 1");
  EXPECT_EQ(r.exit_code, 1);
  const auto summary = nlohmann::json::parse(slurp(fs::path(out_dir()) / "summary.json"));
  EXPECT_FALSE(summary["complete"].get<bool>());
  const std::string reason = summary["reason"].get<std::string>();
  EXPECT_NE(reason.find("SUMO"), std::string::npos) << reason;
  // SUMO's own words (it prints them over several lines) end up in the reason, and
  // stderr carries exactly one line.
  EXPECT_NE(reason.find("no-such-sumo-option"), std::string::npos) << reason;
  EXPECT_EQ(reason.find('\n'), std::string::npos) << reason;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  EXPECT_NE(r.err.find("no-such-sumo-option"), std::string::npos) << r.err;
}

TEST_F(SimCli, ConfigNamingAMissingNetSaysWhichFile) {
  const fs::path config = dir_ / "no_net.sumocfg";
  std::ofstream(config) << "<configuration><input><net-file value=\"missing.net.xml\"/></input></configuration>\n";
  const Result r = run("--config " + config.string() + " --out " + out_dir() + " -- --seed 42");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  const auto summary = nlohmann::json::parse(slurp(fs::path(out_dir()) / "summary.json"));
  EXPECT_FALSE(summary["complete"].get<bool>());
  EXPECT_NE(summary["reason"].get<std::string>().find("missing.net.xml"), std::string::npos) << summary["reason"];
}

TEST_F(SimCli, EgoTeleportedBySumoIsAnIncompleteRunWithItsRows) {
  // A car parked on the single lane of the U-turn net blocks the ego; SUMO teleports a
  // vehicle that waits longer than --time-to-teleport.
  const fs::path routes = dir_ / "blocked.rou.xml";
  std::ofstream(routes) << R"(<routes>
  <vType id="t" sigma="0" speedFactor="1" speedDev="0"/>
  <route id="r" edges="uturn runout"/>
  <vehicle id="parked" type="t" route="r" depart="0" departPos="40" departSpeed="0">
    <stop lane="uturn_0" endPos="45" duration="1000"/>
  </vehicle>
  <vehicle id="ego" type="t" route="r" depart="0" departPos="0" departSpeed="5"/>
</routes>)";
  const fs::path config = dir_ / "blocked.sumocfg";
  std::ofstream(config) << "<configuration><input><net-file value=\"" << (repo_root() / "nets" / "uturn.net.xml").string()
                        << "\"/><route-files value=\"" << routes.string() << "\"/></input></configuration>\n";
  const Result r = run("--config " + config.string() + " --controller sumo --end 60 --out " + out_dir() +
                       " -- --seed 42 --time-to-teleport 3 --no-warnings");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const fs::path dir(out_dir());
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_FALSE(summary["complete"].get<bool>());
  EXPECT_NE(summary["reason"].get<std::string>().find("teleported"), std::string::npos) << summary["reason"];
  EXPECT_GT(count_lines(dir / "steps.csv"), 10);  // the rows before it are kept
  EXPECT_EQ(summary["steps"].get<int>(), count_lines(dir / "steps.csv") - 1);
}

TEST_F(SimCli, EgoRemovedBySumoIsAnIncompleteRunWithItsRows) {
  // A vehicle inserted without insertion checks on top of the ego at t = 1 s (the ego's
  // front is 13-15 m along then, whichever controller drives): SUMO sees the overlap
  // as a collision and, with --collision.action remove, takes both off the road. The
  // ego is then neither arrived nor teleporting: the loop's "vanished" path.
  const fs::path routes = dir_ / "dropped.rou.xml";
  std::ofstream(routes) << R"(<routes>
  <vType id="t" sigma="0" speedFactor="1" speedDev="0"/>
  <route id="r" edges="uturn runout"/>
  <vehicle id="ego" type="t" route="r" depart="0" departPos="0" departSpeed="15"/>
  <vehicle id="dropped" type="t" route="r" depart="1" departPos="12" departSpeed="0" insertionChecks="none"/>
</routes>)";
  const fs::path config = dir_ / "dropped.sumocfg";
  std::ofstream(config) << "<configuration><input><net-file value=\"" << (repo_root() / "nets" / "uturn.net.xml").string()
                        << "\"/><route-files value=\"" << routes.string() << "\"/></input></configuration>\n";
  const Result r = run("--config " + config.string() + " --controller sumo --end 20 --out " + out_dir() +
                       " -- --seed 42 --collision.action remove --no-warnings");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  const fs::path dir(out_dir());
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_FALSE(summary["complete"].get<bool>());
  EXPECT_NE(summary["reason"].get<std::string>().find("vanished"), std::string::npos) << summary["reason"];
  EXPECT_GE(summary["collisions"].get<int>(), 1);
  // The ten rows before the removal (t = 0.1 ... 1.0 s) are kept, and counted.
  EXPECT_EQ(count_lines(dir / "steps.csv"), 1 + 10);
  EXPECT_EQ(summary["steps"].get<int>(), 10);
  EXPECT_EQ(slurp(dir / "steps.csv").find("nan"), std::string::npos);
}

TEST_F(SimCli, InterruptedRunEndsIncompleteWithItsSummary) {
  // mountain drives for minutes; Ctrl-C while it steps ends it after the current step.
  const Result r = run_and_signal("--config routes/mountain.sumocfg --out " + out_dir() + " -- --seed 42", "INT");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const fs::path dir(out_dir());
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_FALSE(summary["complete"].get<bool>());
  EXPECT_NE(summary["reason"].get<std::string>().find("interrupted"), std::string::npos) << summary["reason"];
  EXPECT_EQ(summary["steps"].get<int>(), count_lines(dir / "steps.csv") - 1);
}

TEST_F(SimCli, KilledRunNeverLeavesAnOlderCompleteSummary) {
  const fs::path dir(out_dir());
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << R"({"complete": true, "reason": "an earlier run"})";
  const Result r = run_and_signal("--config routes/mountain.sumocfg --out " + out_dir() + " -- --seed 42", "KILL");
  EXPECT_NE(r.exit_code, 0);
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_FALSE(summary["complete"].get<bool>());
  EXPECT_NE(summary["reason"].get<std::string>().find("did not finish"), std::string::npos) << summary["reason"];
}

}  // namespace
