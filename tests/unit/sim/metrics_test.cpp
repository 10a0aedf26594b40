// Per-run metrics from rows: jerk and ac filled in, maxima, RMS, time over the limit,
// gaps, percentiles; and the CSV/JSON writers never emit NaN or half files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sim/io/metrics.hpp"
#include "sim/io/steps_csv.hpp"
#include "sim/io/summary_json.hpp"

namespace inlane::sim {
namespace {

StepRow row(double t, double v, double a, double kappa, std::string rung = "ipopt", double solve_ms = 1.0) {
  StepRow r;
  r.t = t;
  r.v = v;
  r.a = a;
  r.kappa = kappa;
  r.rung = std::move(rung);
  r.solve_ms = solve_ms;
  return r;
}

TEST(Metrics, FillsJerkAndCentripetalAcceleration) {
  MetricsAccumulator m(2.0, 0.1);
  const StepRow first = m.add(row(0.1, 10.0, 1.0, 0.01));
  EXPECT_DOUBLE_EQ(first.jerk, 0.0);
  EXPECT_DOUBLE_EQ(first.ac, 1.0);
  const StepRow second = m.add(row(0.2, 10.0, 0.5, -0.03));
  EXPECT_NEAR(second.jerk, -5.0, 1e-12);
  EXPECT_NEAR(second.ac, -3.0, 1e-12);
}

TEST(Metrics, SummaryOfAKnownSequence) {
  MetricsAccumulator m(2.0, 0.1);
  m.add(row(0.1, 10.0, 1.0, 0.0, "ipopt", 4.0));
  m.add(row(0.2, 10.0, -1.0, 0.03, "ipopt", 2.0));  // ac 3 > 2
  m.add(row(0.3, 10.0, 1.0, -0.01, "slsqp", 6.0));  // ac -1
  m.add_distance(3.0);
  const RunMetrics s = m.summary();
  EXPECT_EQ(s.steps, 3);
  EXPECT_NEAR(s.travel_time_s, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(s.distance_m, 3.0);
  EXPECT_DOUBLE_EQ(s.max_abs_a, 1.0);
  EXPECT_DOUBLE_EQ(s.rms_a, 1.0);
  EXPECT_DOUBLE_EQ(s.max_a, 1.0);
  EXPECT_DOUBLE_EQ(s.min_a, -1.0);
  EXPECT_NEAR(s.max_abs_jerk, 20.0, 1e-9);
  EXPECT_NEAR(s.rms_jerk, std::sqrt((0.0 + 400.0 + 400.0) / 3.0), 1e-9);
  EXPECT_NEAR(s.max_abs_ac, 3.0, 1e-12);
  EXPECT_NEAR(s.rms_ac, std::sqrt((0.0 + 9.0 + 1.0) / 3.0), 1e-12);
  EXPECT_NEAR(s.seconds_over_ac, 0.1, 1e-12);
  EXPECT_EQ(s.rung_counts.at("ipopt"), 2);
  EXPECT_EQ(s.rung_counts.at("slsqp"), 1);
  EXPECT_DOUBLE_EQ(s.solve_ms_p50, 4.0);
  EXPECT_DOUBLE_EQ(s.solve_ms_max, 6.0);
  EXPECT_FALSE(s.min_gap_m.has_value());
  EXPECT_FALSE(s.min_ttc_s.has_value());
}

TEST(Metrics, LateralAccelerationOnTheLanesIsSummarisedLikeOnTheGuideLine) {
  MetricsAccumulator m(2.0, 0.1);
  StepRow a = row(0.1, 10.0, 0.0, 0.01);
  a.kappa_lane = 0.025;  // the lane turns sharper than the guide line here
  StepRow b = row(0.2, 10.0, 0.0, 0.0);
  b.kappa_lane = -0.01;
  EXPECT_NEAR(m.add(a).ac_lane, 2.5, 1e-12);
  EXPECT_NEAR(m.add(b).ac_lane, -1.0, 1e-12);
  const RunMetrics s = m.summary();
  EXPECT_NEAR(s.max_abs_ac_lane, 2.5, 1e-12);
  EXPECT_NEAR(s.rms_ac_lane, std::sqrt((6.25 + 1.0) / 2.0), 1e-12);
  EXPECT_NEAR(s.seconds_over_ac_lane, 0.1, 1e-12);
  EXPECT_NEAR(s.max_abs_ac, 1.0, 1e-12);
  EXPECT_NEAR(s.seconds_over_ac, 0.0, 1e-12);
}

TEST(Metrics, PlanningCpuTimeIsSummarisedApartFromTheWallTime) {
  MetricsAccumulator m(2.0, 0.1);
  for (int i = 0; i < 100; ++i) {
    StepRow r = row(0.1 * (i + 1), 10.0, 0.0, 0.0, "stagewise", i == 99 ? 40.0 : 1.0);  // one preempted step
    r.solve_cpu_ms = 0.5 + 0.01 * i;
    m.add(r);
  }
  m.add(row(10.1, 10.0, 0.0, 0.0, "sumo", 0.0));  // not a planning step
  const RunMetrics s = m.summary();
  EXPECT_NEAR(s.solve_cpu_ms_p50, 0.995, 1e-9);
  EXPECT_NEAR(s.solve_cpu_ms_p99, 1.4801, 1e-9);
  EXPECT_GT(s.solve_ms_p99, 1.0);  // the wall time's p99 carries the preempted step
}

// A vehicle that left keeps its summary, not its steps (MetricsAccumulator::freeze): the
// same figures, bit for bit, as before it was frozen, and as from every row's value.
TEST(Metrics, FrozenSummaryIsTheSameAsBefore) {
  MetricsAccumulator m(2.0, 0.1);
  const double as[] = {-0.3, 1.7, -2.2, 0.4, 1.7, -2.2, 0.9};
  double sum_a2 = 0.0;
  for (int i = 0; i < 7; ++i) {
    StepRow r = row(0.1 * (i + 1), 8.0 + i, as[i], 0.01 * (i - 3), i == 3 ? "sumo" : "stagewise", 1.0 + i);
    r.solve_cpu_ms = 0.5 * i;
    r.kappa_lane = 0.02 * (3 - i);
    m.add(r);
    m.add_solver_ms(0.25 * i);
    sum_a2 += as[i] * as[i];
  }
  const RunMetrics before = m.summary();
  m.freeze();
  const RunMetrics after = m.summary();
  EXPECT_EQ(m.steps(), 7);
  EXPECT_EQ(before.steps, after.steps);
  EXPECT_EQ(before.max_a, 1.7);
  EXPECT_EQ(before.min_a, -2.2);
  EXPECT_EQ(before.rms_a, std::sqrt(sum_a2 / 7.0));  // the same order of operations
  for (auto field : {&RunMetrics::travel_time_s, &RunMetrics::max_abs_a, &RunMetrics::rms_a, &RunMetrics::max_a,
                     &RunMetrics::min_a, &RunMetrics::max_abs_jerk, &RunMetrics::rms_jerk, &RunMetrics::max_abs_ac,
                     &RunMetrics::rms_ac, &RunMetrics::seconds_over_ac, &RunMetrics::max_abs_ac_lane,
                     &RunMetrics::rms_ac_lane, &RunMetrics::seconds_over_ac_lane, &RunMetrics::solve_ms_p50,
                     &RunMetrics::solve_ms_p99, &RunMetrics::solve_ms_max, &RunMetrics::solve_cpu_ms_p50,
                     &RunMetrics::solve_cpu_ms_p99, &RunMetrics::solver_ms_p50, &RunMetrics::solver_ms_p99})
    EXPECT_EQ(before.*field, after.*field);
  EXPECT_GT(after.solve_ms_p99, 0.0);
  EXPECT_GT(after.solver_ms_p99, 0.0);
  EXPECT_EQ(before.rung_counts, after.rung_counts);
}

TEST(Metrics, BaselineStepsDoNotCountAsSolves) {
  MetricsAccumulator m(2.0, 0.1);
  m.add(row(0.1, 10.0, 0.0, 0.0, "sumo", 0.0));
  EXPECT_DOUBLE_EQ(m.summary().solve_ms_p99, 0.0);
  EXPECT_EQ(m.summary().rung_counts.at("sumo"), 1);
}

TEST(Metrics, GapAndTimeToCollision) {
  EXPECT_NEAR(time_to_collision(20.0, 15.0, 5.0), 2.0, 1e-12);
  EXPECT_TRUE(std::isinf(time_to_collision(20.0, 5.0, 15.0)));
  EXPECT_TRUE(std::isinf(time_to_collision(kNoValue, 15.0, 5.0)));
  MetricsAccumulator m(2.0, 0.1);
  StepRow a = row(0.1, 15.0, 0.0, 0.0);
  a.gap = 20.0;
  a.ttc = 2.0;
  m.add(a);
  StepRow b = row(0.2, 15.0, 0.0, 0.0);
  b.gap = 12.0;  // no ttc: leader faster
  m.add(b);
  const RunMetrics s = m.summary();
  EXPECT_DOUBLE_EQ(*s.min_gap_m, 12.0);
  EXPECT_DOUBLE_EQ(*s.min_ttc_s, 2.0);
}

TEST(Metrics, PercentileInterpolatesLinearly) {
  EXPECT_DOUBLE_EQ(percentile({}, 50.0), 0.0);
  EXPECT_DOUBLE_EQ(percentile({3.0, 1.0, 2.0}, 50.0), 2.0);
  EXPECT_DOUBLE_EQ(percentile({1.0, 2.0, 3.0, 4.0}, 50.0), 2.5);
  std::vector<double> hundred;
  for (int i = 1; i <= 100; ++i) hundred.push_back(i);
  EXPECT_NEAR(percentile(hundred, 99.0), 99.01, 1e-9);
  EXPECT_DOUBLE_EQ(percentile(hundred, 100.0), 100.0);
}

class WriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("inlane_metrics_test_" + std::to_string(::getpid()) + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(WriterTest, StepsCsvHasTheIssueHeaderAndNoNan) {
  const std::string path = (dir_ / "steps.csv").string();
  {
    StepsCsvWriter w(path);
    StepRow r = row(0.1, 10.0, 0.5, 0.02, "sumo", 0.0);
    r.ttc = kNoValue;
    r.gap = std::nan("");
    w.write(r);
  }
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  EXPECT_EQ(header, "t,s,x,y,v,a,jerk,kappa,ac,ac_lane,speed_limit,v_envelope,gap,ttc,rung,solve_ms,solve_cpu_ms");
  EXPECT_EQ(line.find("nan"), std::string::npos);
  EXPECT_NE(line.find("inf"), std::string::npos);
  EXPECT_NE(line.find(",sumo,"), std::string::npos);
  int commas = 0;
  for (char c : line) commas += c == ',';
  EXPECT_EQ(commas, 16);
}

TEST_F(WriterTest, SummaryJsonHasTheIssueKeysAndNullsForMissingValues) {
  RunSummary s;
  s.complete = false;
  s.reason = "ego vanished";
  s.metrics.max_abs_ac = std::numeric_limits<double>::infinity();  // never reaches JSON as inf
  const std::string path = (dir_ / "summary.json").string();
  write_summary_json(path, s);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::ifstream in(path);
  const auto j = nlohmann::json::parse(in);
  for (const char* key : {"complete", "reason", "travel_time_s", "distance_m", "max_abs_a", "rms_a",
                          "max_abs_jerk", "rms_jerk", "max_abs_ac", "rms_ac", "seconds_over_ac", "min_gap_m",
                          "min_ttc_s", "collisions", "rung_counts", "solve_ms_p50", "solve_ms_p99", "solve_ms_max",
                          "solve_cpu_ms_p50", "solve_cpu_ms_p99",
                          "steps", "wall_s", "realtime_factor", "status_counts", "budget_overruns", "max_abs_ac_lane",
                          "rms_ac_lane", "seconds_over_ac_lane"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j["complete"].get<bool>());
  EXPECT_EQ(j["reason"], "ego vanished");
  EXPECT_TRUE(j["min_gap_m"].is_null());
  EXPECT_TRUE(j["max_abs_ac"].is_null());
  EXPECT_DOUBLE_EQ(j["limits"]["ac_max"].get<double>(), 2.0);
}

}  // namespace
}  // namespace inlane::sim
