#pragma once
// Liveness: the ego must never wait where SUMO's driver would go. A step is "stalled"
// when the ego stands (v < 0.1 m/s) with nothing that SUMO's rules make it wait for:
// no leader within 10 m on its lanes (SUMO's getLeader, or a car merging into them that
// is nearer the merge point than the ego), no red or yellow light within 10 m, no <stop>
// within 10 m, no foe with priority in (or about to enter) the junction it waits at (a
// priority foe arriving before the ego could clear the conflict from rest with 3 s to
// spare is about to enter). A
// neighbour that merges or crosses behind the ego (LaneRelation::Behind: it waits for the
// ego) is no reason.
// Stalls shorter than 1 s are not counted (a start from rest passes 0.1 m/s that late).
// Each stall is one row of DIR/stalls.csv with what bounded the plan.
#include <string>
#include <vector>

#include "sim/sumo/neighbour_relations.hpp"
#include "sim/sumo/world_snapshot.hpp"

namespace inlane::sim {

constexpr double kStallSpeedMps = 0.1;
constexpr double kStallExcuseRangeM = 10.0;  // a leader, light, stop or junction this near
constexpr double kMinStallS = 1.0;
constexpr double kFoeLookaheadS = 3.0;  // a priority foe this many seconds from the conflict
// ... plus the time the ego needs from rest to clear the conflict at this acceleration
// (the planner's gentle pass-ahead acceleration, PathTimeOptions::pass_ahead_accel_mps2).
constexpr double kClearAccelMps2 = 1.0;

// Why the ego may stand this step (empty: nothing, it is stalled if it stands).
// ego_s: its front on the guide line (relations.yield_line_s is in the same s).
// sumo_held: the last command was faster than SUMO then drove (its safe speed or junction
// model, which stay on for the ego, kept it at rest: SUMO's driver would wait too).
std::string stand_reason(const WorldSnapshot& world, const NeighbourRelations& relations, double ego_s,
                         bool sumo_held = false);

struct StallRecord {
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  double s_m = 0.0;  // route distance where it stood
  double x = 0.0;
  double y = 0.0;
  std::string held_by;  // what bounded the plan (ControlOutput::held_by), "sumo" for SUMO's driver
  double bound_ahead_m = -1.0;
  double duration_s() const { return t_end_s - t_start_s; }
};

class StallLog {
 public:
  // One step of length step_s ending at t_s; stalled: standing without a reason.
  void add(bool stalled, double t_s, double step_s, double s_m, double x, double y, const std::string& held_by,
           double bound_ahead_m);
  void finish();  // closes a stall still open at the end of the run
  double stalled_s() const;
  const std::vector<StallRecord>& stalls() const { return stalls_; }
  // stalls.csv: t_start,t_end,duration,s,x,y,held_by,bound_ahead_m (written atomically).
  void write_csv(const std::string& path) const;

 private:
  std::vector<StallRecord> stalls_;
  bool open_ = false;
  StallRecord current_;
};

}  // namespace inlane::sim
