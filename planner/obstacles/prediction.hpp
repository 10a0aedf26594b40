#pragma once
// Predicted trajectories of other vehicles, as the planner sees them: plain data.
// The SUMO side fills these from libsumo; tests and the CLI build them directly.
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace inlane {

// Pose of a vehicle's CENTRE (not its front bumper) at time t_s on the planner's clock
// (the same clock as TimeGrid: t = 0 is "now").
struct PredictedPose {
  double t_s = 0.0;
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;  // rad, counter-clockwise from +x
};

// Who gives way where this vehicle's path crosses the ego's (the traffic rules at the
// junction they both approach, when the caller knows them).
enum class RightOfWay {
  Unknown,   // the path-time graph decides from the dynamics alone
  Obstacle,  // the ego must give way: never pass ahead of it if it can stop behind
  Ego,       // it gives way to the ego: a crossing does not bound the ego's plan
};

// One predicted vehicle. poses are in strictly increasing t_s. Outside
// [poses.front().t_s, poses.back().t_s] the vehicle is absent (not yet seen, or it has
// left the scene): it blocks nothing then.
struct PredictedVehicle {
  std::string id;
  double length = 5.0;  // m, bumper to bumper
  double width = 1.8;   // m
  std::vector<PredictedPose> poses;
  RightOfWay right_of_way = RightOfWay::Unknown;
  // Where the ego waits when it gives way to this vehicle by right of way (a junction's
  // stop line or a wait point inside it), as the guide-line s of the ego's front bumper;
  // unset: just behind the conflict, by the buffer.
  std::optional<double> yield_line_s;
  // Where on the guide line its footprint may block (guide-line s of the ego's front):
  // blocked intervals wholly outside [block_from_s, block_to_s] are dropped (the caller
  // knows from the lanes where the paths meet, e.g. a crossing's conflict zone).
  double block_from_s = -std::numeric_limits<double>::infinity();
  double block_to_s = std::numeric_limits<double>::infinity();
  // It stands before its link into the junction and gives way there (RightOfWay::Ego):
  // ignored even if its footprint touches the ego's corridor at the first grid time
  // (at a tight junction corner a car waiting at its stop line can), so that the two do
  // not wait for each other.
  bool waits_at_link = false;
  // Widens the ego's corridor on each side for this vehicle only (m, >= 0): the caller
  // knows that where the two may meet, the ego's body can be this far off the guide line
  // (SUMO drives the ego on its lanes' centre lines, which the smoothed line leaves by
  // decimetres, and checks collisions there).
  double lateral_margin_m = 0.0;
};

}  // namespace inlane
