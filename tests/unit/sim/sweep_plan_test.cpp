// sim/sweep: seed lists, the expansion of a sweep into runs, shell words and runs.csv.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/sweep/csv_quoting.hpp"
#include "sim/sweep/runs_csv.hpp"
#include "sim/sweep/seed_list.hpp"
#include "sim/sweep/shell_words.hpp"
#include "sim/sweep/sweep_plan.hpp"
#include "tests/support/temp_files.hpp"

namespace inlane::sim {
namespace {

namespace fs = std::filesystem;

std::string invalid_of(const std::string& seeds) {
  try {
    parse_seed_list(seeds);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(SeedList, RangesAndListsInTheOrderGiven) {
  EXPECT_EQ(parse_seed_list("1-5"), (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(parse_seed_list("1-3,9, 12-13"), (std::vector<int>{1, 2, 3, 9, 12, 13}));
  EXPECT_EQ(parse_seed_list("7"), (std::vector<int>{7}));
  EXPECT_EQ(parse_seed_list("9,0-1"), (std::vector<int>{9, 0, 1}));
  EXPECT_EQ(parse_seed_list("4-4"), (std::vector<int>{4}));
}

TEST(SeedList, BadItemsAreNamed) {
  EXPECT_EQ(invalid_of("5-1"), "--seeds: '5-1' ends below its start (expected e.g. 1-20 or 1-5,9)");
  EXPECT_NE(invalid_of("1-3,2").find("'2' repeats seed 2"), std::string::npos);
  EXPECT_NE(invalid_of("a").find("'a' is not a seed"), std::string::npos);
  EXPECT_NE(invalid_of("-3").find("'-3' is not a seed"), std::string::npos);
  EXPECT_NE(invalid_of("1,,2").find("is empty"), std::string::npos);
  EXPECT_NE(invalid_of("1-").find("'1-' is not a seed"), std::string::npos);
  EXPECT_NE(invalid_of("").find("lists no seed"), std::string::npos);
  EXPECT_NE(invalid_of("1.5").find("is not a seed"), std::string::npos);
}

TEST(SeedList, TextGivesRangesBack) {
  EXPECT_EQ(seed_list_text({1, 2, 3, 5, 7, 8}), "1-3,5,7-8");
  EXPECT_EQ(seed_list_text({4}), "4");
  EXPECT_EQ(parse_seed_list(seed_list_text({3, 4, 5, 10, 11, 2})), (std::vector<int>{3, 4, 5, 10, 11, 2}));
}

TEST(ShellWords, QuotesOnlyWhatNeedsItAndSplitsBack) {
  const std::vector<std::string> words = {"/usr/bin/inlane", "sim", "--out", "/tmp/a b", "it's", "", "--x=1,2", "$HOME"};
  const std::string line = shell_join(words);
  EXPECT_EQ(line, "/usr/bin/inlane sim --out '/tmp/a b' 'it'\\''s' '' --x=1,2 '$HOME'");
  EXPECT_EQ(shell_split(line), words);
  EXPECT_EQ(shell_split("a  \"b c\" d\\ e 'f\"g'"), (std::vector<std::string>{"a", "b c", "d e", "f\"g"}));
  EXPECT_THROW(shell_split("a 'b"), std::invalid_argument);
  EXPECT_THROW(shell_split("a \"b"), std::invalid_argument);
}

TEST(CsvQuoting, QuotesCommasAndQuotesAndSplitsBack) {
  EXPECT_EQ(csv_field("plain text"), "plain text");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  const std::vector<std::string> fields = {"1", "a,b", "say \"hi\"", "", "x"};
  std::string line;
  for (const auto& f : fields) line += (line.empty() ? "" : ",") + csv_field(f);
  EXPECT_EQ(csv_split(line), fields);
  EXPECT_THROW(csv_split("a,\"b"), std::invalid_argument);
}

class SweepPlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    routes_ = fs::temp_directory_path() / ("inlane_sweep_plan_" + std::to_string(::getpid()));
    fs::create_directories(routes_);
    for (const char* name : {"uturn", "mountain"}) std::ofstream(routes_ / (std::string(name) + ".sumocfg")) << "<configuration/>\n";
    request_.scenarios = {"uturn", "mountain"};
    request_.presets = {"comfort", "sport"};
    request_.controllers = {"planner", "sumo"};
    request_.seeds = {1, 2, 3};
    request_.end_s = 12.5;
    request_.planner_args = {"--replan-iterations", "7"};
    request_.routes_dir = routes_;
    request_.out_dir = "/data/sweep one";
    request_.inlane_exe = "/opt/inlane/bin/inlane";
  }
  void TearDown() override { fs::remove_all(routes_); }
  std::string invalid_of() {
    try {
      validate_sweep_request(request_);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path routes_;
  SweepRequest request_;
};

TEST_F(SweepPlanTest, ExpandsScenarioControllerPresetSeedInThatOrder) {
  const auto runs = expand_sweep(request_);
  // per scenario: planner x 2 presets x 3 seeds + sumo x 3 seeds
  ASSERT_EQ(runs.size(), 2u * (2 * 3 + 3));
  for (size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].index, static_cast<int>(i));
  EXPECT_EQ(runs[0].scenario, "uturn");
  EXPECT_EQ(runs[0].label(), "planner-comfort");
  EXPECT_EQ(runs[2].seed, 3);
  EXPECT_EQ(runs[3].label(), "planner-sport");
  EXPECT_EQ(runs[6].label(), "sumo");
  EXPECT_EQ(runs[6].preset, "");
  EXPECT_EQ(runs[9].scenario, "mountain");
  EXPECT_EQ(runs[4].run_dir, "runs/uturn/planner-sport/seed-2");
  EXPECT_EQ(runs[7].run_dir, "runs/uturn/sumo/seed-2");
}

TEST_F(SweepPlanTest, EachRunIsAnInlaneSimCommandWithItsSeed) {
  const auto runs = expand_sweep(request_);
  const std::vector<std::string> planner = {
      "/opt/inlane/bin/inlane", "sim", "--config", (routes_ / "uturn.sumocfg").string(), "--controller", "planner",
      "--preset", "sport", "--end", "12.5", "--replan-iterations", "7",
      "--out", "/data/sweep one/runs/uturn/planner-sport/seed-2", "--", "--seed", "2"};
  EXPECT_EQ(runs[4].argv, planner);
  const std::vector<std::string> sumo = {
      "/opt/inlane/bin/inlane", "sim", "--config", (routes_ / "uturn.sumocfg").string(), "--controller", "sumo",
      "--end", "12.5", "--out", "/data/sweep one/runs/uturn/sumo/seed-3", "--", "--seed", "3"};
  EXPECT_EQ(runs[8].argv, sumo);  // no preset, no planner options
}

TEST_F(SweepPlanTest, PlannerOnlyOrSumoOnly) {
  request_.controllers = {"sumo"};
  request_.presets.clear();  // presets do not matter without the planner
  EXPECT_EQ(invalid_of(), "no error");
  EXPECT_EQ(expand_sweep(request_).size(), 2u * 3);
  request_.controllers = {"planner"};
  request_.presets = {"comfort"};
  EXPECT_EQ(expand_sweep(request_).size(), 2u * 3);
}

TEST_F(SweepPlanTest, ValidationNamesTheOption) {
  request_.scenarios = {"uturn", "nowhere"};
  EXPECT_EQ(invalid_of(), "--scenarios: no " + (routes_ / "nowhere.sumocfg").string());
  request_.scenarios = {"uturn", "uturn"};
  EXPECT_EQ(invalid_of(), "--scenarios: 'uturn' is listed twice");
  request_.scenarios = {"uturn"};
  request_.controllers = {"planner", "idm"};
  EXPECT_EQ(invalid_of(), "--controllers: 'idm' is not one of planner, sumo");
  request_.controllers = {"planner"};
  request_.presets = {"eco"};
  EXPECT_EQ(invalid_of(), "--presets: 'eco' is not one of comfort, sport");
  request_.presets = {"sport"};
  request_.seeds.clear();
  EXPECT_EQ(invalid_of(), "--seeds: expected at least one seed");
  request_.seeds = {1};
  request_.end_s = -1;
  EXPECT_EQ(invalid_of(), "--end: expected seconds >= 0");
}

TEST_F(SweepPlanTest, RunsCsvRoundTrip) {
  request_.planner_args = {"--note", "a, \"quoted\" 'word'"};  // commas and quotes survive both layers
  const auto runs = expand_sweep(request_);
  test_files::TempFiles files("inlane_runs_csv_");
  const std::string path = files.write("runs.csv", runs_csv_text(runs));
  const auto back = read_runs_csv(path);
  ASSERT_EQ(back.size(), runs.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(back[i].index, runs[i].index);
    EXPECT_EQ(back[i].scenario, runs[i].scenario);
    EXPECT_EQ(back[i].controller, runs[i].controller);
    EXPECT_EQ(back[i].preset, runs[i].preset);
    EXPECT_EQ(back[i].seed, runs[i].seed);
    EXPECT_EQ(back[i].run_dir, runs[i].run_dir);
    EXPECT_EQ(back[i].argv, runs[i].argv);
  }
  EXPECT_EQ(runs_csv_text(back), runs_csv_text(runs));
  EXPECT_EQ(runs_csv_text(runs).substr(0, std::string(kRunsCsvHeader).size() + 1), std::string(kRunsCsvHeader) + "\n");
}

TEST(RunsCsv, BadFilesNameTheLineAndField) {
  test_files::TempFiles files("inlane_runs_csv_bad_");
  const std::string header = std::string(kRunsCsvHeader) + "\n";
  auto error = [&](const std::string& name, const std::string& text) {
    const std::string path = files.write(name, text);
    return test_files::error_of([&] { read_runs_csv(path); });
  };
  const std::string row0 = "0,uturn,planner,comfort,1,runs/uturn/planner-comfort/seed-1,/bin/inlane sim\n";
  EXPECT_NE(error("skip.csv", header + "1,uturn,planner,comfort,1,runs/x,/bin/inlane sim\n").find(":2: field 'index': expected 0, got '1'"), std::string::npos);
  EXPECT_NE(error("seed.csv", header + "0,uturn,planner,comfort,x,runs/x,/bin/inlane sim\n").find(":2: field 'seed': expected a whole number >= 0, got 'x'"), std::string::npos);
  EXPECT_NE(error("ctl.csv", header + "0,uturn,idm,,1,runs/x,/bin/inlane sim\n").find("field 'controller'"), std::string::npos);
  EXPECT_NE(error("dir.csv", header + "0,uturn,sumo,,1,../x,/bin/inlane sim\n").find("field 'run_dir'"), std::string::npos);
  EXPECT_NE(error("cmd.csv", header + "0,uturn,sumo,,1,runs/x,inlane sim\n").find("field 'command'"), std::string::npos);
  EXPECT_NE(error("fields.csv", header + "0,uturn,sumo\n").find(":2: expected 7 fields like the header, got 3"), std::string::npos);
  EXPECT_NE(error("header.csv", "index,scenario\n" + row0).find(":1: expected the header"), std::string::npos);
  EXPECT_NE(error("empty.csv", "").find("empty file"), std::string::npos);
  EXPECT_NE(error("rows.csv", header).find("no runs"), std::string::npos);
  EXPECT_NE(test_files::error_of([] { read_runs_csv("/nonexistent/runs.csv"); }).find("cannot open"), std::string::npos);
  EXPECT_EQ(error("ok.csv", header + row0), "no error");
}

}  // namespace
}  // namespace inlane::sim
