#pragma once
// The lanes a vehicle will drive, in order, internal junction lanes included, and their
// concatenated centre-line shape. Built from plain lane data (lane_info.hpp), so it is
// testable without SUMO.
#include <optional>
#include <string>
#include <vector>

#include "sim/sumo/lane_info.hpp"
#include "sim/sumo/polyline.hpp"

namespace inlane::sim {

struct LaneSpan {
  std::string lane_id;
  double start_s = 0.0;         // arc length of the lane's first shape point on the polyline
  double shape_length_m = 0.0;  // length of its shape
  double lane_length_m = 0.0;   // SUMO's length (lane positions are in these units)
  double path_m_per_lane_m = 1.0;  // path arc length per unit of lane position
  double speed_limit_mps = 0.0;
  bool internal = false;
};

struct LaneSequence {
  std::vector<LaneSpan> lanes;
  Polyline path;                  // starts at first_lane_pos_m on lanes.front()
  double first_lane_pos_m = 0.0;  // lane position on lanes.front() where the path starts
  bool complete = true;           // false when a link to the next lane was missing

  double length() const { return path.length(); }
  std::vector<std::string> lane_ids() const;
  int index_of(const std::string& lane_id, int from = 0) const;  // -1 when absent
  // Arc length on path of a lane position (SUMO units); nullopt if the lane is absent.
  std::optional<double> s_at(const std::string& lane_id, double lane_pos_m, int from = 0) const;
  // Speed limit of the lane that holds arc length s (the last lane beyond the end).
  double speed_limit_at(double s) const;
};

// Lane ids from current_lane along `continuation` (the normal lanes of SUMO's best-lane
// continuation; a leading copy of current_lane is skipped), with the internal lanes of
// every junction in between, found from the lanes' links. SUMO's continuation can end
// early (at a <stop>, or after its look-ahead): the chain then follows the remaining
// route edges (route_edges_ahead: the edges after the current one), taking the first
// link into each, until it is max_length_m long. complete=false when no link leads on.
struct LaneChain {
  std::vector<std::string> lane_ids;
  bool complete = true;          // every lane asked for was reached
  bool reaches_route_end = false;  // the chain's last lane is on the route's last edge
};
LaneChain chain_lanes(const std::string& current_lane, const std::vector<std::string>& continuation,
                      const LaneLookup& lanes, const std::vector<std::string>& route_edges_ahead = {},
                      double max_length_m = 1e300);

// The shape of lane_ids from start_lane_pos_m on the first lane, cut once it is at
// least min_length_m long (whole lanes are kept up to that point, the last one is cut).
LaneSequence make_lane_sequence(const std::vector<std::string>& lane_ids, const LaneLookup& lanes,
                                double start_lane_pos_m, double min_length_m);

}  // namespace inlane::sim
