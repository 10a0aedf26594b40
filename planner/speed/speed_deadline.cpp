#include "planner/speed/speed_deadline.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "planner/solvers/nlp.hpp"

namespace inlane {

DeadlineChoice choose_at_deadline(const DeadlineCandidates& c, bool softened,
                                  const std::function<double(const std::vector<TrajectoryPoint>&)>& violation,
                                  double feasible_tolerance) {
  DeadlineChoice choice;
  // A violation that is not a number counts as the worst.
  const auto judged = [&](const std::vector<TrajectoryPoint>& t) {
    const double v = t.empty() ? kNlpInfinity : violation(t);
    return std::isfinite(v) ? v : kNlpInfinity;
  };
  const double iterate = judged(c.iterate);
  const double replay = judged(c.replay);
  if (iterate <= feasible_tolerance) {
    choice = {DeadlineAnswer::Iterate, iterate, ": its current iterate keeps every limit", &c.iterate};
  } else if (replay <= feasible_tolerance) {
    choice = {DeadlineAnswer::PreviousPlan, replay, ": the previous plan replayed from here keeps every limit",
              &c.replay};
  } else if (softened) {
    const bool use_iterate = iterate <= replay;
    const double least = use_iterate ? iterate : replay;
    const double braking = judged(c.braking);
    if (least <= braking + feasible_tolerance) {
      std::ostringstream note;
      note << (use_iterate ? ": its current iterate" : ": the previous plan replayed from here")
           << " breaks the limits least (" << least << ")";
      choice = {use_iterate ? DeadlineAnswer::LeastViolatingIterate : DeadlineAnswer::LeastViolatingReplay, least,
                note.str(), use_iterate ? &c.iterate : &c.replay};
    } else {
      choice = {DeadlineAnswer::Braking, braking, ": braking breaks the limits least", &c.braking};
    }
  } else {
    choice.note = ": neither its current iterate nor the previous plan keeps every limit, solved on past the budget";
  }
  return choice;
}

}  // namespace inlane
