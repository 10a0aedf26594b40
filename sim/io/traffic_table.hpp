#pragma once
// Every vehicle's comfort metrics, controlled or not, from one sample per vehicle and
// step (sim/sumo/traffic_observer.hpp takes them from libsumo): the same definitions as
// a controlled vehicle's (sim/io/metrics.hpp): a_c on the lanes = v^2 kappa_lane, jerk =
// the step's change of a over the step length (0 on a vehicle's first step), seconds
// over a_c,max counted per step.
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace inlane::sim {

struct TrafficSample {
  std::string id;
  double t = 0.0;           // SUMO time at the end of the step
  double v = 0.0;           // m/s
  double a = 0.0;           // m/s^2, SUMO's acceleration of the step
  double kappa_lane = 0.0;  // 1/m, the lane shape's curvature at the front bumper
  double gap_m = std::numeric_limits<double>::quiet_NaN();  // bumper to bumper; NaN: no leader seen
  double odometer_m = 0.0;  // SUMO's distance driven since departure
};

struct TrafficVehicleRow {
  std::string id, vtype;
  bool controlled = false;
  double first_t = 0.0, last_t = 0.0;
  int steps = 0;
  double travel_time_s = 0.0, distance_m = 0.0;
  double max_abs_ac_lane = 0.0, rms_ac_lane = 0.0, seconds_over_ac_lane = 0.0;
  double rms_jerk = 0.0, max_abs_jerk = 0.0;
  std::optional<double> min_gap_m;
};

class TrafficTable {
 public:
  TrafficTable(double ac_limit_mps2, double step_s);
  // vtype and controlled are taken the first time a vehicle is seen.
  void add(const TrafficSample& sample, const std::string& vtype, bool controlled);
  // One row per vehicle, in order of first appearance.
  std::vector<TrafficVehicleRow> rows() const;
  std::size_t vehicles() const { return order_.size(); }

 private:
  struct Accumulator {
    TrafficVehicleRow row;
    double sum_ac2 = 0.0, sum_jerk2 = 0.0, prev_a = 0.0;
    int over = 0;
  };
  double ac_limit_mps2_;
  double step_s_;
  std::map<std::string, std::size_t> index_;
  std::vector<Accumulator> order_;
};

constexpr const char* kTrafficCsvHeader =
    "id,vtype,controlled,depart,last_seen,travel_time,distance,max_abs_ac_lane,rms_ac_lane,seconds_over_ac_lane,"
    "rms_jerk,max_abs_jerk,min_gap";

// DIR/traffic.csv: the header above, one row per vehicle (min_gap empty: never had a leader).
std::string traffic_csv(const std::vector<TrafficVehicleRow>& rows);

}  // namespace inlane::sim
