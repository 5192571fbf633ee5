// Level 2 on a hand-made object trajectory: the unit cube slides along +x on the floor through 5 timesteps,
// x = 0, 0.5, 1, 1.5, 2 (poses 0.1 apart inside each step), held by one point finger that reaches only world
// points with 0.25 <= x <= 1.75. The centre of the +x face (A) is at world x + 0.5: reachable at timesteps 0 to 2
// and not beyond; the centre of the -x face (B) at x - 0.5: reachable from timestep 2 on. The cube moves only with
// a finger on it and rests on the floor without one. So A holds steps 0 and 1, B steps 2 and 3 and the rest at
// timestep 4, and the only plan with one relocation puts the finger on A, then moves it to B at timestep 2.
#include "dexplan/search/level2.h"

#include <gtest/gtest.h>

#include "search_test_support.h"

namespace dexplan {
namespace {

using namespace dexplan::search_test;

const Placement kA{kPlusX};
const Placement kB{kMinusX};
const Placement kFree{-1};

bool InReach(int, const Vector3& p) { return p.x() >= 0.25 && p.x() <= 1.75; }

/// The slide: timesteps every 0.5, integrated poses every 0.1, the environment contacts of each; at height z (0.5:
/// on the floor).
std::shared_ptr<ObjectTrajectory> Slide(const WorldView& world, double z = 0.5) {
  auto t = std::make_shared<ObjectTrajectory>();
  const int steps = 4;
  const int substeps = 5;
  for (int k = 0; k <= steps; ++k) {
    const Pose pose = At(0.5 * k, 0, z);
    t->poses.push_back(pose);
    t->contacts.push_back(world.EnvironmentContacts(pose));
    t->level1_state.push_back(k);
  }
  for (int k = 0; k < steps; ++k) {
    std::vector<Pose> path;
    std::vector<std::vector<ContactPoint>> contacts;
    for (int j = 0; j <= substeps; ++j) {
      path.push_back(At(0.5 * k + 0.1 * j, 0, z));
      contacts.push_back(world.EnvironmentContacts(path.back()));
    }
    t->step_paths.push_back(std::move(path));
    t->step_contacts.push_back(std::move(contacts));
    t->step_placements.emplace_back();
  }
  return t;
}

/// Only the two face centres A and B as surface points.
std::vector<ContactPoint> TwoPoints() {
  const auto faces = FaceCentres();
  return {faces[kPlusX], faces[kMinusX]};
}

Level2Options SmallLevel2() {
  Level2Options o;
  o.candidates = 30;
  return o;
}

void ExpectPlacements(const RobotPlan& plan, const std::vector<TimedPlacement>& expected) {
  ASSERT_EQ(plan.placements.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(plan.placements[i].timestep, expected[i].timestep) << "placement " << i;
    EXPECT_EQ(plan.placements[i].placement, expected[i].placement) << "placement " << i;
  }
}

/// A plan holds the whole trajectory: each placement every step from its timestep to the next placement's, the
/// last one to the end (and at rest there), and each relocation passes the finger-relocation check.
void ExpectPlanHolds(Level2Search& level2, const FeasibilityChecker& checker, const RobotPlan& plan) {
  ASSERT_TRUE(plan.found);
  ASSERT_FALSE(plan.placements.empty());
  EXPECT_EQ(plan.placements.front().timestep, 0);
  const ObjectTrajectory& traj = level2.trajectory();
  for (std::size_t i = 0; i < plan.placements.size(); ++i) {
    const TimedPlacement& p = plan.placements[i];
    const int end = i + 1 < plan.placements.size() ? plan.placements[i + 1].timestep : traj.size();
    ASSERT_LE(p.timestep, end);
    for (int t = p.timestep; t < end; ++t) {
      EXPECT_TRUE(level2.StepValid(p.placement, t)) << PlacementKey(p.placement) << " at step " << t;
    }
    if (i + 1 < plan.placements.size()) {
      const auto e = static_cast<std::size_t>(end);
      EXPECT_TRUE(checker.RelocationFeasible(traj.poses[e], traj.contacts[e], p.placement, plan.placements[i + 1].placement))
          << "relocation at " << end;
    }
  }
}

TEST(Level2Search, StepValidAndLastFeasibleTimestepFollowTheReach) {
  Doubles d(1, InReach, false, 0.5, TwoPoints());
  Level2Search level2(d.checker, Slide(d.world), SmallLevel2(), kA);
  ASSERT_EQ(level2.trajectory().size(), 5);
  const std::vector<bool> a{true, true, false, false, false};
  const std::vector<bool> b{false, false, true, true, true};
  const std::vector<bool> none{false, false, false, false, true};  // the floor alone holds the cube at rest only
  for (int t = 0; t < 5; ++t) {
    const auto i = static_cast<std::size_t>(t);
    EXPECT_EQ(level2.StepValid(kA, t), a[i]) << "A at step " << t;
    EXPECT_EQ(level2.StepValid(kB, t), b[i]) << "B at step " << t;
    EXPECT_EQ(level2.StepValid(kFree, t), none[i]) << "no finger at step " << t;
  }
  EXPECT_EQ(level2.LastFeasibleTimestep(kA, 0), 1);
  EXPECT_EQ(level2.LastFeasibleTimestep(kA, 1), 1);
  EXPECT_EQ(level2.LastFeasibleTimestep(kA, 2), 1);  // start - 1: not even its first step
  EXPECT_EQ(level2.LastFeasibleTimestep(kB, 0), -1);
  EXPECT_EQ(level2.LastFeasibleTimestep(kB, 1), 0);
  EXPECT_EQ(level2.LastFeasibleTimestep(kB, 2), 4);
  EXPECT_EQ(level2.LastFeasibleTimestep(kB, 4), 4);
  EXPECT_EQ(level2.LastFeasibleTimestep(kFree, 0), -1);
  EXPECT_EQ(level2.LastFeasibleTimestep(kFree, 4), 4);
  // The root (A at timestep 0) holds to timestep 1, and that is as far as anything found so far gets.
  EXPECT_EQ(level2.furthest_timestep(), 1);
}

// The search moves the finger from A to B exactly where A stops holding (t_max + 1 = 2): not before (B cannot
// hold step 1) and not after (A cannot hold step 2).
TEST(Level2Search, RelocatesWhereTheFirstPlacementStopsHolding) {
  Doubles d(1, InReach, false, 0.5, TwoPoints());
  Level2Search level2(d.checker, Slide(d.world), SmallLevel2(), kA);
  Rng rng(1);
  const RobotPlan plan = level2.Search(20, 5, rng, Deadline::Never());
  ASSERT_TRUE(plan.found);
  ExpectPlacements(plan, {{0, kA}, {2, kB}});
  EXPECT_DOUBLE_EQ(plan.reward, 0.5);
  EXPECT_DOUBLE_EQ(FeatureValue(plan.features, "placements"), 2.0);
  EXPECT_EQ(level2.furthest_timestep(), 4);
  ExpectPlanHolds(level2, d.checker, plan);
}

// From no finger at all (the root cannot even make the first step), the finger is put down at timestep 0 at once.
TEST(Level2Search, PutsTheFirstFingerDownAtOnceFromAnEmptyRoot) {
  Doubles d(1, InReach, false, 0.5, TwoPoints());
  Level2Search level2(d.checker, Slide(d.world), SmallLevel2(), kFree);
  EXPECT_EQ(level2.furthest_timestep(), -1);
  Rng rng(2);
  const RobotPlan plan = level2.Search(20, 5, rng, Deadline::Never());
  ExpectPlacements(plan, {{0, kFree}, {0, kA}, {2, kB}});
  EXPECT_DOUBLE_EQ(plan.reward, 1.0 / 3.0);
  ExpectPlanHolds(level2, d.checker, plan);
}

// With all six face centres, the ±y and top faces can take over at timestep 1 or 2 and hold to timestep 3, so
// plans with two relocations exist too; the task rewards fewer placements and the search returns the best plan.
TEST(Level2Search, ReturnsTheBestOfSeveralValidPlans) {
  Doubles d(1, InReach);
  Level2Search level2(d.checker, Slide(d.world), SmallLevel2(), kA);
  EXPECT_TRUE(level2.AddCandidatePath({{0, kA}, {1, Placement{kTop}}, {3, kB}}));  // valid, with two relocations
  EXPECT_EQ(level2.LastFeasibleTimestep(Placement{kTop}, 1), 2);
  Rng rng(3);
  const RobotPlan plan = level2.Search(30, 10, rng, Deadline::Never());
  ExpectPlacements(plan, {{0, kA}, {2, kB}});
  EXPECT_DOUBLE_EQ(plan.reward, 0.5);
  ExpectPlanHolds(level2, d.checker, plan);
}

TEST(Level2Search, IsDeterministicForASeed) {
  auto run = [] {
    Doubles d(1, InReach);
    Level2Search level2(d.checker, Slide(d.world), SmallLevel2(), kFree);
    Rng rng(9);
    return level2.Search(10, 3, rng, Deadline::Never());
  };
  const RobotPlan a = run();
  const RobotPlan b = run();
  ASSERT_TRUE(a.found);
  ExpectPlacements(b, a.placements);
  EXPECT_EQ(a.reward, b.reward);
}

// A known sequence is accepted when every placement holds up to the next relocation and each relocation is valid;
// it then is the plan the search returns without any iteration of its own.
TEST(Level2Search, AddCandidatePathAcceptsAValidSequence) {
  Doubles d(1, InReach, false, 0.5, TwoPoints());
  for (const Placement& root : {kA, kFree}) {
    SCOPED_TRACE("root " + PlacementKey(root));
    Level2Search level2(d.checker, Slide(d.world), SmallLevel2(), root);
    EXPECT_TRUE(level2.AddCandidatePath({{0, kA}, {2, kB}}));
    EXPECT_EQ(level2.furthest_timestep(), 4);
    Rng rng(1);
    const RobotPlan plan = level2.Search(0, 0, rng, Deadline::Never());
    ASSERT_TRUE(plan.found);
    if (root == kFree) {
      ExpectPlacements(plan, {{0, kFree}, {0, kA}, {2, kB}});
    } else {
      ExpectPlacements(plan, {{0, kA}, {2, kB}});
    }
  }
}

// Refused: a placement that cannot hold its first step, a relocation after the current placement stopped holding,
// a sequence that stops short of the end, and one past the trajectory. A refused sequence leaves no plan.
TEST(Level2Search, AddCandidatePathRefusesAnInvalidSequence) {
  Doubles d(1, InReach, false, 0.5, TwoPoints());
  const std::vector<std::vector<TimedPlacement>> invalid = {
      {{0, kFree}, {0, kA}, {1, kB}},  // B cannot hold step 1
      {{0, kFree}, {0, kA}, {3, kB}},  // A cannot hold step 2
      {{0, kFree}, {0, kA}},           // A holds to timestep 1 only
      {{0, kFree}, {0, kB}, {2, kA}},  // B cannot hold step 0
      {{0, kFree}, {0, kA}, {2, kB}, {5, kA}},  // there is no timestep 5
  };
  for (std::size_t i = 0; i < invalid.size(); ++i) {
    SCOPED_TRACE("sequence " + std::to_string(i));
    Level2Search level2(d.checker, Slide(d.world), SmallLevel2(), kFree);
    EXPECT_FALSE(level2.AddCandidatePath(invalid[i]));
    Rng rng(1);
    EXPECT_FALSE(level2.Search(0, 0, rng, Deadline::Never()).found);
  }
}

// The root's own placement must hold up to the relocation too: with the finger on A from the start, moving it to
// B at timestep 3 leaves step 2 (where A is out of reach) unheld. (AddCandidatePath once exempted the root from
// this check at every timestep, not only at its own, where a root that cannot even start may be replaced at once.)
TEST(Level2Search, AddCandidatePathRefusesARootPlacementKeptTooLong) {
  Doubles d(1, InReach, false, 0.5, TwoPoints());
  Level2Search level2(d.checker, Slide(d.world), SmallLevel2(), kA);
  EXPECT_FALSE(level2.AddCandidatePath({{0, kA}, {3, kB}}));
  Rng rng(1);
  EXPECT_FALSE(level2.Search(0, 0, rng, Deadline::Never()).found);
}

// The commits back out of dead ends. The cube is carried through the air (no floor to hold it), so one finger
// cannot relocate (nothing holds the cube while it moves): the finger put down at timestep 0 must hold it all the
// way. Its surface points are the centres of the +y, +x (A), -x (B) and top faces; it reaches world points with
// x <= 1.2, and the +y face's centre everywhere: the +y face holds the whole path, the others only its first part
// (B to timestep 2, the top to 1, A to 0), and each of those is a dead end. With one iteration per commit, the
// first child committed to is often not +y; the search must back up to the root and try the others, for every
// seed.
TEST(Level2Search, BacksOutOfDeadEnds) {
  const auto faces = FaceCentres();
  Doubles d(1, [](int, const Vector3& p) { return p.y() > 0.4 || p.x() <= 1.2; }, false, 0.5,
            {faces[kPlusX], faces[kMinusX], faces[kPlusY], faces[kTop]});
  const Placement plus_y{2};  // the index of the +y face's centre among the surface points
  const Placement top{3};
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Level2Search level2(d.checker, Slide(d.world, 1.5), SmallLevel2(), kFree);
    ASSERT_EQ(level2.LastFeasibleTimestep(plus_y, 0), 4);
    ASSERT_EQ(level2.LastFeasibleTimestep(kB, 0), 2);
    ASSERT_EQ(level2.LastFeasibleTimestep(top, 0), 1);
    ASSERT_FALSE(d.checker.RelocationFeasible(level2.trajectory().poses[1], {}, kA, plus_y));
    Rng rng(seed);
    const RobotPlan plan = level2.Search(1, 1, rng, Deadline::Never());
    ASSERT_TRUE(plan.found);
    ExpectPlacements(plan, {{0, kFree}, {0, plus_y}});
    ExpectPlanHolds(level2, d.checker, plan);
  }
}

}  // namespace
}  // namespace dexplan
