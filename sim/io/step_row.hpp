#pragma once
// One row of steps.csv: the ego at the end of one SUMO step.
#include <limits>
#include <string>

namespace inlane::sim {

constexpr double kNoValue = std::numeric_limits<double>::infinity();

struct StepRow {
  double t = 0.0;            // SUMO time, s
  double s = 0.0;            // arc length on the current guide line, m
  double x = 0.0;            // front bumper, m
  double y = 0.0;
  double v = 0.0;            // m/s
  double a = 0.0;            // m/s^2, SUMO's acceleration of the last step
  double jerk = 0.0;         // m/s^3, difference of a over the step (0 on the first row)
  double kappa = 0.0;        // 1/m, guide-line curvature at s
  double ac = 0.0;           // m/s^2, v^2 kappa
  // 1/m, curvature of the lane shape the car is on at its lane position
  // (planner/geometry/lane_curvature.hpp: a vertex's turn spread over its half segments)
  double kappa_lane = 0.0;
  double ac_lane = 0.0;      // m/s^2, v^2 kappa_lane
  double speed_limit = 0.0;  // m/s, lane limit
  double v_envelope = kNoValue;  // m/s, curvature/limit/braking envelope at s (inf: none)
  double gap = kNoValue;     // m, bumper to bumper to the leader (inf: no leader)
  double ttc = kNoValue;     // s, gap / closing speed (inf: not closing)
  std::string rung = "sumo"; // which planner rung commanded this step, or "sumo"
  double solve_ms = 0.0;     // planner wall time this step
  // The planning thread's CPU time for the same work: what the planner costs, apart from
  // the preemption a loaded machine adds to solve_ms.
  double solve_cpu_ms = 0.0;
};

// Header of steps.csv, in column order (issue 7).
constexpr const char* kStepsCsvHeader = "t,s,x,y,v,a,jerk,kappa,ac,ac_lane,speed_limit,v_envelope,gap,ttc,rung,solve_ms,solve_cpu_ms";

// Time to collision with a leader gap_m ahead; inf when not closing in.
double time_to_collision(double gap_m, double speed_mps, double leader_speed_mps);

}  // namespace inlane::sim
