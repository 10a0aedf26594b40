#include "sim/io/traffic_table.hpp"

#include <algorithm>
#include <sstream>

#include "sim/io/steps_csv.hpp"

namespace inlane::sim {

TrafficTable::TrafficTable(double ac_limit_mps2, double step_s) : ac_limit_mps2_(ac_limit_mps2), step_s_(step_s) {}

void TrafficTable::add(const TrafficSample& s, const std::string& vtype, bool controlled) {
  auto [it, inserted] = index_.emplace(s.id, order_.size());
  if (inserted) {
    order_.emplace_back();
    order_.back().row.id = s.id;
    order_.back().row.vtype = vtype;
    order_.back().row.controlled = controlled;
    order_.back().row.first_t = s.t;
  }
  Accumulator& acc = order_[it->second];
  TrafficVehicleRow& row = acc.row;
  const double jerk = row.steps == 0 ? 0.0 : (s.a - acc.prev_a) / step_s_;
  const double ac = s.v * s.v * s.kappa_lane;
  acc.prev_a = s.a;
  acc.sum_ac2 += ac * ac;
  acc.sum_jerk2 += jerk * jerk;
  acc.over += std::abs(ac) > ac_limit_mps2_ ? 1 : 0;
  row.max_abs_ac_lane = std::max(row.max_abs_ac_lane, std::abs(ac));
  row.max_abs_jerk = std::max(row.max_abs_jerk, std::abs(jerk));
  if (std::isfinite(s.gap_m)) row.min_gap_m = std::min(row.min_gap_m.value_or(s.gap_m), s.gap_m);
  row.distance_m = std::max(row.distance_m, s.odometer_m);
  row.last_t = s.t;
  ++row.steps;
}

std::vector<TrafficVehicleRow> TrafficTable::rows() const {
  std::vector<TrafficVehicleRow> out;
  out.reserve(order_.size());
  for (const Accumulator& acc : order_) {
    TrafficVehicleRow row = acc.row;
    const double n = std::max(1, row.steps);
    // As metrics.cpp: rows are taken at the end of each step, the first covers one step.
    row.travel_time_s = row.last_t - row.first_t + step_s_;
    row.rms_ac_lane = std::sqrt(acc.sum_ac2 / n);
    row.rms_jerk = std::sqrt(acc.sum_jerk2 / n);
    row.seconds_over_ac_lane = acc.over * step_s_;
    out.push_back(row);
  }
  return out;
}

std::string traffic_csv(const std::vector<TrafficVehicleRow>& rows) {
  std::ostringstream out;
  out << kTrafficCsvHeader << '\n';
  for (const TrafficVehicleRow& r : rows)
    out << r.id << ',' << r.vtype << ',' << (r.controlled ? 1 : 0) << ',' << csv_number(r.first_t) << ','
        << csv_number(r.last_t) << ',' << csv_number(r.travel_time_s) << ',' << csv_number(r.distance_m) << ','
        << csv_number(r.max_abs_ac_lane) << ',' << csv_number(r.rms_ac_lane) << ','
        << csv_number(r.seconds_over_ac_lane) << ',' << csv_number(r.rms_jerk) << ',' << csv_number(r.max_abs_jerk)
        << ',' << (r.min_gap_m ? csv_number(*r.min_gap_m) : "") << '\n';
  return out.str();
}

}  // namespace inlane::sim
