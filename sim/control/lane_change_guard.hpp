#pragma once
// SUMO decides a controlled vehicle's lane changes; the planner commands its speed only.
// A change SUMO makes for speed gain, to keep right or to cooperate can put the car in a
// lane whose bend it is too fast for: the inner lane of a bend is the tighter one
// (tests/smoke/lane_change_bend: keepRight into the inner lane at 7.4 m/s, 2.40 m/s^2
// on the lane against a_c,max 2). Such a change cannot be undone by braking afterwards,
// so it is held before SUMO makes it: while braking from the car's state could not keep
// the lateral limit on a neighbour lane ahead (its lane shapes' curvature, read as the
// car's own lanes are, planner/geometry/lane_curvature.hpp), the car's non-strategic
// changes are switched off (laneChangeMode), and let through again once it has slowed or
// the bend is passed. Strategic changes stay SUMO's: the route needs them, and the guide
// line already follows the lane the car must change to when its own lane does not lead on
// (guide_line_tracker.cpp). No SUMO calls here; ControlledVehicle sets the mode.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "planner/geometry/lane_curvature.hpp"
#include "planner/speed/speed_limits.hpp"
#include "sim/sumo/lane_info.hpp"
#include "sim/sumo/world_snapshot.hpp"

namespace inlane::sim {

struct LaneChangeGuardOptions {
  SpeedLimits limits;    // a_c,max, and the braking of the check
  double horizon_s = 8.0;
  double dt_s = 0.1;
  // A neighbour lane is unsafe when braking would still reach a_c,max - margin on it
  // (the guide line a change brings reads the lane a little sharper than its shape does).
  double margin_mps2 = 0.1;
};

// Which neighbour lanes of the car's lane a change into would break the lateral limit.
struct LaneChangeHazard {
  bool left = false;   // lane index + 1
  bool right = false;  // lane index - 1
  bool any() const { return left || right; }
};

class LaneChangeGuard {
 public:
  LaneChangeGuard(const LaneChangeGuardOptions& options, LaneLookup lanes);
  // From the car's state (lane, lane position, speed, acceleration, route). A lane that
  // does not exist, or an internal lane, is no hazard. Lanes the lookup does not know
  // (it throws) count as missing.
  LaneChangeHazard assess(const EgoState& ego);

  // laneChangeMode with the cooperative, speed-gain and keep-right bits (2-7) cleared,
  // strategic and the rest as in `mode` (SUMO's TraCI laneChangeMode bit layout).
  static int held_mode(int mode) { return mode & ~0xFC; }

 private:
  bool unsafe(const EgoState& ego, const std::string& target_lane);
  bool exists(const std::string& lane_id);  // the lane lookup knows it (misses cached)
  // The lane's shape curvature in lane position (cached: lanes do not change).
  const std::vector<CurvatureSpan>& lane_spans(const std::string& lane_id);

  LaneChangeGuardOptions options_;
  LaneLookup lanes_;
  std::map<std::string, std::vector<CurvatureSpan>> spans_;
  std::set<std::string> missing_;
};

}  // namespace inlane::sim
