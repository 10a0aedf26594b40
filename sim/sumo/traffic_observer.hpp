#pragma once
// Reads every vehicle SUMO drives (controlled or not) after each step, so that fleets
// compare like with like: speed, acceleration, lane, lane position and odometer from
// libsumo (5 calls per vehicle, no subscription: in libsumo a getter is a function call,
// while subscription results are rebuilt as shared_ptr maps each step), the lane's
// curvature at the front bumper from the lane shape (planner/geometry/lane_curvature.hpp
// and lane_jogs.hpp, as the ego's "lanes" a_c: each lane's shape simplified alone, jogs
// read as their bridges), and the gap to the vehicle ahead on the same lane (bumper to
// bumper; a leader on the next lane is not seen, so min gaps at lane ends can read
// larger than a controlled vehicle's). Collisions of the step are counted once per
// pair of vehicles.
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "planner/geometry/lane_curvature.hpp"
#include "sim/io/traffic_table.hpp"

namespace inlane::sim {

class TrafficObserver {
 public:
  TrafficObserver(double ac_limit_mps2, double step_s);
  // After a SUMO step; `controlled` are the ids a controller drives.
  void step(double t_s, const std::set<std::string>& controlled);
  const TrafficTable& table() const { return table_; }
  int collisions() const { return static_cast<int>(collision_pairs_.size()); }
  // Those with a controlled vehicle on either side.
  int controlled_collisions() const;
  // DIR/traffic.csv and DIR/summary.json's "traffic" (sim/io/traffic_level.hpp);
  // complete / reason: how the run ended (what a run with no controlled vehicle reports).
  void write(const std::string& dir, bool complete, const std::string& reason) const;
  // vType -> SUMO's emission class of it (the HBEFA class tripinfo's emissions use).
  const std::map<std::string, std::string>& emission_classes() const { return emission_classes_; }

 private:
  struct LaneShape {
    std::vector<CurvatureSpan> spans;  // in shape arc length
    double shape_m_per_lane_m = 1.0;   // SUMO's lane length may differ from its shape's
  };
  const LaneShape& lane(const std::string& lane_id);

  struct Seen {
    std::string vtype;
    double length_m = 0.0;
  };
  double ac_limit_mps2_;
  TrafficTable table_;
  std::unordered_map<std::string, LaneShape> lanes_;
  std::unordered_map<std::string, Seen> seen_;
  std::map<std::string, std::string> emission_classes_;
  std::map<std::pair<std::string, std::string>, bool> collision_pairs_;  // -> a controlled one in it
};

}  // namespace inlane::sim
