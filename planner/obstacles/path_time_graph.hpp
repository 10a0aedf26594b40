#pragma once
// The paper's path-time obstacle graph ("Safety"): predicted footprints projected onto
// the guide line at each planning time, one pass-behind / pass-ahead decision per
// obstacle from simple heuristics on the dynamics, and the resulting free interval
// s_free(t_i) = [s_min_i, s_max_i] for the ego's FRONT bumper, which Phase II enforces.
#include <string>
#include <vector>

#include "planner/obstacles/footprint.hpp"
#include "planner/geometry/guide_line.hpp"
#include "planner/solvers/nlp.hpp"
#include "planner/obstacles/prediction.hpp"

namespace inlane {

// Planning times t_i = t0_s + i * dt_s, i = 0 .. num_points - 1 (Phase II's grid).
struct TimeGrid {
  double t0_s = 0.0;
  double dt_s = 0.1;
  int num_points = 81;
  double time(int i) const { return t0_s + dt_s * i; }
};

struct EgoGeometry {
  double length_m = 5.0;  // front bumper to rear bumper
  double width_m = 1.8;
};

struct PathTimeOptions {
  double standstill_buffer_m = 5.0;  // d0: gap kept at standstill
  double time_gap_s = 0.0;           // buffer = d0 + T_gap * v_obstacle (paper: 0)
  double lateral_margin_m = 0.0;     // widens the ego's corridor on each side
  // Beyond this offset a footprint point counts as outside the corridor whatever its
  // projection, and a vehicle's next projection starts globally (another leg may be near).
  double max_lateral_m = 6.0;
  // Ego limits used by the decision heuristics (Phase II's limits). Profiles start at
  // zero acceleration and ramp at ego_max_jerk_mps3 (the ego's a0 is not known here).
  double ego_max_speed_mps = 30.0;
  double ego_max_accel_mps2 = 2.0;
  double ego_max_decel_mps2 = 4.0;  // positive number
  double ego_max_jerk_mps3 = 4.0;
  // The ego passes ahead of a crossing or merging vehicle when it clears it (rear beyond
  // it by the buffer) with no more than this acceleration; otherwise it yields if it can
  // still stop behind, and only if it cannot, passes ahead with its full acceleration.
  double pass_ahead_accel_mps2 = 1.0;
  // A yield by right of way holds while full braking stops the ego within this much past
  // its bound: the bound sits a margin before where the rules stop the car, and a yield
  // that turned into passing ahead at the last moment would meet the other driver's
  // right of way (in SUMO, its junction model brakes the ego anyway).
  double right_of_way_stop_tolerance_m = 1.0;
};

// Which side of an obstacle the ego's plan goes.
enum class ObstacleDecision {
  Ignore,     // never bounds s: outside the corridor, behind the ego, already passed,
              // or it gives way to the ego
  Follow,     // stay behind a vehicle ahead in the lane (or cutting in): upper bound on s
  Yield,      // pass behind a vehicle entering/crossing the path: upper bound on s
  PassAhead,  // pass in front of it (it enters the path behind the ego): lower bound on s
};
const char* to_string(ObstacleDecision decision);

// Why the decision was taken (for the JSON summary and for debugging).
enum class DecisionReason {
  NeverInCorridor,   // no footprint overlaps the ego's corridor within the horizon
  BehindEgo,         // enters the corridor behind the ego, moving along it: its driver
                     // keeps the gap (the ego is not pushed by a tailgater)
  AheadInLane,       // in the corridor ahead of the ego from the first grid time
  EntersAhead,       // enters the corridor ahead of the ego (cut-in, oncoming)
  CanPassAhead,      // the ego clears it with at most pass_ahead_accel_mps2
  CannotPassAhead,   // the ego would need more than that, and can stop behind it
  CannotStopBehind,  // the ego cannot stop behind it but clears it at full acceleration
  Unavoidable,       // neither is possible within the limits: yield (safety first)
  Contradictory,     // its lower bound crossed another obstacle's upper bound: yield
  HasRightOfWay,     // crossing with the right of way over the ego, which can stop behind
                     // it at full braking
  GivesWay,          // crossing, but it gives way to the ego (RightOfWay::Ego)
  OverEgo,           // crossing where the ego already is (its footprint will cover the
                     // ego's body as it stands now): standing is a collision, only
                     // clearing it helps (PassAhead, must_clear)
};
const char* to_string(DecisionReason reason);

// Part of the guide line an obstacle's footprint covers at grid time t_i (no buffer).
struct BlockedRegion {
  int obstacle = 0;  // index into the predictions vector
  int time_index = 0;
  double t_s = 0.0;
  double s_lo = 0.0;
  double s_hi = 0.0;
};

struct ObstacleDecisionRecord {
  std::string id;
  ObstacleDecision decision = ObstacleDecision::Ignore;
  DecisionReason reason = DecisionReason::NeverInCorridor;
  int first_blocked_index = -1;  // grid indices of its first and last blocked time (-1: none)
  int last_blocked_index = -1;
  // Grid index where the blocked run the decision was taken on starts (-1: none); it and
  // every later blocked time bound s. Later than first_blocked_index when the vehicle was
  // first in the corridor behind the ego and came back ahead of it (an overtaker).
  int decision_index = -1;
  // PassAhead that the closed loop must keep even where it drops pass-ahead lower bounds
  // (OverEgo); never turned into Yield by a contradiction (s_min is capped instead).
  bool must_clear = false;
};

struct PathTimeGraph {
  TimeGrid grid;
  // Bounds on the ego's front-bumper arc length at each grid time. Free sides are
  // -kNlpInfinity / +kNlpInfinity (planner/solvers/nlp.hpp); always s_min[i] <= s_max[i].
  std::vector<double> s_min;
  std::vector<double> s_max;
  // Index of the obstacle that sets each bound (-1: none), for gaps and plots.
  std::vector<int> s_min_obstacle;
  std::vector<int> s_max_obstacle;
  std::vector<BlockedRegion> blocked;               // in time order per obstacle
  std::vector<ObstacleDecisionRecord> decisions;    // one per prediction, same order
  int contradictions_resolved = 0;  // PassAhead decisions turned into Yield (safety)
};

// Empty when the input is usable; otherwise a one-line message naming the field.
// (The line is checked by build_path_time_graph: it must not be empty.)
std::string validate_input(const EgoGeometry& ego, double ego_s_front0, double ego_v0,
                           const std::vector<PredictedVehicle>& predictions, const TimeGrid& grid,
                           const PathTimeOptions& options);

// Throws std::invalid_argument with validate_input()'s message on bad input.
// Rules (one decision per obstacle, taken where it first blocks the corridor, against
// the ego's constant-speed position there; a blocked run behind the ego followed by
// another run is skipped, so an overtaker is decided where it cuts back in):
// - moving along the line (|relative heading| <= 45 deg or >= 135 deg): wholly behind the
//   ego's rear -> Ignore; wholly ahead of its front -> Follow (same direction) or Yield
//   (oncoming); overlapping the ego -> resolved like a crossing vehicle;
// - crossing: PassAhead if the ego clears it gently, else Yield if it can stop behind,
//   else PassAhead at full acceleration, else Yield. A crossing vehicle with the right of
//   way (RightOfWay::Obstacle) is yielded to whenever full braking (no jerk ramp: the
//   rule's own test) stops the ego behind it, within right_of_way_stop_tolerance_m, even
//   where the jerk limit cannot (Phase II's slack then brakes as hard as allowed); the
//   bound is its yield_line_s instead of the buffer when that line is not yet passed and
//   lies before the vehicle. A crossing vehicle that gives way (RightOfWay::Ego) is
//   ignored unless it is already in the corridor at the first grid time (and not
//   waits_at_link). A footprint interval outside [block_from_s, block_to_s] never blocks.
// The ego cannot drive backwards (every plan's front stays at or beyond ego_s_front0):
// a footprint wholly behind the ego's front (s_hi <= ego_s_front0) gives no upper bound
// and is left out of the can-stop-behind tests (a bound below the ego's own position
// only makes it stand, which helps against nothing behind it or at its side), and an
// obstacle never reaching past the ego's front within the horizon is Ignore, BehindEgo.
// A footprint that reaches past the front still bounds s, below the front if the buffer
// says so: standing lets a car merging in beside the ego clear ahead. A crossing car
// (not giving way) whose footprint will cover the ego's body as it is now (s_lo <
// ego_s_front0 < s_hi + ego length) is PassAhead, OverEgo, must_clear: the ego is
// already in its path (Braunschweig: stopped inside a junction by an unavoidable yield,
// it was hit by the crossing car with priority).
// Upper bounds (Follow, Yield): s <= s_lo - buffer at every other blocked time. Lower bounds
// (PassAhead): s >= s_hi + buffer + ego length while the obstacle crosses (and at its
// first blocked time); once it runs along the lane behind the ego it is the follower's
// job. A lower bound above any upper bound turns that PassAhead into Yield, so
// s_min <= s_max always. Bounds may still be unreachable (a vehicle cutting in too
// close): Phase II's slack handles that and reports it.
PathTimeGraph build_path_time_graph(const GuideLine& line, const EgoGeometry& ego,
                                    double ego_s_front0, double ego_v0,
                                    const std::vector<PredictedVehicle>& predictions,
                                    const TimeGrid& grid, const PathTimeOptions& options = {});
// Same, with the line already sampled (reuse it while the guide line is unchanged).
PathTimeGraph build_path_time_graph(const LineProjector& projector, const EgoGeometry& ego,
                                    double ego_s_front0, double ego_v0,
                                    const std::vector<PredictedVehicle>& predictions,
                                    const TimeGrid& grid, const PathTimeOptions& options = {});

}  // namespace inlane
