// The feasibility checks' refusal counts, which the no-plan diagnosis reports: each refusal under its cause, in
// the phase (RRT or Level 2) it was made in, with the finger at fault from the sample.
#include "dexplan/search/checks.h"

#include <gtest/gtest.h>

#include "search_test_support.h"

namespace dexplan {
namespace {

using namespace dexplan::search_test;

TEST(FeasibilityCheckerCounts, EachRefusalIsCountedUnderItsCauseAndPhaseWithTheFingerAtFault) {
  // Finger 1 reaches nothing; finger 0 reaches everything, and a fingertip ball collides below the floor (z < 0).
  Doubles d(2, [](int finger, const Vector3&) { return finger == 0; });
  const Pose resting = At(0, 0, 0.5);  // the cube's bottom face centre is on the floor
  EXPECT_TRUE(d.checker.RobotHolds(resting, {kTop, -1}));
  EXPECT_FALSE(d.checker.RobotHolds(resting, {kTop, kPlusX}));      // finger 1 cannot reach
  EXPECT_FALSE(d.checker.RobotHolds(resting, {kBottom, -1}));       // finger 0's ball is in the floor
  {
    const FeasibilityChecker::PhaseScope level2(d.checker, FeasibilityChecker::Phase::kLevel2);
    EXPECT_FALSE(d.checker.RobotHolds(resting, {-1, kMinusX}));
    // Moving up with no finger: the mechanics refuse.
    EXPECT_FALSE(d.checker.MechanicsAllow(resting, Twist(Twist::Unit(2)), {}, ContactMode(), {-1, -1}));
  }
  EXPECT_FALSE(d.checker.RobotHolds(resting, {kBottom, -1}));  // back in the RRT's phase

  const RejectionCounts& rrt = d.checker.counters().rrt;
  EXPECT_EQ(rrt.checked, 4u);
  EXPECT_EQ(rrt.unreachable, 1u);
  EXPECT_EQ(rrt.in_collision, 2u);
  EXPECT_EQ(rrt.mechanics, 0u);
  EXPECT_EQ(rrt.sampled, 3u);
  EXPECT_EQ(rrt.unreachable_by_finger, (std::vector<std::uint64_t>{0, 1}));
  EXPECT_EQ(rrt.collision_by_finger, (std::vector<std::uint64_t>{2, 0}));
  EXPECT_EQ(rrt.collision_between_fingers, 0u);
  const RejectionCounts& level2 = d.checker.counters().level2;
  EXPECT_EQ(level2.checked, 1u);
  EXPECT_EQ(level2.unreachable, 1u);
  EXPECT_EQ(level2.mechanics, 1u);
  EXPECT_EQ(level2.refused(), 2u);
  EXPECT_EQ(level2.unreachable_by_finger, (std::vector<std::uint64_t>{0, 1}));

  d.checker.ResetCounters();
  EXPECT_EQ(d.checker.counters().rrt.refused(), 0u);
  EXPECT_EQ(d.checker.counters().level2.checked, 0u);
}

TEST(FeasibilityCheckerCounts, ARegraspTheFingersPresentCannotHoldIsARelocationRefusal) {
  Doubles d(1);
  // In the air (no floor contact), with the only finger moving from the top to the side: nothing holds the cube
  // while it moves.
  const Pose in_air = At(0, 0, 3);
  const FeasibilityChecker::PhaseScope level2(d.checker, FeasibilityChecker::Phase::kLevel2);
  EXPECT_FALSE(d.checker.RelocationFeasible(in_air, {}, {kTop}, {kPlusX}));
  EXPECT_EQ(d.checker.counters().level2.relocation_not_held, 1u);
  EXPECT_EQ(d.checker.counters().level2.refused(), 1u);
  EXPECT_EQ(d.checker.counters().rrt.refused(), 0u);
}

// Whether a relocation holds the object still depends only on the fingers present throughout it: a memo keeps one
// verdict per set, so candidates that share it cost one check; screening checks an unknown verdict only where no
// finger is present (the environment alone), and leaves other unknown sets to the full relocation check.
TEST(FeasibilityChecker, RelocationHoldsStillIsCheckedOncePerSetOfFingersPresent) {
  Doubles d(2);
  const Pose air = At(0, 0, 1.5);  // no environment contact: only a finger present holds the cube
  const Placement before{kPlusX, kMinusX};
  RelocationMemo memo;
  // Both fingers move: nothing is present throughout, and the cube falls.
  EXPECT_FALSE(d.checker.RelocationHoldsStill(air, {}, before, {kPlusY, kMinusY}, &memo, /*screen=*/true));
  const int after_first = d.mechanics.calls;
  EXPECT_EQ(after_first, 1);
  EXPECT_FALSE(d.checker.RelocationHoldsStill(air, {}, before, {kMinusY, kPlusY}, &memo, /*screen=*/true));
  EXPECT_FALSE(d.checker.RelocationFeasible(air, {}, before, {kMinusY, -1}, &memo));
  EXPECT_EQ(d.mechanics.calls, after_first) << "the verdict for no finger present was checked again";
  EXPECT_EQ(d.checker.counters().rrt.relocation_not_held, 3u);
  // Finger 0 stays: unknown, so screening lets it pass unchecked; the relocation check then checks and keeps it.
  EXPECT_TRUE(d.checker.RelocationHoldsStill(air, {}, before, {kPlusX, kPlusY}, &memo, /*screen=*/true));
  EXPECT_EQ(d.mechanics.calls, after_first);
  EXPECT_TRUE(d.checker.RelocationFeasible(air, {}, before, {kPlusX, kPlusY}, &memo));
  EXPECT_EQ(d.mechanics.calls, after_first + 1);
  EXPECT_TRUE(d.checker.RelocationHoldsStill(air, {}, before, {kPlusX, kMinusY}, &memo, /*screen=*/true));
  EXPECT_EQ(d.mechanics.calls, after_first + 1);
  // No change: nothing to check.
  EXPECT_TRUE(d.checker.RelocationHoldsStill(air, {}, before, before, &memo));
  EXPECT_EQ(d.mechanics.calls, after_first + 1);
}

}  // namespace
}  // namespace dexplan
