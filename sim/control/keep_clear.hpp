#pragma once
// Keep the junction clear: SUMO's drivers do not drive into a junction they would have
// to stand in (its junction model holds a car before the link unless the lanes behind
// the junction have room for it, and a left turner that finds no gap waits at the
// stop line rather than inside). A car standing inside is driven into by foes whose
// links open after the ego's closed (town, seed 42: the ego waited 15 s at a left-turn
// wait point through the crossing street's green; 35 collision steps). The planner
// therefore tries each plan; when it would stand inside the next junction and the ego
// can still wait before it, it plans again with the stop line as a bound. Only at an
// intersection (JunctionSpan::has_foes): SUMO's junction-blocking check is for links
// with foes, and a car standing in a diverge or a bend's joint blocks nobody.
#include <optional>
#include <vector>

#include "planner/speed/plan_result.hpp"
#include "planner/speed/speed_planner.hpp"
#include "sim/sumo/lane_info.hpp"
#include "sim/sumo/neighbour_relations.hpp"

namespace inlane::sim {

struct KeepClearOptions {
  bool enabled = true;
  double standing_speed_mps = 0.5;  // slower than this inside the junction counts as standing in it
  double wait_decel_mps2 = 2.0;     // the ego waits only if this braking stops it before the line
  double stop_margin_m = 0.2;       // it waits this far before the stop line
  double standing_travel_m = 1.0;   // a neighbour predicted to move less within the horizon stands
  // near_intersection: lost speed weighs at least 0.1 (comfort 0.007, sport 1). Town
  // comfort, seed 42: 0 collisions, 194.8 s (330 s before); sport's weight made comfort
  // sport-like near every junction (RMS jerk on scurve-traffic 0.10 before, 0.58 at 1,
  // 0.25 at 0.1; signal 0.12, 0.40, 0.23).
  double junction_ref_speed_weight = 0.1;
};

// Whether the ego is inside an intersection (an internal lane with foes) or the next one
// begins within reach_m: Phase II then plans with at least junction_ref_speed_weight on
// lost speed. The comfort preset's weights (the paper's) trade 1 m/s² of lateral
// acceleration against much lost speed, so that it took town's left turns (kappa 0.2)
// at 1.2 m/s and needed 15 s to clear one, through the end of its green.
bool near_intersection(const std::optional<JunctionSpan>& span, const LaneInfo* ego_lane, double s0_m,
                       double reach_m);

// Whether the plan stands inside `span`: a grid point slower than the standing speed with
// the front past the stop line and the rear not yet out of the junction.
bool stands_inside(const std::vector<TrajectoryPoint>& plan, const JunctionSpan& span, double ego_length_m,
                   double standing_speed_mps);

// Whether a standing vehicle bounds the ego's front (path-time graph s_max) to a point
// inside `span`: it stands in the junction in the ego's path (a U-turner at its internal
// wait point: a10kw 21432419, osm-town 1560223636), and the ego would end up standing
// inside behind it, on its foes' lanes; the U-turner waits for the ego there (SUMO's
// internal junction sees a car on its foe lane), and the two wait for each other.
// standing[j]: obstacle j does not move within the horizon. A moving leader through the
// junction is followed as before.
bool blocked_inside(const std::vector<double>& s_max, const std::vector<int>& s_max_obstacle,
                    const std::vector<bool>& standing, const JunctionSpan& span, double ego_length_m);

// Whether the plan enters `span` and its bound at the horizon's end holds the front inside
// it behind an obstacle that stands there (s_max set by an obstacle, within still_m over
// the last still_s): the plan need not rest inside within the horizon (stands_inside),
// but it must stop short of that bound after it. A left-turner starting at the ego's
// green reaches its wait point in the ego's path 4 s later; the plan from rest at the
// line reached the bound only at the horizon's end, at 3.7 m/s, so the ego entered and
// stood behind it for 125 s on its foes' lanes (osm-town soak, soak664 behind soak698).
bool ends_held_inside(const std::vector<TrajectoryPoint>& plan, const std::vector<double>& s_max,
                      const std::vector<int>& s_max_obstacle, const JunctionSpan& span, double ego_length_m,
                      double dt_s, double still_s = 1.0, double still_m = 0.1);

// Whether braking at wait_decel stops the front before the waiting line.
bool can_wait_before(const JunctionSpan& span, double s0_m, double v0_mps, const KeepClearOptions& options);

// The plan's bounds with the front held at the waiting line before the junction.
void hold_before_junction(SpeedPlannerInput& input, const JunctionSpan& span, const KeepClearOptions& options);

// The hold as a rest at the waiting line once it is near (within half the horizon's
// travel + 15 m, as a signal's stop): the Stop task on a horizon shrunk towards the time
// a steady slow-down needs (2 d / v + 1 s, at least min_horizon_s), the bounds cut to
// it. A bound alone let the plan reach the line only at the horizon's end, so the car
// crept towards it for many seconds, and a creeping car is a link request: the car
// standing at the wait point the hold is for waited for it (osm-town's cluster
// junction: 18 s at 0.1-0.5 m/s, tests/reliability/junction_waitpoint).
void rest_at_waiting_line(SpeedPlannerInput& input, const JunctionSpan& span, const KeepClearOptions& options,
                          double min_horizon_s);

}  // namespace inlane::sim
