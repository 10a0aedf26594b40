#include "sim/control/closed_loop.hpp"

#include <libsumo/libsumo.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "sim/io/metrics.hpp"
#include "sim/sumo/neighbour_relations.hpp"
#include "sim/io/stall_log.hpp"
#include "sim/io/run_artifacts.hpp"
#include "sim/io/steps_csv.hpp"
#include "sim/io/summary_json.hpp"

namespace inlane::sim {
namespace {

using Clock = std::chrono::steady_clock;

// A command and the speed SUMO then drove differ by more than this: SUMO clipped it.
constexpr double kClipTolerance_mps = 0.05;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

SpeedEnvelope make_envelope(const GuideLineTracker& guide, const ClosedLoopOptions& options) {
  SpeedEnvelopeOptions envelope_options;
  envelope_options.decel_mps2 = options.envelope_decel_mps2;
  return SpeedEnvelope(guide.planning_curvature(), guide.line().length(), options.limits,
                       guide.speed_limit_zones(), envelope_options);
}

NeighbourRelationOptions relation_options(const ClosedLoopOptions& options) {
  NeighbourRelationOptions out;
  out.predictor = options.predictor;
  out.ego_max_speed_mps = options.limits.v_max_mps;
  out.horizon_s = options.horizon_s;
  return out;
}

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO) == 1) {}
  void update(double t, double s, double v, const std::string& rung) {
    if (!enabled_ || seconds_since(last_) < 0.25) return;
    last_ = Clock::now();
    std::fprintf(stderr, "\rinlane sim: t %7.1f s  s %8.1f m  v %5.1f m/s  %-8s", t, s, v, rung.c_str());
    std::fflush(stderr);
    shown_ = true;
  }
  void finish() {
    if (shown_) std::fprintf(stderr, "\n");
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
  Clock::time_point last_ = Clock::now() - std::chrono::seconds(1);
};

}  // namespace

RunSummary run_closed_loop(const ClosedLoopOptions& options, Controller& controller) {
  const auto wall_start = Clock::now();
  RunSummary summary;
  summary.controller = options.controller_name;
  summary.preset = options.preset_name;
  summary.config = options.sumo.config_path;
  summary.command = options.command_line;
  summary.ego_id = options.ego_id;
  summary.horizon_s = options.horizon_s;
  summary.ac_limit_mps2 = options.limits.ac_max_mps2;
  summary.limits = options.limits;

  std::filesystem::create_directories(options.out_dir);
  StepsCsvWriter steps(options.out_dir + "/steps.csv");
  RunArtifacts artifacts(options.out_dir);
  const std::string summary_path = options.out_dir + "/summary.json";

  summary.reason = "the run did not finish (killed or crashed before writing its summary)";
  write_summary_json(summary_path, summary);
  summary.reason.clear();
  ProgressLine progress(options.progress);
  std::optional<MetricsAccumulator> metrics;
  StallLog stall_log;
  double neighbours_total = 0.0;
  double dropped_total = 0.0;
  double sim_start_s = 0.0;
  double sim_last_s = 0.0;
  try {
    SumoSessionOptions sumo_options = options.sumo;
    // SUMO must not stop before our end time; the user's own --end (later) still wins.
    if (options.end_s >= 0.0)
      sumo_options.sumo_args.insert(sumo_options.sumo_args.begin(), {"--end", csv_number(options.end_s + 1.0)});
    SumoSession session(sumo_options);
    summary.step_s = session.step_length_s();
    metrics.emplace(options.limits.ac_max_mps2, summary.step_s);
    const double end_s = options.end_s >= 0.0 ? options.end_s : session.end_time_s();
    sim_start_s = sim_last_s = session.time_s();

    LaneCache lanes;
    SumoWorldReader reader(options.ego_id, options.reader, lanes);
    GuideLineTrackerOptions guide_options = options.guide;
    if (options.auto_lookahead) {
      const double v_top = options.limits.v_max_mps;
      guide_options.lookahead_m =
          v_top * options.horizon_s + v_top * v_top / (2.0 * options.envelope_decel_mps2) + 20.0;
    }
    GuideLineTracker guide(guide_options, phase_one_builder(options.phase_one), lanes.lookup());
    NeighbourRelationAssessor assessor(relation_options(options), sumo_link_priority);
    SpeedEnvelope envelope;
    bool departed = false;
    std::optional<double> last_command;
    double last_odometer = 0.0;

    while (true) {
      // SUMO time is in whole milliseconds; compare with half a step of slack.
      if (end_s >= 0.0 && session.time_s() + 0.5 * summary.step_s >= end_s) {
        summary.complete = departed;
        summary.reason = departed ? "end time reached" : "the ego '" + options.ego_id + "' did not depart before the end time";
        break;
      }
      if (options.stop_requested && *options.stop_requested) {
        summary.reason = "interrupted by a signal at t = " + csv_number(session.time_s()) + " s";
        break;
      }
      session.step();
      const double t = session.time_s();
      sim_last_s = t;
      summary.collisions += departed ? reader.ego_collisions_last_step() : 0;
      const EgoPresence presence = reader.update_presence();
      if (presence == EgoPresence::NotYetDeparted) {
        if (t - sim_start_s > options.depart_timeout_s) {
          summary.reason = "the ego '" + options.ego_id + "' did not depart within " +
                           std::to_string(static_cast<int>(options.depart_timeout_s)) + " s of simulation time";
          break;
        }
        if (libsumo::Simulation::getMinExpectedNumber() == 0) {
          summary.reason = "the simulation has no vehicles left and the ego '" + options.ego_id + "' never departed";
          break;
        }
        continue;
      }
      if (presence == EgoPresence::Arrived) {
        summary.complete = reader.on_last_route_edge();
        summary.reason = summary.complete ? "ego arrived at the end of its route"
                                          : "ego left the simulation before the end of its route";
        break;
      }
      if (presence == EgoPresence::Teleported || presence == EgoPresence::Vanished) {
        summary.reason = std::string("ego ") + to_string(presence) + " (SUMO removed it from the road) at t = " +
                         csv_number(t) + " s";
        break;
      }
      if (!departed) {
        departed = true;
        controller.on_departure(options.ego_id);
        last_odometer = libsumo::Vehicle::getDistance(options.ego_id);
      }

      const WorldSnapshot world = reader.read();
      const bool rebuilt = guide.update(world.ego);
      if (rebuilt) {
        envelope = make_envelope(guide, options);
        artifacts.write_guide_line(guide.line(), guide.route_offset_m(), guide.lanes().path.points());
        summary.guide_line_builds = guide.builds();
        summary.guide_line_ms_max = guide.max_build_ms();
      }
      const std::optional<double> previous_command = last_command;
      if (last_command && std::abs(world.ego.speed_mps - *last_command) > kClipTolerance_mps)
        ++summary.sumo_clipped_steps;

      const auto relations_start = Clock::now();
      const NeighbourRelations relations = assessor.assess(world, guide, rebuilt, lanes.lookup());
      const double relations_ms = 1e3 * seconds_since(relations_start);
      neighbours_total += static_cast<double>(world.neighbours.size());
      dropped_total += relations.dropped;
      ControlInput input{world, guide, envelope, rebuilt, summary.step_s, &artifacts, lanes.lookup(), &relations};
      ControlOutput command = controller.control(input);
      // The relations are the first part of a planning step (the baseline does not plan).
      if (command.speed_mps) command.solve_ms += relations_ms;
      if (command.speed_mps) libsumo::Vehicle::setSpeed(options.ego_id, *command.speed_mps);
      last_command = command.speed_mps;

      StepRow row;
      row.t = t;
      row.s = guide.route_offset_m() + guide.ego_s();
      row.x = world.ego.x;
      row.y = world.ego.y;
      row.v = world.ego.speed_mps;
      row.a = world.ego.accel_mps2;
      row.kappa = guide.line().kappa(guide.ego_s());
      row.kappa_lane = guide.ego_lane_kappa();
      row.speed_limit = guide.speed_limit_at(guide.ego_s());
      row.v_envelope = envelope.empty() ? kNoValue : envelope.speed(guide.ego_s());
      if (world.leader_gap_m >= 0.0) {
        row.gap = world.leader_gap_m;
        row.ttc = time_to_collision(world.leader_gap_m, world.ego.speed_mps, world.leader_speed_mps);
      }
      row.rung = command.rung;
      row.solve_ms = command.solve_ms;
      const StepRow done = metrics->add(row);
      if (command.speed_mps) {
        metrics->add_solver_ms(command.solver_ms);
        metrics->add_status(command.status);
        if (command.past_budget) metrics->add_budget_overrun();
      }
      steps.write(done);
      const double odometer = libsumo::Vehicle::getDistance(options.ego_id);
      metrics->add_distance(std::max(0.0, odometer - last_odometer));
      last_odometer = odometer;
      const bool sumo_held = previous_command && *previous_command > world.ego.speed_mps + 0.01;
      const bool stalled =
          world.ego.speed_mps < kStallSpeedMps && stand_reason(world, relations, guide.ego_s(), sumo_held).empty();
      stall_log.add(stalled, t, summary.step_s, row.s, row.x, row.y, command.held_by, command.bound_ahead_m);
      progress.update(t, row.s, row.v, row.rung);
    }
  } catch (const std::exception& e) {
    summary.complete = false;
    summary.reason = e.what();
  }
  progress.finish();

  if (metrics) summary.metrics = metrics->summary();
  stall_log.finish();
  summary.stalled_s = stall_log.stalled_s();
  summary.stalls = static_cast<int>(stall_log.stalls().size());
  if (summary.metrics.steps > 0) {
    summary.neighbours_per_step = neighbours_total / summary.metrics.steps;
    summary.neighbours_dropped_per_step = dropped_total / summary.metrics.steps;
  }
  try {
    stall_log.write_csv(options.out_dir + "/stalls.csv");
  } catch (const std::exception& e) {
    if (summary.reason.empty() || summary.complete) summary.reason = e.what();
    summary.complete = false;
  }
  summary.wall_s = seconds_since(wall_start);
  summary.sim_time_s = sim_last_s - sim_start_s;
  summary.realtime_factor = summary.wall_s > 0.0 ? summary.sim_time_s / summary.wall_s : 0.0;
  write_summary_json(summary_path, summary);
  return summary;
}

}  // namespace inlane::sim
