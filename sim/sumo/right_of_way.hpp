#pragma once
// Who gives way at the next junction: the ego's and a neighbour's lanes ahead each enter
// it through a link, and SUMO's link state says which link has priority now (upper-case
// states: a major road, a green arrow; lower case: a minor road, a permissive left turn,
// a stop sign; a signal's links change with it). SUMO's drivers keep these rules (the
// ego too: speed mode keeps right of way), so the planner's path-time graph should.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "planner/obstacles/prediction.hpp"

namespace inlane::sim {

struct JunctionEntry {
  std::string junction_id;
  std::string from_lane;  // the lane before the link (may itself be internal)
  std::string via_lane;   // the internal lane the link leads into
  bool has_priority = false;
};

// The junction of an internal lane id (":J_e_l" -> "J"); empty for a normal lane.
std::string junction_of_lane(const std::string& lane_id);

// Whether the link from `from_lane` into the internal lane `via_lane` has priority now;
// nullopt when there is no such link.
using LinkPriority = std::function<std::optional<bool>(const std::string& from_lane, const std::string& via_lane)>;

// The first link into a junction along lane_ids (consecutive lanes, the next one
// internal), or nullopt when the lanes enter none. With only_junction set, also nullopt
// when the first junction they enter is another one, without asking `priority` (a
// libsumo call per neighbour and step otherwise).
std::optional<JunctionEntry> next_junction_entry(const std::vector<std::string>& lane_ids,
                                                 const LinkPriority& priority,
                                                 const std::string& only_junction = {});

// Right of way of a neighbour over the ego at the ego's next junction: decided only when
// both enter that junction through links of different priority; Unknown otherwise (no
// shared junction, the neighbour already inside it, or equal priorities such as
// right-before-left or all-way stops, which SUMO settles by arrival).
RightOfWay right_of_way(const std::optional<JunctionEntry>& ego, const std::optional<JunctionEntry>& neighbour);

// LinkPriority from libsumo (Lane::getLinks).
std::optional<bool> sumo_link_priority(const std::string& from_lane, const std::string& via_lane);

}  // namespace inlane::sim
