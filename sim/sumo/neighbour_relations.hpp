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
  // Merge and Crossing: along the guide line from the ego's front to the start of the ego
  // lane where they meet (the shared lane, the foe internal lane); -1 when unknown.
  double ego_meet_distance_m = -1.0;
  RightOfWay right_of_way = RightOfWay::Unknown;
  // Guide-line s window its footprint may block (a crossing car only in the conflict
  // zone of the foe internal lanes; a merging car from the junction on).
  double block_from_s = -std::numeric_limits<double>::infinity();
  double block_to_s = std::numeric_limits<double>::infinity();
  // Predicted at all: None (another road), Behind and Beside (never bound the ego) are not.
  bool relevant() const {
    return lanes.relation != LaneRelation::None && lanes.relation != LaneRelation::Behind &&
           lanes.relation != LaneRelation::Beside;
  }
};

// The ego's next junction on the guide line while the ego is still before it: its stop
// line (the end of the lane before the link) and where the ego's lanes leave it (the end
// of the last internal lane of that junction on the path).
struct JunctionSpan {
  std::string junction_id;
  double entry_s = 0.0;
  double exit_s = 0.0;
  bool has_foes = false;  // an internal lane of it on the path has foes (an intersection, not a bend's joint)
};

struct NeighbourRelations {
  std::vector<NeighbourAssessment> neighbours;  // one per world.neighbours, same order
  std::optional<JunctionEntry> ego_entry;       // the ego's next junction link
  std::optional<JunctionSpan> ego_junction;     // nullopt once the ego is inside it
  std::optional<double> yield_line_s;           // where the ego waits when it gives way there
  int dropped = 0;                              // neighbours with relation None (Behind: not counted)
};

struct NeighbourRelationOptions {
  PredictorOptions predictor;       // how far a neighbour's lanes must reach
  double ego_max_speed_mps = 30.0;  // how far the ego's next junction may be
  double horizon_s = 8.0;
  double stop_margin_m = 0.2;       // the yield line sits this far before the link
  double conflict_margin_m = 2.0;   // widens a crossing's conflict zone on each side
  // Merging inside a junction, SUMO's drivers take the merge in the order they reach it
  // (a foe on a merging internal lane is a leader when it is nearer the merge point):
  // a merging car farther from it than the ego's front by more than this merges behind.
  double merge_order_margin_m = 1.0;
};

// The span of the junction that `entry` leads into along lane_ids (the ego's chain), or
// nullopt when `entry` starts inside it or a lane is not on the guide line.
std::optional<JunctionSpan> junction_span(const JunctionEntry& entry, const std::vector<std::string>& lane_ids,
                                          const GuideLineTracker& guide, const LaneLookup& lanes);

// A Merge that SUMO's drivers settle with the ego ahead: inside the junction (the
// neighbour or the ego on an internal lane), unless the neighbour has the right of way,
// its front is farther from the merge than the ego's by more than margin_m. SUMO's
// driver then follows the ego (a foe on a merging internal lane nearer the merge point
// is its leader), so the assessor makes it Behind: waiting for it would have each wait
// for the other (Braunschweig, study at c349dc9: 150 s at a merge, 0.4 m before it).
bool merges_behind(const NeighbourAssessment& a, bool neighbour_inside, bool ego_inside, double margin_m);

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
  std::string world_ego_lane_;  // the ego's lane this step
};

}  // namespace inlane::sim
