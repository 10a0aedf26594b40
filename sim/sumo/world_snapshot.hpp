#pragma once
// What the loop reads from SUMO each step, as plain structs (no libsumo types), so that
// everything downstream (lane sequence, predictor, metrics) is testable without SUMO.
#include <string>
#include <vector>

#include "planner/geometry/point2.hpp"

namespace inlane::sim {

using Point2 = inlane::Point2;

// SUMO reports the FRONT bumper position; heading is mathematical (rad, x axis, CCW).
struct VehicleState {
  std::string id;
  double x = 0.0;
  double y = 0.0;
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;
  double length_m = 5.0;
  double width_m = 1.8;
  std::string lane_id;
  double lane_pos_m = 0.0;
  std::vector<std::string> continuation_lanes;  // Vehicle::getBestLanes for the current lane
  std::vector<std::string> route_edges_ahead;   // route edges after the current one
};

struct EgoState : VehicleState {
  std::string edge_id;
  int route_index = 0;
  int route_size = 0;
  double allowed_speed_mps = 0.0;  // lane speed limit x speed factor, as SUMO applies it
  double min_gap_m = 2.5;
  // The lane of the current edge that continues along the route (SUMO's best lane,
  // bestLaneOffset 0) and its continuation: where the ego must change to.
  std::string best_lane_id;
  std::vector<std::string> best_continuation_lanes;
};

// A neighbour, with the lanes it will drive (its own best-lane continuation and route).
struct NeighbourState : VehicleState {
  // Distance from its front to the stop line of a red or yellow light ahead of it
  // (negative: none); it is predicted to wait there.
  double red_light_ahead_m = -1.0;
  // Lane changing (read only for vehicles on an edge of the ego's route): the lane SUMO's
  // lane-change model is moving it to (empty: none), and its offset from its lane's
  // centre (m, positive left; non-zero with the sublane or continuous models).
  std::string change_target_lane;
  double lateral_offset_m = 0.0;
};

// A red or yellow light ahead on the ego's route.
struct SignalAhead {
  std::string tls_id;
  double distance_m = 0.0;  // from the ego's front bumper to the stop line
  char state = 'r';         // SUMO's link state letter: r, y, G, g, ...
};

// A <stop> of the ego's route still to be served.
struct StopAhead {
  std::string lane_id;
  double end_pos_m = 0.0;
  double duration_s = 0.0;
};

struct WorldSnapshot {
  double time_s = 0.0;
  EgoState ego;
  std::vector<NeighbourState> neighbours;
  std::vector<SignalAhead> signals;
  std::vector<StopAhead> stops;
  double leader_gap_m = -1.0;  // bumper to bumper; negative when no leader in range
  double leader_speed_mps = 0.0;
  std::string leader_id;
};

}  // namespace inlane::sim
