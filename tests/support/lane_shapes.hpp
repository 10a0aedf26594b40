#pragma once
// A LaneInfo drawn by hand for tests and benchmarks: its length is the polyline's.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "sim/sumo/lane_info.hpp"

namespace inlane::test_lanes {

inline sim::LaneInfo lane_from_shape(const std::string& id, const std::string& edge, std::vector<Point2> shape,
                                     std::vector<sim::LaneLink> links, double max_speed_mps = 20.0) {
  sim::LaneInfo info;
  info.id = id;
  info.edge_id = edge;
  for (size_t i = 1; i < shape.size(); ++i)
    info.length_m += std::hypot(shape[i].x - shape[i - 1].x, shape[i].y - shape[i - 1].y);
  info.shape = std::move(shape);
  info.max_speed_mps = max_speed_mps;
  info.links = std::move(links);
  return info;
}

}  // namespace inlane::test_lanes
