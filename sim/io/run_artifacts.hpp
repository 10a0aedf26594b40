#pragma once
// The files a report plots besides steps.csv (all CSV with a header, flushed as they grow):
//   guide_line.csv  build,s,x,y,theta,kappa,dkappa   samples of each Phase I line; s is the
//                   route distance (continuous across rebuilds); every build is written
//                   whole, and a later build supersedes earlier ones from its first s on
//                   (an earlier build's continuation beyond a turn it did not yet know of
//                   is never driven)
//   knots.csv       build,x,y                         the polyline points given to Phase I
//   plans.csv       t0,t,s,v,a,jerk                   planned trajectories (t, s absolute:
//                   SUMO time and route distance), one every snapshot period
//   path_time.csv   t0,t,s_min,s_max,blocked_lo,blocked_hi,obstacle   the path-time graph
//                   at the same t0s: free interval of the ego front and the blocked region
//                   (inf/-inf when free; empty obstacle when nothing blocks)
#include <fstream>
#include <string>
#include <vector>

#include "planner/geometry/guide_line.hpp"
#include "planner/obstacles/path_time_graph.hpp"
#include "planner/speed/plan_result.hpp"
#include "sim/sumo/world_snapshot.hpp"

namespace inlane::sim {

class RunArtifacts {
 public:
  explicit RunArtifacts(const std::string& out_dir);  // opens the four files; throws on failure

  void write_guide_line(const GuideLine& line, double route_offset_m, const std::vector<Point2>& knots,
                        double sample_step_m = 0.5);
  // t0_s: SUMO time of the plan's start; s values shifted by route_offset_m.
  void write_plan(double t0_s, double route_offset_m, const PlanResult& plan);
  void write_path_time(double t0_s, double route_offset_m, const PathTimeGraph& graph);

 private:
  std::ofstream guide_, knots_, plans_, path_time_;
  std::string dir_;
  int builds_ = 0;
};

}  // namespace inlane::sim
