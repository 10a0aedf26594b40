// The answer of a replan stopped at its budget, on stand-in candidates whose violation
// is carried in their first point's speed (the rule, not the rollouts, is under test).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "planner/speed/speed_deadline.hpp"

namespace inlane {
namespace {

constexpr double kTol = 1e-6;

std::vector<TrajectoryPoint> with_violation(double v) { return {TrajectoryPoint{0.0, 0.0, v, 0.0, 0.0}}; }
double violation(const std::vector<TrajectoryPoint>& t) { return t.front().v; }

DeadlineCandidates candidates(double iterate, double replay, double braking) {
  DeadlineCandidates c;
  if (iterate >= 0.0) c.iterate = with_violation(iterate);
  c.replay = with_violation(replay);
  c.braking = with_violation(braking);
  return c;
}

TEST(SpeedDeadline, AFeasibleIterateComesFirstThenThePreviousPlan) {
  const auto c = candidates(0.0, 0.0, 0.0);
  const DeadlineChoice first = choose_at_deadline(c, false, violation, kTol);
  EXPECT_EQ(first.answer, DeadlineAnswer::Iterate);
  EXPECT_EQ(first.trajectory, &c.iterate);
  const auto d = candidates(0.5, 0.0, 0.0);
  const DeadlineChoice second = choose_at_deadline(d, false, violation, kTol);
  EXPECT_EQ(second.answer, DeadlineAnswer::PreviousPlan);
  EXPECT_EQ(second.trajectory, &d.replay);
  EXPECT_NE(second.note.find("previous plan"), std::string::npos);
  // No iteration made: the iterate is no candidate.
  EXPECT_EQ(choose_at_deadline(candidates(-1.0, 0.0, 0.0), false, violation, kTol).answer,
            DeadlineAnswer::PreviousPlan);
}

TEST(SpeedDeadline, AHardProblemWithNothingFeasibleSolvesOn) {
  const DeadlineChoice choice = choose_at_deadline(candidates(0.3, 0.2, 0.0), false, violation, kTol);
  EXPECT_EQ(choice.answer, DeadlineAnswer::SolveOn);
  EXPECT_EQ(choice.trajectory, nullptr);
  EXPECT_NE(choice.note.find("past the budget"), std::string::npos);
}

TEST(SpeedDeadline, ASoftenedProblemTakesWhatBreaksTheLimitsLeastNoWorseThanBraking) {
  const auto c = candidates(0.3, 0.2, 0.25);
  const DeadlineChoice replay = choose_at_deadline(c, true, violation, kTol);
  EXPECT_EQ(replay.answer, DeadlineAnswer::LeastViolatingReplay);
  EXPECT_DOUBLE_EQ(replay.violation, 0.2);
  EXPECT_EQ(choose_at_deadline(candidates(0.1, 0.2, 0.25), true, violation, kTol).answer,
            DeadlineAnswer::LeastViolatingIterate);
  const auto b = candidates(0.3, 0.4, 0.25);
  const DeadlineChoice braking = choose_at_deadline(b, true, violation, kTol);
  EXPECT_EQ(braking.answer, DeadlineAnswer::Braking);
  EXPECT_EQ(braking.trajectory, &b.braking);
  // A candidate whose violation is not a number is never taken.
  const DeadlineChoice nan = choose_at_deadline(candidates(0.3, std::nan(""), 0.35), true, violation, kTol);
  EXPECT_EQ(nan.answer, DeadlineAnswer::LeastViolatingIterate);
  EXPECT_DOUBLE_EQ(nan.violation, 0.3);
  // A softened problem whose iterate happens to keep every limit: that iterate, as usual.
  EXPECT_EQ(choose_at_deadline(candidates(0.0, 0.4, 0.25), true, violation, kTol).answer, DeadlineAnswer::Iterate);
}

}  // namespace
}  // namespace inlane
