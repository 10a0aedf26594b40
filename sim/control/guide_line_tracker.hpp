#pragma once
// The guide line the ego drives on: Phase I over the lanes ahead, built once per lane
// sequence and reused until the sequence changes (lane change, reroute) or the ego
// nears its end. Both controllers use the same tracker, so metrics use the same line.
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/geometry/curvature_envelope.hpp"
#include "planner/geometry/guide_line.hpp"
#include "planner/geometry/lane_curvature.hpp"
#include "planner/smoothing/smoother_problem.hpp"
#include "planner/speed/speed_limits.hpp"
#include "sim/sumo/lane_sequence.hpp"
#include "sim/sumo/world_snapshot.hpp"

namespace inlane::sim {

struct GuideLineTrackerOptions {
  // The line covers at least this much road ahead of the ego at every step.
  double lookahead_m = 400.0;
  // Each build covers lookahead_m + extension_m, so rebuilds are that far apart.
  double extension_m = 400.0;
  // Road kept behind the ego's front bumper; the start is rounded down to a multiple
  // of start_chunk_m of lane position, so both controllers start their lines alike.
  // (Far enough that the new line's free start is not where the ego drives.)
  double behind_m = 40.0;
  double start_chunk_m = 25.0;
  // Spacing of the straight continuation added where the lanes end.
  double extension_step_m = 5.0;
  // Phase II's curvature: the envelope of the guide line's and the lanes' (see
  // planning_curvature()).
  CurvatureEnvelopeOptions lane_envelope;
  // A rebuild that only continues the line (the ego nears its end on the same lanes) is
  // adopted once the ego can keep the lateral limit on the new line by braking from its
  // state (limits.ac_max_mps2 over horizon_s, as insertion_check.hpp judges it); until
  // then the ego drives the old line and plans for the new line's bends ahead too. A new
  // line reads the same lanes a little differently, most near its free start around the
  // ego (a10kw pre149 at P = 1: kappa 0.0184 against 0.0127 under the ego at 11.4 m/s,
  // 2.41 m/s^2), so it is taken once the ego is past such a stretch or slow enough for it.
  // Adopted regardless once the old line has less than lookahead_m - max_defer_m ahead.
  // No limits: adopted at once.
  std::optional<SpeedLimits> defer_limits;
  double defer_horizon_s = 8.0;
  double defer_dt_s = 0.1;
  double max_defer_m = 150.0;
};

// Phase I: a centre-line polyline (dense or sparse) to a smoothed guide line, its first
// knot pinned to `start` when given (a rebuild continuing the previous line C2). Throws
// on failure.
using GuideLineBuilder =
    std::function<GuideLine(const std::vector<Point2>& polyline, const std::optional<SmootherStartPose>& start)>;

class GuideLineTracker {
 public:
  GuideLineTracker(const GuideLineTrackerOptions& options, GuideLineBuilder builder, LaneLookup lanes);

  // Rebuilds when needed and locates the ego; returns true when the line was rebuilt
  // (arc lengths of the previous line are then meaningless). A build that fails does
  // not throw: the last line is kept (covers_ego() says whether the ego is still on it),
  // or, before any line was built, a short straight stub ahead of the ego stands in
  // (covers_ego() false); the build is retried every step until it succeeds.
  bool update(const EgoState& ego);
  // planning_curvature() changed this step on the same line (a deferred rebuild's bends
  // joined it): a planner built on it must be made anew, its plans stay valid in s.
  bool curvature_changed() const { return curvature_changed_; }
  // A continuing rebuild waits for the ego (GuideLineTrackerOptions::defer_limits).
  bool deferring() const { return pending_.has_value(); }
  int deferred_adoptions() const { return deferred_adoptions_; }

  bool ready() const { return !line_.empty(); }
  // The line can be planned on at the ego this step: built (not the stub), the ego's
  // lane is one of its lanes and the ego is on it (within its length, near it
  // sideways). False only after a failed build (then the controller must not plan on
  // it: PlannerController brakes).
  bool covers_ego() const { return covers_ego_; }
  int failed_builds() const { return failed_builds_; }
  const std::string& last_build_error() const { return last_build_error_; }
  const GuideLine& line() const { return line_; }
  const LaneSequence& lanes() const { return lanes_; }
  double ego_s() const { return ego_s_; }          // front bumper arc length on line()
  double ego_lateral_m() const { return ego_d_; }  // signed offset from the line
  // Distance along the route (from the first line's start) of line() at s = 0, so that
  // offset + s is continuous across rebuilds (steps.csv's s, guide_line.csv's s).
  double route_offset_m() const { return route_offset_m_; }
  // Arc length on line() of a lane position; nullopt if the lane is not on the line.
  std::optional<double> s_of(const std::string& lane_id, double lane_pos_m) const;
  // Speed-limit zones of the lanes, in line() arc length.
  std::vector<SpeedLimitZone> speed_limit_zones() const;
  double speed_limit_at(double s) const;
  // Curvature of the lane shapes (planner/geometry/lane_curvature.hpp) in lanes().path arc length,
  // and at the ego's lane position: what SUMO's drawing of the lanes makes it feel (a
  // lateral jog read as the shift Phase I bridges it with, planner/geometry/lane_jogs.hpp).
  const std::vector<CurvatureSpan>& lane_curvature() const { return lane_curvature_; }
  double ego_lane_kappa() const { return curvature_at(lane_curvature_, ego_path_s_); }
  // What Phase II plans with on line(): a smooth envelope of |kappa| of the line and of
  // the lanes within a window (planner/geometry/curvature_envelope.hpp), so that the lateral limit
  // holds on the lanes as SUMO draws them too. Valid until the next rebuild's line.
  CurvatureFunction planning_curvature() const;
  // Largest distance of the lanes' centre line (where SUMO drives the ego and checks its
  // collisions) from line() between line arc lengths s_from and s_to; 0 where the lanes
  // have no sample (a stub line, beyond the lanes' end).
  double lane_offset_max_m(double s_from, double s_to) const;

  int builds() const { return builds_; }
  double last_build_ms() const { return last_build_ms_; }
  double max_build_ms() const { return max_build_ms_; }
  // True when the lanes ahead end within the line (route end or dead end); the line
  // then goes on straight beyond their end.
  bool road_ends_on_line() const { return road_ends_; }

 private:
  // Where a build starts: behind_m behind the ego's front, rounded down to start_chunk_m
  // of lane position. Not on the ego's lane alone: an ego just into a lane (a short
  // internal lane, such as a lateral jog's) that came along the old line's lanes starts
  // on those, so that the new line begins on road both lines share and reaches the
  // ego as the old one did, never with the ego's lane joint (or jog) at its free start.
  struct LineStart {
    std::vector<std::string> lane_ids;  // the lanes to build on, from the start's lane
    double lane_pos_m = 0.0;            // lane position of the start on lane_ids.front()
    double to_ego_m = 0.0;              // from the start to the ego's front, m
    int old_index = 0;                  // lane_ids.front()'s index in lanes_ (search hint)
  };
  LineStart line_start(const EgoState& ego, const LaneChain& chain) const;
  // Why a rebuild is due: none, the ego's lanes are not the line's (lane change, reroute,
  // off the line), or the line's end is near on the same lanes.
  enum class Due { No, Lanes, Road };
  Due rebuild_due(const EgoState& ego, const LaneChain& chain) const;
  // A built line, not yet the tracker's.
  struct Build {
    LaneSequence lanes;
    GuideLine line;
    bool road_ends = false;
    double route_step_m = 0.0;  // old line's s of the new line's start (0 without an old line)
    std::vector<CurvatureSpan> lane_curvature;
    std::shared_ptr<const CurvatureEnvelope> planning;
  };
  Build build(const EgoState& ego, const LaneChain& chain) const;  // throws when Phase I fails
  void adopt(Build&& next);
  void rebuild(const EgoState& ego, const LaneChain& chain) { adopt(build(ego, chain)); }
  // Deferred rebuilds (GuideLineTrackerOptions::defer_limits): true when the ego keeps
  // the limit on pending_ by braking from its state; and the old line's planning curvature
  // raised by pending_'s bends from a braking distance ahead of the ego on.
  bool pending_drivable(const EgoState& ego) const;
  void plan_for_pending(const EgoState& ego);
  // Deferred or continuing rebuild of this step (true when a line was adopted).
  bool continue_line(const EgoState& ego, const LaneChain& chain);
  void note_build_time(std::chrono::steady_clock::time_point start);
  // A failed build: counted, kept for retry; the stub when there is no line at all.
  void build_failed(const EgoState& ego, const std::string& error);
  // Polyline arc length -> guide-line arc length, by projection.
  double line_s_of_path_s(double path_s) const;
  // |d| of lanes_.path from line_ every lane_offset_step_m, by line s (after a rebuild).
  void sample_lane_offsets();

  GuideLineTrackerOptions options_;
  GuideLineBuilder builder_;
  LaneLookup lookup_;
  LaneSequence lanes_;
  GuideLine line_;
  int ego_lane_index_ = 0;
  double ego_s_ = 0.0;
  double ego_d_ = 0.0;
  double ego_path_s_ = 0.0;  // front bumper arc length on lanes_.path
  std::vector<CurvatureSpan> lane_curvature_;
  struct LaneOffset {
    double s;      // on line_
    double abs_d;  // of the lanes' centre line from line_
  };
  std::vector<LaneOffset> lane_offsets_;  // increasing s
  std::shared_ptr<const CurvatureEnvelope> planning_curvature_;
  double route_offset_m_ = 0.0;
  bool road_ends_ = false;
  int builds_ = 0;
  int failed_builds_ = 0;
  std::string last_build_error_;
  bool build_wanted_ = false;  // the last build failed: retry it
  bool stub_ = false;          // line_ is the stand-in of build_failed()
  bool covers_ego_ = true;
  double last_build_ms_ = 0.0;
  double max_build_ms_ = 0.0;
  std::optional<Build> pending_;  // a continuing rebuild waiting for the ego
  bool curvature_changed_ = false;
  int deferred_adoptions_ = 0;
};

}  // namespace inlane::sim
