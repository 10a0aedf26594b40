// The public API (sim/inlane/controller.hpp) in process: options are checked up front
// with the field named, the controller needs a running SUMO, and a caller's loop sees
// the vehicle wait, drive under the planner's command and end as finish()/abort() say.
// Each test runs in its own process (gtest_discover_tests), one libsumo run each.
#include <gtest/gtest.h>
#include <unistd.h>
#include <libsumo/libsumo.h>

#include <filesystem>
#include <string>

#include "sim/inlane/controller.hpp"

namespace {

namespace fs = std::filesystem;

std::string uturn_config() { return (fs::path(INLANE_SOURCE_DIR) / "routes" / "uturn.sumocfg").string(); }

void start_uturn() {
  libsumo::Simulation::start(inlane::sumo_command_line(uturn_config(), {"--seed", "42", "--no-warnings", "true"}));
}

bool starts_with(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

TEST(ControllerApi, DefaultOptionsAreValid) { EXPECT_EQ(inlane::validate(inlane::ControllerOptions{}), ""); }

TEST(ControllerApi, BadOptionsNameTheField) {
  inlane::ControllerOptions o;
  o.horizon_s = 0.0;
  EXPECT_TRUE(starts_with(inlane::validate(o), "horizon_s:")) << inlane::validate(o);
  o = {};
  o.vehicles.ids = {};
  EXPECT_TRUE(starts_with(inlane::validate(o), "vehicles.ids:")) << inlane::validate(o);
  o = {};
  o.planning.dt_s = 5.0;  // more than half the 8 s horizon
  EXPECT_TRUE(starts_with(inlane::validate(o), "planning.dt_s:")) << inlane::validate(o);
  o = {};
  o.limits.a_min_mps2 = 1.0;
  EXPECT_TRUE(starts_with(inlane::validate(o), "limits.a_min_mps2")) << inlane::validate(o);
  o = {};
  o.guide_line.knot_spacing_m = 0.1;
  EXPECT_TRUE(starts_with(inlane::validate(o), "guide_line.knot_spacing_m:")) << inlane::validate(o);
  EXPECT_THROW(inlane::Controller{o}, std::invalid_argument);
}

TEST(ControllerApi, NeedsARunningSimulation) {
  EXPECT_THROW(inlane::Controller{inlane::ControllerOptions{}}, std::logic_error);
}

TEST(ControllerApi, UnreadableConfigNamesTheFile) {
  try {
    inlane::sumo_command_line("/nonexistent/x.sumocfg");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.sumocfg"), std::string::npos) << e.what();
  }
}

TEST(ControllerApi, CallersLoopDrivesTheEgoWithThePlanner) {
  start_uturn();
  inlane::Controller controller(inlane::ControllerOptions{});  // ego, planner, no files
  ASSERT_TRUE(controller.vehicle("ego"));
  EXPECT_EQ(controller.vehicle("ego")->status, inlane::VehicleStatus::Waiting);
  EXPECT_FALSE(controller.vehicle("nobody"));
  constexpr int kSteps = 50;
  for (int i = 0; i < kSteps; ++i) {
    libsumo::Simulation::step();
    controller.step();
  }
  const auto ego = controller.vehicle("ego");
  ASSERT_TRUE(ego && ego->last);
  EXPECT_EQ(ego->status, inlane::VehicleStatus::Driving);
  EXPECT_EQ(ego->steps, kSteps);  // the ego departs at t = 0
  EXPECT_DOUBLE_EQ(ego->last->t, libsumo::Simulation::getTime());
  EXPECT_NE(ego->last->rung, "sumo");
  ASSERT_TRUE(ego->last->command_mps);
  EXPECT_FALSE(controller.finished());
  EXPECT_EQ(controller.summary().vehicles.at(0).steps, kSteps);

  const inlane::RunSummary summary = controller.finish();
  EXPECT_TRUE(summary.complete);
  EXPECT_EQ(summary.reason, "end time reached");
  ASSERT_EQ(summary.vehicles.size(), 1u);
  EXPECT_GT(summary.vehicles[0].distance_m, 10.0);
  EXPECT_LE(summary.vehicles[0].max_abs_ac, 2.05);
  EXPECT_NE(summary.vehicles[0].json.find("\"steps\": 50"), std::string::npos);
  EXPECT_NEAR(summary.sim_time_s, kSteps * 0.1, 1e-9);
  // The run is over: stepping on changes nothing.
  libsumo::Simulation::step();
  controller.step();
  EXPECT_EQ(controller.vehicle("ego")->steps, kSteps);
  EXPECT_EQ(controller.vehicle("ego")->status, inlane::VehicleStatus::Done);
  libsumo::Simulation::close();
}

// A vehicle that arrived frees what only driving needs (ControlledVehicle::release): its
// summary, taken the step it ended, stays the same until finish(), and it draws no path.
TEST(ControllerApi, AnArrivedVehicleKeepsItsSummaryUntilTheEnd) {
  start_uturn();
  inlane::Controller controller(inlane::ControllerOptions{});
  for (int i = 0; i < 600 && controller.vehicle("ego")->status != inlane::VehicleStatus::Done; ++i) {
    libsumo::Simulation::step();
    controller.step();
  }
  const auto ego = controller.vehicle("ego");
  ASSERT_EQ(ego->status, inlane::VehicleStatus::Done);
  ASSERT_TRUE(ego->complete) << ego->reason;
  ASSERT_TRUE(ego->last);
  EXPECT_TRUE(ego->last->planned_path.empty());
  const inlane::VehicleSummary at_arrival = controller.summary().vehicles.at(0);
  EXPECT_GT(at_arrival.steps, 100);
  EXPECT_GT(at_arrival.solve_ms_p99, 0.0);
  for (int i = 0; i < 10; ++i) {
    libsumo::Simulation::step();
    controller.step();
  }
  const inlane::VehicleSummary at_end = controller.finish().vehicles.at(0);
  EXPECT_EQ(at_end.steps, at_arrival.steps);
  EXPECT_EQ(at_end.distance_m, at_arrival.distance_m);
  EXPECT_EQ(at_end.max_abs_ac, at_arrival.max_abs_ac);
  EXPECT_EQ(at_end.rms_jerk, at_arrival.rms_jerk);
  EXPECT_EQ(at_end.solve_ms_p50, at_arrival.solve_ms_p50);
  EXPECT_EQ(at_end.solve_ms_p99, at_arrival.solve_ms_p99);
  EXPECT_EQ(at_end.solver_ms_p99, at_arrival.solver_ms_p99);
  EXPECT_EQ(at_end.rung_counts, at_arrival.rung_counts);
  libsumo::Simulation::close();
}

TEST(ControllerApi, AVehicleThatNeverDepartsEndsIncomplete) {
  start_uturn();
  inlane::ControllerOptions options;
  options.vehicles.ids = {"nobody"};
  options.driver = inlane::Driver::Sumo;
  inlane::Controller controller(options);
  for (int i = 0; i < 5; ++i) {
    libsumo::Simulation::step();
    controller.step();
  }
  EXPECT_EQ(controller.vehicle("nobody")->status, inlane::VehicleStatus::Waiting);
  const inlane::RunSummary summary = controller.finish();
  EXPECT_FALSE(summary.complete);
  EXPECT_NE(summary.reason.find("'nobody' did not depart"), std::string::npos) << summary.reason;
  EXPECT_EQ(summary.vehicles.at(0).steps, 0);
  libsumo::Simulation::close();
}

TEST(ControllerApi, AbortEndsTheRunIncompleteWithTheReasonAndWritesTheFiles) {
  start_uturn();
  const fs::path out = fs::temp_directory_path() / ("inlane_controller_api_test_abort_" + std::to_string(::getpid()));
  fs::remove_all(out);
  inlane::ControllerOptions options;
  options.out_dir = out.string();
  inlane::Controller controller(options);
  for (int i = 0; i < 10; ++i) {
    libsumo::Simulation::step();
    controller.step();
  }
  const inlane::RunSummary summary = controller.abort("stopped by the caller");
  EXPECT_FALSE(summary.complete);
  EXPECT_EQ(summary.reason, "stopped by the caller");
  EXPECT_EQ(controller.finish().reason, "stopped by the caller");  // the run already ended
  for (const char* file : {"steps.csv", "summary.json", "stalls.csv", "guide_line.csv", "plans.csv"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  libsumo::Simulation::close();
  fs::remove_all(out);
}

TEST(ControllerApi, SteppingAfterSumoClosedEndsTheVehicleInsteadOfThrowing) {
  start_uturn();
  inlane::Controller controller(inlane::ControllerOptions{});
  for (int i = 0; i < 3; ++i) {
    libsumo::Simulation::step();
    controller.step();
  }
  libsumo::Simulation::close();
  EXPECT_NO_THROW(controller.step());
  EXPECT_TRUE(controller.finished());
  const inlane::RunSummary summary = controller.finish();
  EXPECT_FALSE(summary.complete);
  EXPECT_EQ(summary.reason.rfind("SUMO ended or failed after t = ", 0), 0u) << summary.reason;  // getTime refused
  EXPECT_EQ(summary.vehicles.at(0).steps, 3);
}

}  // namespace
