// The guide line is built once per lane sequence and reused while the ego drives along
// it; it is rebuilt on a lane change or near its end, with a route distance that goes
// on continuously. Real Phase I on a hand-made two-lane road with a bend (no SUMO).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "sim/control/phase_one_builder.hpp"
#include "sim/control/guide_line_tracker.hpp"

namespace inlane::sim {
namespace {

// Two parallel lanes "r_0" (y = 0) and "r_1" (y = 3.2) of a 300 m road, then a bend of
// radius 50 m to the left into "b_0"/"b_1" (200 m), lane-keeping links only.
class TwoLaneRoad {
 public:
  TwoLaneRoad() {
    for (int lane = 0; lane < 2; ++lane) {
      const double y = 3.2 * lane;
      const std::string r = "r_" + std::to_string(lane), b = "b_" + std::to_string(lane);
      add(r, "r", {{0, y}, {300, y}}, 300.0, {{b, ""}});
      std::vector<Point2> bend;
      const double radius = 50.0 - y;
      for (int k = 0; k <= 40; ++k) {
        const double phi = -M_PI / 2 + k * (M_PI / 2) / 40;
        bend.push_back({300 + radius * std::cos(phi), 50 + radius * std::sin(phi)});
      }
      for (int k = 1; k <= 10; ++k) bend.push_back({300 + radius, 50 + 10.0 * k});
      double length = 0;
      for (size_t i = 1; i < bend.size(); ++i)
        length += std::hypot(bend[i].x - bend[i - 1].x, bend[i].y - bend[i - 1].y);
      add(b, "b", bend, length, {});
    }
  }
  LaneLookup lookup() const {
    return [this](const std::string& id) -> const LaneInfo& { return lanes_.at(id); };
  }

 private:
  void add(const std::string& id, const std::string& edge, std::vector<Point2> shape, double length,
           std::vector<LaneLink> links) {
    LaneInfo info;
    info.id = id;
    info.edge_id = edge;
    info.shape = std::move(shape);
    info.length_m = length;
    info.max_speed_mps = 20.0;
    info.links = std::move(links);
    lanes_[id] = info;
  }
  std::map<std::string, LaneInfo> lanes_;
};

EgoState ego_at(const std::string& lane, double x, double y) {
  EgoState e;
  e.id = "ego";
  e.lane_id = lane;
  e.lane_pos_m = x;
  e.x = x;
  e.y = y;
  e.continuation_lanes = {lane, lane == "r_0" ? "b_0" : "b_1"};
  e.route_edges_ahead = {"b"};
  return e;
}

GuideLineTrackerOptions short_lookahead() {
  GuideLineTrackerOptions options;
  options.lookahead_m = 150.0;
  options.extension_m = 100.0;
  return options;
}

TEST(GuideLineTracker, BuildsOnceWhileTheEgoDrivesAlong) {
  TwoLaneRoad road;
  int builds = 0;
  const GuideLineBuilder counting = [&](const std::vector<Point2>& p, const std::optional<SmootherStartPose>& s) {
    ++builds;
    return phase_one_builder()(p, s);
  };
  GuideLineTracker tracker(short_lookahead(), counting, road.lookup());
  EXPECT_TRUE(tracker.update(ego_at("r_0", 10.0, 0.0)));
  EXPECT_TRUE(tracker.ready());
  EXPECT_GE(tracker.line().length(), 10.0 + 150.0);
  double last_s = tracker.ego_s();
  for (double x = 20.0; x <= 80.0; x += 10.0) {
    EXPECT_FALSE(tracker.update(ego_at("r_0", x, 0.0))) << x;
    EXPECT_NEAR(tracker.ego_s() - last_s, 10.0, 0.05);
    EXPECT_NEAR(tracker.ego_lateral_m(), 0.0, 0.15);
    last_s = tracker.ego_s();
  }
  EXPECT_EQ(builds, 1);
  EXPECT_EQ(tracker.builds(), 1);
}

TEST(GuideLineTracker, RebuildsNearTheEndWithContinuousRouteDistance) {
  TwoLaneRoad road;
  GuideLineTracker tracker(short_lookahead(), phase_one_builder(), road.lookup());
  tracker.update(ego_at("r_0", 0.0, 0.0));
  double previous_route_s = tracker.route_offset_m() + tracker.ego_s();
  int rebuilds = 0;
  for (double x = 5.0; x <= 295.0; x += 5.0) {
    if (tracker.update(ego_at("r_0", x, 0.0))) ++rebuilds;
    const double route_s = tracker.route_offset_m() + tracker.ego_s();
    // Within the smoother's knot deviation (0.1 m): knots and line start may move that much.
    EXPECT_NEAR(route_s - previous_route_s, 5.0, 0.15) << "at x = " << x;
    previous_route_s = route_s;
    EXPECT_GE(tracker.line().length() - tracker.ego_s(), 150.0 - 5.0) << "at x = " << x << " builds " << tracker.builds();
  }
  EXPECT_GE(rebuilds, 1);
  // The bend's curvature (1/50) shows on the line ahead.
  double kappa_max = 0.0;
  for (double s = tracker.ego_s(); s < tracker.line().length(); s += 1.0)
    kappa_max = std::max(kappa_max, std::abs(tracker.line().kappa(s)));
  EXPECT_NEAR(kappa_max, 1.0 / 50.0, 0.004);
}

TEST(GuideLineTracker, AJumpAlongTheStraightStartsTheNewLineWhereTheLanesAre) {
  // The ego jumps 190 m along the straight (e.g. SUMO moved it): the new line's lanes
  // start at lane position 150, far beyond the old line's projection window around the
  // ego's last s. The new line must start there, not at the window's edge on the old line
  // (20 m), and the route distance must go on from the old line's s there.
  TwoLaneRoad road;
  GuideLineTracker tracker(short_lookahead(), phase_one_builder(), road.lookup());
  tracker.update(ego_at("r_0", 10.0, 0.0));
  const double offset_before = tracker.route_offset_m();
  ASSERT_TRUE(tracker.update(ego_at("r_0", 200.0, 0.0)));
  const GuidePoint start = tracker.line().evaluate(0.0);
  EXPECT_NEAR(start.x, 150.0, 0.2);
  EXPECT_NEAR(start.y, 0.0, 0.2);
  EXPECT_NEAR(tracker.ego_s(), 50.0, 0.2);
  EXPECT_NEAR(tracker.ego_lateral_m(), 0.0, 0.15);
  EXPECT_NEAR(tracker.route_offset_m() - offset_before + tracker.ego_s(), 200.0, 0.3);
}

TEST(GuideLineTracker, RebuildsOnALaneChange) {
  TwoLaneRoad road;
  GuideLineTracker tracker(short_lookahead(), phase_one_builder(), road.lookup());
  tracker.update(ego_at("r_0", 50.0, 0.0));
  EXPECT_TRUE(tracker.update(ego_at("r_1", 52.0, 3.2)));
  EXPECT_EQ(tracker.lanes().lanes.front().lane_id, "r_1");
  EXPECT_NEAR(tracker.ego_lateral_m(), 0.0, 0.15);
  EXPECT_FALSE(tracker.update(ego_at("r_1", 60.0, 3.2)));
}

TEST(GuideLineTracker, LineGoesOnStraightPastTheRouteEnd) {
  TwoLaneRoad road;
  GuideLineTracker tracker(short_lookahead(), phase_one_builder(), road.lookup());
  // From 250 m on r_0 the road has 50 m + the bend (~88 m) left: less than lookahead.
  tracker.update(ego_at("r_0", 250.0, 0.0));
  EXPECT_TRUE(tracker.road_ends_on_line());
  EXPECT_GE(tracker.line().length() - tracker.ego_s(), 150.0);
}

TEST(GuideLineTracker, SpeedLimitZonesCoverTheLine) {
  TwoLaneRoad road;
  GuideLineTracker tracker(short_lookahead(), phase_one_builder(), road.lookup());
  tracker.update(ego_at("r_0", 10.0, 0.0));
  const auto zones = tracker.speed_limit_zones();
  ASSERT_FALSE(zones.empty());
  EXPECT_DOUBLE_EQ(zones.front().s_begin_m, 0.0);
  EXPECT_GE(zones.back().s_end_m, tracker.line().length() - 1e-9);
  EXPECT_DOUBLE_EQ(tracker.speed_limit_at(tracker.ego_s()), 20.0);
}

TEST(GuideLineTracker, LaneCurvatureAtTheEgoAndInThePlanningCurvature) {
  TwoLaneRoad road;
  GuideLineTracker tracker(short_lookahead(), phase_one_builder(), road.lookup());
  tracker.update(ego_at("r_0", 200.0, 0.0));
  // On the straight: only the bend's first turn, spread over half of the 300 m segment.
  EXPECT_LT(std::abs(tracker.ego_lane_kappa()), 5e-4);
  // 30 m into the bend (radius 50: vertices 1.96 m apart, each turning 2.25 degrees).
  EgoState ego = ego_at("r_0", 0.0, 0.0);
  ego.lane_id = "b_0";
  ego.continuation_lanes = {"b_0"};
  ego.lane_pos_m = 30.0;
  const double phi = -M_PI / 2 + 30.0 / 50.0;
  ego.x = 300 + 50 * std::cos(phi);
  ego.y = 50 + 50 * std::sin(phi);
  GuideLineTracker in_bend(short_lookahead(), phase_one_builder(), road.lookup());
  in_bend.update(ego);
  EXPECT_NEAR(in_bend.ego_lane_kappa(), 0.02, 2e-4);
  const CurvatureFunction planning = in_bend.planning_curvature();
  const double s = in_bend.ego_s();
  EXPECT_NEAR(s, 30.0, 0.5);
  EXPECT_GE(planning(s).kappa + 1e-12, in_bend.ego_lane_kappa());
  EXPECT_GE(planning(s).kappa + 1e-12, std::abs(in_bend.line().kappa(s)));
  EXPECT_LT(planning(s).kappa, 0.021);
  // Beyond the bend, on the straight end of b_0, nothing is left of it.
  EXPECT_LT(planning(s + 60.0).kappa, 3e-3);
}

TEST(GuideLineTracker, LaneCurvatureSitsOnTheLineWhenTheFirstLaneStartsFarBehind) {
  // From lane position 290 the path starts at 250 m on r_0: r_0's joint with the bend
  // has a span from 100 m behind the path start. Mapped onto the line it must not shift
  // the bend's first spans (a10kw: a lane 664 m behind the start put the exit ramp's
  // kappa 0.15 some 400 m off): the planning curvature reads 1/50 from the bend's start
  // (the guide line's own kappa ramps up over a few metres there, and the projection's
  // window let a wrong offset recover only 18 m per span).
  TwoLaneRoad road;
  GuideLineTracker tracker(short_lookahead(), phase_one_builder(), road.lookup());
  tracker.update(ego_at("r_0", 290.0, 0.0));
  ASSERT_LT(tracker.lane_curvature().front().s_begin_m, -99.0);
  const CurvatureFunction planning = tracker.planning_curvature();
  for (const double lane_pos : {0.5, 1.0, 2.0, 5.0, 10.0, 40.0, 70.0}) {
    const double s = *tracker.s_of("b_0", lane_pos);
    EXPECT_GE(planning(s).kappa, 0.0195) << lane_pos;
    EXPECT_LT(planning(s).kappa, 0.0215) << lane_pos;  // the guide line's own overshoot
  }
  EXPECT_LT(planning(*tracker.s_of("r_0", 280.0)).kappa, 2e-3);
}

TEST(GuideLineTracker, LaneCurvatureDoesNotDependOnWhereTheLineStarts) {
  // Two builds whose paths start 75 m apart on r_0 read the bend the same (each lane's
  // shape is simplified alone, so the start cut changes nothing).
  TwoLaneRoad road;
  GuideLineTracker early(GuideLineTrackerOptions{}, phase_one_builder(), road.lookup());  // both reach the bend
  GuideLineTracker late(GuideLineTrackerOptions{}, phase_one_builder(), road.lookup());
  early.update(ego_at("r_0", 10.0, 0.0));
  late.update(ego_at("r_0", 120.0, 0.0));
  const double shift = *late.lanes().s_at("r_0", 120.0) - 120.0;  // path s - lane position
  ASSERT_NEAR(shift, -75.0, 1e-6);
  for (double lane_s = 280.0; lane_s <= 360.0; lane_s += 0.7)
    EXPECT_NEAR(curvature_at(early.lane_curvature(), lane_s), curvature_at(late.lane_curvature(), lane_s + shift), 1e-9)
        << lane_s;
}

// a10kw's motorway 290296351_0 -> :27474176_0_0 -> 240042212_0: a straight lane, a 4.1 m
// internal lane that steps 3.3 m sideways in 2.5 m of travel (a lateral jog,
// planner/geometry/lane_jogs.hpp), and a straight lane on, at 27.78 m/s.
class JogRoad {
 public:
  JogRoad() {
    add("a_0", "a", {{0, 0}, {300, 0}}, {{"c_0", ":J_0_0"}});
    add(":J_0_0", ":J_0", {{300, 0}, {302.5, 3.3}}, {{"c_0", ""}});
    add("c_0", "c", {{302.5, 3.3}, {802.5, 3.3}}, {});
  }
  LaneLookup lookup() const {
    return [this](const std::string& id) -> const LaneInfo& { return lanes_.at(id); };
  }
  // The ego where SUMO draws it: on the lane's shape.
  EgoState ego_at(const std::string& lane, double pos) const {
    const LaneInfo& info = lanes_.at(lane);
    const Point2 a = info.shape.front(), b = info.shape.back();
    const double f = pos / info.length_m;
    EgoState e;
    e.id = "ego";
    e.lane_id = lane;
    e.lane_pos_m = pos;
    e.x = a.x + f * (b.x - a.x);
    e.y = a.y + f * (b.y - a.y);
    e.heading_rad = std::atan2(b.y - a.y, b.x - a.x);
    e.speed_mps = 27.78;
    e.continuation_lanes = lane == "a_0" ? std::vector<std::string>{"a_0", "c_0"} : std::vector<std::string>{"c_0"};
    e.route_edges_ahead = {"c"};
    return e;
  }

 private:
  void add(const std::string& id, const std::string& edge, std::vector<Point2> shape, std::vector<LaneLink> links) {
    LaneInfo info;
    info.id = id;
    info.edge_id = edge;
    info.length_m = std::hypot(shape.back().x - shape.front().x, shape.back().y - shape.front().y);
    info.shape = std::move(shape);
    info.max_speed_mps = 27.78;
    info.links = std::move(links);
    lanes_[id] = info;
  }
  std::map<std::string, LaneInfo> lanes_;
};

TEST(GuideLineTracker, ARebuildOnAJogLaneStartsBehindTheEgoAndKeepsTheLineDrivable) {
  // pre397 (a10kw, P = 1): the line was due for a rebuild just as the ego entered the
  // jog's internal lane (2.6 m into it). The new line started on that lane, 2.6 m behind
  // the ego, with the jog's 53-degree step at its free start: kappa 0.2 under the ego,
  // 80 m/s^2 at 20 m/s, and the lanes read 9.6 m/s^2 (the jog, at the path's first point,
  // was not bridged). The rebuild must start behind the ego on the lanes it came by.
  JogRoad road;
  GuideLineTrackerOptions options;
  options.lookahead_m = 150.0;
  options.extension_m = 100.0;  // built at 200: due again once the ego is 100 m further
  GuideLineTracker tracker(options, phase_one_builder(), road.lookup());
  ASSERT_TRUE(tracker.update(road.ego_at("a_0", 200.0)));
  double last_route_s = tracker.route_offset_m() + tracker.ego_s();
  for (double pos = 202.5; pos <= 300.0; pos += 2.5) {
    ASSERT_FALSE(tracker.update(road.ego_at("a_0", pos))) << pos;
    last_route_s = tracker.route_offset_m() + tracker.ego_s();
  }
  ASSERT_TRUE(tracker.update(road.ego_at(":J_0_0", 2.6)));  // the rebuild, on the jog
  EXPECT_EQ(tracker.lanes().lanes.front().lane_id, "a_0");
  EXPECT_GE(tracker.ego_s(), options.behind_m - 1.0);
  // Route distance goes on across the rebuild (2.5 m along the road, give or take the
  // jog's bridging).
  EXPECT_NEAR(tracker.route_offset_m() + tracker.ego_s() - last_route_s, 2.6, 1.0);
  EXPECT_LT(std::abs(tracker.ego_lateral_m()), 2.0);
  // Drivable at the speed limit within the comfort limit (2 m/s^2), on the line and on
  // the lanes, from the ego on.
  const double kappa_max = 2.0 / (27.78 * 27.78);
  for (double s = tracker.ego_s(); s < tracker.line().length(); s += 0.5)
    ASSERT_LT(std::abs(tracker.line().kappa(s)), kappa_max) << "guide line at s = " << s;
  EXPECT_LT(std::abs(tracker.ego_lane_kappa()), kappa_max);
  for (double pos = 2.5; pos <= 100.0; pos += 2.5) {
    tracker.update(road.ego_at("c_0", pos));
    ASSERT_LT(std::abs(tracker.ego_lane_kappa()), kappa_max) << "lanes at c_0 " << pos;
    ASSERT_LT(std::abs(tracker.line().kappa(tracker.ego_s())), kappa_max) << "line at c_0 " << pos;
  }
}

// a10kw's 240042212_1 / _2 (266 m): a gentle bend drawn by two vertices 97 m apart that
// turn 4.0 and 3.5 degrees (radius about 1400 m), as SUMO's two lanes draw it.
class CoarseBendRoad {
 public:
  CoarseBendRoad() {
    add("m_1", {{1876.05, 2295.18}, {1814.50, 2328.28}, {1732.19, 2380.22}, {1651.89, 2437.97}});
    add("m_2", {{1874.53, 2292.36}, {1812.88, 2325.52}, {1730.41, 2377.56}, {1650.02, 2435.37}});
  }
  LaneLookup lookup() const {
    return [this](const std::string& id) -> const LaneInfo& { return lanes_.at(id); };
  }
  EgoState ego_at(const std::string& lane, double pos) const {
    const Polyline line(lanes_.at(lane).shape);
    const Point2 p = line.point_at(pos);
    EgoState e;
    e.id = "ego";
    e.lane_id = lane;
    e.lane_pos_m = pos;
    e.x = p.x;
    e.y = p.y;
    e.heading_rad = line.heading_at(pos);
    e.speed_mps = 23.4;
    e.continuation_lanes = {lane};
    e.route_edges_ahead = {"m"};
    return e;
  }

 private:
  void add(const std::string& id, std::vector<Point2> shape) {
    LaneInfo info;
    info.id = id;
    info.edge_id = "m";
    info.length_m = Polyline(shape).length();
    info.shape = std::move(shape);
    info.max_speed_mps = 27.78;
    lanes_[id] = info;
  }
  std::map<std::string, LaneInfo> lanes_;
};

double max_abs_kappa_near(const GuideLineTracker& tracker, double x, double y, double radius_m) {
  double k = 0.0;
  for (double s = 0.0; s < tracker.line().length(); s += 0.25) {
    const GuidePoint g = tracker.line().evaluate(s);
    if (std::hypot(g.x - x, g.y - y) < radius_m) k = std::max(k, std::abs(g.kappa));
  }
  return k;
}

TEST(GuideLineTracker, ALaneChangeLineReadsACoarseBendAsTheOldLineDid) {
  // car321 (a10kw, P = 0.1, t = 232.5 s) changed from 240042212_1 to _2 at lane position
  // 162, 7 m before the vertex at 1730/2378. The new line started at 100, past the first
  // vertex: the second was then read as a corner (kappa 0.0041, 2.2 m/s^2 at 23.4 m/s)
  // where a line built from before both vertices read an arc. (And that arc had a corner
  // of its own, kappa 0.005 mid-chord at 1770/2351: one rounded point on the 97 m chord;
  // knots_test RefinedPiecesAreShortOnALongChord.)
  CoarseBendRoad road;
  const auto bend_kappa = [](const GuideLineTracker& t) {  // the bend: 1830 > x > 1700
    double k = 0.0;
    for (double s = 0.0; s < t.line().length(); s += 0.25) {
      const GuidePoint g = t.line().evaluate(s);
      if (g.x < 1830.0 && g.x > 1700.0) k = std::max(k, std::abs(g.kappa));
    }
    return k;
  };
  GuideLineTracker reference(GuideLineTrackerOptions{}, phase_one_builder(), road.lookup());
  reference.update(road.ego_at("m_2", 10.0));
  const double kappa_arc = bend_kappa(reference);
  ASSERT_GT(kappa_arc, 0.0005);                  // the bend is read
  EXPECT_LT(kappa_arc * 27.78 * 27.78, 2.0);    // and drivable at the speed limit
  GuideLineTracker tracker(GuideLineTrackerOptions{}, phase_one_builder(), road.lookup());
  tracker.update(road.ego_at("m_1", 100.0));
  for (double pos = 102.5; pos <= 160.0; pos += 2.5) tracker.update(road.ego_at("m_1", pos));
  ASSERT_TRUE(tracker.update(road.ego_at("m_2", 162.0)));  // the lane change
  ASSERT_EQ(tracker.lanes().lanes.front().lane_id, "m_2");
  ASSERT_GT(tracker.lanes().first_lane_pos_m, 70.0);  // past the first vertex
  EXPECT_LT(max_abs_kappa_near(tracker, 1731.3, 2378.9, 8.0) * 23.4 * 23.4, 2.0);
  EXPECT_LT(bend_kappa(tracker), 1.25 * kappa_arc);
  // And wherever a build starts along the lane, it reads the bend alike.
  for (const double pos : {80.0, 140.0, 200.0}) {
    GuideLineTracker from(GuideLineTrackerOptions{}, phase_one_builder(), road.lookup());
    from.update(road.ego_at("m_2", pos));
    EXPECT_LT(bend_kappa(from), 1.25 * kappa_arc) << pos;
  }
}

TEST(GuideLineTracker, LaneOffsetIsHowFarTheLanesCentreLineIsFromTheLine) {
  TwoLaneRoad road;
  GuideLineTracker tracker(short_lookahead(), phase_one_builder(), road.lookup());
  tracker.update(ego_at("r_0", 100.0, 0.0));
  const GuideLine& line = tracker.line();
  // The lanes' centre line r_0 then b_0 every 0.25 m, projected on the line on its own.
  auto measured = [&](double s_from, double s_to) {
    double out = 0.0;
    auto take = [&](double x, double y) {
      const FrenetPoint f = line.project(x, y);
      if (f.s >= s_from && f.s <= s_to) out = std::max(out, std::abs(f.d));
    };
    for (double x = 0.0; x <= 300.0; x += 0.25) take(x, 0.0);
    for (double phi = -M_PI / 2; phi <= 0.0; phi += 0.25 / 50.0) take(300 + 50 * std::cos(phi), 50 + 50 * std::sin(phi));
    return out;
  };
  const double s_bend = line.project(300.0, 0.0).s;
  const double on_straight = tracker.lane_offset_max_m(s_bend - 150.0, s_bend - 60.0);
  const double into_bend = tracker.lane_offset_max_m(s_bend - 20.0, s_bend + 40.0);
  EXPECT_NEAR(on_straight, measured(s_bend - 150.0, s_bend - 60.0), 0.005);
  EXPECT_NEAR(into_bend, measured(s_bend - 20.0, s_bend + 40.0), 0.005);
  EXPECT_GT(into_bend, on_straight);  // Phase I rounds the bend's entry off the lanes
  EXPECT_LT(into_bend, 0.5);
  EXPECT_DOUBLE_EQ(tracker.lane_offset_max_m(line.length() + 10.0, line.length() + 20.0), 0.0);
}

}  // namespace

// A continuing rebuild whose new line reads the road under the ego sharper than the old
// one (a10kw pre149 at P = 1: kappa 0.0184 against 0.0127 at 11.4 m/s, 2.41 m/s^2) waits
// while the ego could not keep a_c,max on it, plans for its bends ahead meanwhile, and is
// taken once the ego is past that stretch; a slow ego takes it at once.
namespace {
// Phase I, with a 2 m bump of the polyline around x = bump_x from the second build on
// (|kappa| up to 0.025 at bump_x and bump_x +- 20 m).
GuideLineBuilder bumped_after_first(int& builds, double bump_x) {
  return [&builds, bump_x](const std::vector<Point2>& polyline, const std::optional<SmootherStartPose>& start) {
    if (++builds == 1) return phase_one_builder()(polyline, start);
    std::vector<Point2> out;
    for (size_t i = 0; i + 1 < polyline.size(); ++i) {  // densify, so the bump is drawn
      const Point2 a = polyline[i], b = polyline[i + 1];
      const int n = std::max(1, static_cast<int>(std::hypot(b.x - a.x, b.y - a.y) / 2.0));
      for (int k = 0; k < n; ++k) out.push_back({a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n});
    }
    out.push_back(polyline.back());
    for (Point2& p : out)
      if (p.y < 1.0 && std::abs(p.x - bump_x) < 20.0) p.y += 2.0 * std::pow(std::cos(M_PI * (p.x - bump_x) / 40.0), 2);
    return phase_one_builder()(out, start);
  };
}

GuideLineTrackerOptions deferring() {
  GuideLineTrackerOptions options = short_lookahead();
  SpeedLimits limits;
  limits.ac_max_mps2 = 2.0;
  options.defer_limits = limits;
  options.max_defer_m = 100.0;
  return options;
}

EgoState moving(EgoState e, double v) {
  e.speed_mps = v;
  return e;
}

double max_kappa(const CurvatureFunction& kappa, double from, double to) {
  double out = 0.0;
  for (double s = from; s <= to; s += 0.25) out = std::max(out, std::abs(kappa(s).kappa));
  return out;
}
}  // namespace

TEST(GuideLineTracker, AContinuingRebuildSharperUnderTheEgoWaitsUntilTheEgoIsPastIt) {
  TwoLaneRoad road;
  int builds = 0;
  // The first line (from x = 0) is due for its rebuild at x = 111, 7 m before the bump.
  GuideLineTracker tracker(deferring(), bumped_after_first(builds, 118.0), road.lookup());
  ASSERT_TRUE(tracker.update(moving(ego_at("r_0", 10.0, 0.0), 15.0)));
  double due_x = -1.0, adopted_x = -1.0;
  for (double x = 12.0; x <= 200.0 && adopted_x < 0.0; x += 1.5) {
    const double route_s_before = tracker.route_offset_m() + tracker.ego_s();
    const bool rebuilt = tracker.update(moving(ego_at("r_0", x, 0.0), 15.0));
    if (builds == 2 && due_x < 0.0) {
      due_x = x;
      EXPECT_FALSE(rebuilt) << "the new line is not drivable at 15 m/s under the ego";
      EXPECT_TRUE(tracker.deferring());
      EXPECT_TRUE(tracker.curvature_changed());
      // The old line is kept; its planning curvature now holds the road's bend at
      // x = 300 (the new line's, beyond the old one's end) and not the bump near the ego.
      EXPECT_LT(max_kappa(tracker.planning_curvature(), tracker.ego_s(), tracker.ego_s() + 20.0), 0.002);
    }
    if (rebuilt) {
      adopted_x = x;
      // Taken past the bump, where 15 m/s keeps a_c,max on the new line.
      EXPECT_GT(x, 118.0 + 20.0);
      EXPECT_LE(15.0 * 15.0 * max_kappa(tracker.planning_curvature(), tracker.ego_s(), tracker.ego_s() + 50.0), 2.0);
      EXPECT_NEAR(tracker.route_offset_m() + tracker.ego_s() - route_s_before, 1.5, 0.2);
    } else if (due_x >= 0.0) {
      EXPECT_TRUE(tracker.deferring()) << x;
      EXPECT_EQ(tracker.builds(), 1);
    }
  }
  ASSERT_GE(due_x, 0.0);
  EXPECT_LT(due_x, 118.0);
  ASSERT_GE(adopted_x, 0.0);
  EXPECT_EQ(builds, 2) << "the waiting line is built once";
  EXPECT_EQ(tracker.builds(), 2);
  EXPECT_EQ(tracker.deferred_adoptions(), 1);
  EXPECT_FALSE(tracker.deferring());
}

TEST(GuideLineTracker, ASlowEgoTakesAContinuingRebuildAtOnce) {
  TwoLaneRoad road;
  int builds = 0;
  GuideLineTracker tracker(deferring(), bumped_after_first(builds, 118.0), road.lookup());
  tracker.update(moving(ego_at("r_0", 10.0, 0.0), 2.0));
  for (double x = 12.0; x <= 150.0 && builds < 2; x += 1.5) tracker.update(moving(ego_at("r_0", x, 0.0), 2.0));
  EXPECT_EQ(builds, 2);
  EXPECT_EQ(tracker.builds(), 2);
  EXPECT_FALSE(tracker.deferring());
  EXPECT_EQ(tracker.deferred_adoptions(), 0);
}

TEST(GuideLineTracker, AWaitingRebuildIsTakenWhenTheOldLineRunsShort) {
  TwoLaneRoad road;
  int builds = 0;
  GuideLineTrackerOptions options = deferring();
  options.max_defer_m = 10.0;  // at most 10 m past due
  // The bump 14 m past the due point (x = 111): the ego at 15 m/s is not past it 10 m on.
  GuideLineTracker tracker(options, bumped_after_first(builds, 125.0), road.lookup());
  tracker.update(moving(ego_at("r_0", 10.0, 0.0), 15.0));
  double due_x = -1.0;
  for (double x = 12.0; x <= 200.0; x += 1.0) {
    const bool rebuilt = tracker.update(moving(ego_at("r_0", x, 0.0), 15.0));
    if (builds == 2 && due_x < 0.0) due_x = x;
    if (rebuilt) {
      EXPECT_NEAR(x - due_x, 10.0, 1.5);
      break;
    }
  }
  EXPECT_EQ(tracker.builds(), 2);
}
}  // namespace inlane::sim
