#pragma once
// Each step, before any prediction: every neighbour's lanes ahead, its relation to the
// ego's path (lane_relation.hpp), and for those that can meet the path the right of way
// and where on the guide line they may block. Neighbours with relation None are dropped
// here, so hundreds of vehicles on other roads cost a hash lookup each.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "planner/obstacles/prediction.hpp"
#include "sim/control/guide_line_tracker.hpp"
#include "sim/sumo/lane_relation.hpp"
#include "sim/sumo/lane_sequence.hpp"
#include "sim/control/predictor.hpp"
#include "sim/sumo/right_of_way.hpp"
#include "sim/sumo/world_snapshot.hpp"

namespace inlane::sim {

struct NeighbourAssessment {
  RelationResult lanes;
  LaneChain chain;  // the lanes it is predicted along (for CutIn: from its target lane)
  double chain_start_pos_m = 0.0;  // its lane position on chain.lane_ids.front()
  // Along its lanes from its front bumper to the start of the lane that meets the path
  // (0 when it is on it; -1 for None and GeometryOnly).
  double meet_distance_m = -1.0;
  RightOfWay right_of_way = RightOfWay::Unknown;
  // Guide-line s window its footprint may block (a crossing car only in the conflict
  // zone of the foe internal lanes; a merging car from the junction on).
  double block_from_s = -std::numeric_limits<double>::infinity();
  double block_to_s = std::numeric_limits<double>::infinity();
  bool relevant() const { return lanes.relation != LaneRelation::None; }
};

struct NeighbourRelations {
  std::vector<NeighbourAssessment> neighbours;  // one per world.neighbours, same order
  std::optional<JunctionEntry> ego_entry;       // the ego's next junction link
  std::optional<double> yield_line_s;           // where the ego waits when it gives way there
  int dropped = 0;                              // neighbours with relation None
};

struct NeighbourRelationOptions {
  PredictorOptions predictor;       // how far a neighbour's lanes must reach
  double ego_max_speed_mps = 30.0;  // how far the ego's next junction may be
  double horizon_s = 8.0;
  double stop_margin_m = 0.2;       // the yield line sits this far before the link
  double conflict_margin_m = 2.0;   // widens a crossing's conflict zone on each side
};

class NeighbourRelationAssessor {
 public:
  NeighbourRelationAssessor(NeighbourRelationOptions options, LinkPriority priority)
      : options_(std::move(options)), priority_(std::move(priority)) {}
  // line_rebuilt: the guide line's lanes changed (the ego's path facts are rebuilt).
  NeighbourRelations assess(const WorldSnapshot& world, const GuideLineTracker& guide, bool line_rebuilt,
                            const LaneLookup& lanes);
  const EgoPathLanes& ego_path() const { return ego_path_; }

 private:
  NeighbourAssessment assess_one(const NeighbourState& n, const GuideLineTracker& guide, const LaneLookup& lanes,
                                 const std::optional<JunctionEntry>& ego_entry) const;
  void set_window(NeighbourAssessment& a, const GuideLineTracker& guide, const LaneLookup& lanes) const;

  NeighbourRelationOptions options_;
  LinkPriority priority_;
  EgoPathLanes ego_path_;
  bool have_path_ = false;
};

}  // namespace inlane::sim
