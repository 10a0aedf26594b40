#include "sim/sumo/traffic_observer.hpp"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>

#include "planner/geometry/lane_jogs.hpp"
#include "sim/io/traffic_level.hpp"

namespace inlane::sim {
namespace {

double shape_length(const std::vector<Point2>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i)
    length += std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
  return length;
}

struct OnLane {
  std::string lane;
  double pos = 0.0;
  std::size_t sample = 0;
};

}  // namespace

TrafficObserver::TrafficObserver(double ac_limit_mps2, double step_s)
    : ac_limit_mps2_(ac_limit_mps2), table_(ac_limit_mps2, step_s) {}

void TrafficObserver::write(const std::string& dir, bool complete, const std::string& reason) const {
  write_traffic_outputs(dir, table_.rows(), {collisions(), controlled_collisions(), emission_classes_}, ac_limit_mps2_,
                        complete, reason);
}

const TrafficObserver::LaneShape& TrafficObserver::lane(const std::string& lane_id) {
  auto it = lanes_.find(lane_id);
  if (it != lanes_.end()) return it->second;
  std::vector<Point2> shape;
  for (const auto& p : libsumo::Lane::getShape(lane_id).value) shape.push_back({p.x, p.y});
  const double length = libsumo::Lane::getLength(lane_id);
  const double speed = libsumo::Lane::getMaxSpeed(lane_id);
  LaneShape out;
  // The ego's lane curvature (sim/control/guide_line_tracker.cpp) the same way: the
  // lane's shape simplified alone, then its turns with jogs read as their bridges.
  const std::vector<Point2> simplified = simplify_polyline(shape);
  out.spans = lane_curvature_across_jogs(simplified, [speed](double) { return speed; });
  const double geometric = shape_length(simplified);
  out.shape_m_per_lane_m = length > 0.0 && geometric > 0.0 ? geometric / length : 1.0;
  return lanes_.emplace(lane_id, std::move(out)).first->second;
}

void TrafficObserver::step(double t_s, const std::set<std::string>& controlled) {
  const std::vector<std::string> ids = libsumo::Vehicle::getIDList();
  std::vector<TrafficSample> samples(ids.size());
  std::vector<OnLane> on_lane(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const std::string& id = ids[i];
    TrafficSample& s = samples[i];
    s.id = id;
    s.t = t_s;
    s.v = libsumo::Vehicle::getSpeed(id);
    s.a = libsumo::Vehicle::getAcceleration(id);
    s.odometer_m = libsumo::Vehicle::getDistance(id);
    on_lane[i] = {libsumo::Vehicle::getLaneID(id), libsumo::Vehicle::getLanePosition(id), i};
    if (!on_lane[i].lane.empty()) {
      const LaneShape& shape = lane(on_lane[i].lane);
      s.kappa_lane = curvature_at(shape.spans, on_lane[i].pos * shape.shape_m_per_lane_m);
    }
    if (seen_.find(id) == seen_.end()) {
      Seen seen{libsumo::Vehicle::getTypeID(id), libsumo::Vehicle::getLength(id)};
      if (emission_classes_.find(seen.vtype) == emission_classes_.end())
        emission_classes_[seen.vtype] = libsumo::Vehicle::getEmissionClass(id);
      seen_.emplace(id, std::move(seen));
    }
  }
  // Gaps: each vehicle to the next one ahead on its lane.
  std::sort(on_lane.begin(), on_lane.end(),
            [](const OnLane& a, const OnLane& b) { return a.lane != b.lane ? a.lane < b.lane : a.pos < b.pos; });
  for (std::size_t k = 0; k + 1 < on_lane.size(); ++k) {
    const OnLane& self = on_lane[k];
    const OnLane& ahead = on_lane[k + 1];
    if (self.lane.empty() || ahead.lane != self.lane) continue;
    samples[self.sample].gap_m = ahead.pos - seen_.at(ids[ahead.sample]).length_m - self.pos;
  }
  for (const TrafficSample& s : samples) {
    const Seen& seen = seen_.at(s.id);
    table_.add(s, seen.vtype, controlled.count(s.id) > 0);
  }
  for (const auto& c : libsumo::Simulation::getCollisions())
    collision_pairs_.emplace(std::minmax(c.collider, c.victim), controlled.count(c.collider) + controlled.count(c.victim) > 0);
  // An id never comes back once it arrived: its vType and length are not needed any
  // more (the table keeps its row), so the map follows the vehicles in the net.
  for (const std::string& id : libsumo::Simulation::getArrivedIDList()) seen_.erase(id);
}

int TrafficObserver::controlled_collisions() const {
  int n = 0;
  for (const auto& [pair, controlled] : collision_pairs_) n += controlled ? 1 : 0;
  return n;
}

}  // namespace inlane::sim
