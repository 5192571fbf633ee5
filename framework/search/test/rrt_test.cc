// The RRT on a unit cube resting on a floor, pushed by one free point fingertip (test doubles whose verdicts the
// tests can recompute): the paths Explore returns, the tree it grows, and the object trajectory made from a path.
#include "dexplan/search/rrt.h"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "dexplan/search/level1.h"
#include "dexplan/search/level2.h"
#include "search_test_support.h"

namespace dexplan {
namespace {

using namespace dexplan::search_test;

/// Sampling in the floor's plane (the cube upright, turned about z), 1 unit per extension at most.
RrtOptions FloorOptions() {
  RrtOptions o;
  o.max_samples = 50;
  o.goal_threshold = 0.1;
  o.bounds_lower = Vector3(-1, -1.5, 0.5);
  o.bounds_upper = Vector3(3.5, 1.5, 0.5);
  o.rotation_axis = Vector3::UnitZ();
  return o;
}

bool AllContacting(const ContactMode& mode) {
  return std::all_of(mode.states.begin(), mode.states.end(), [](ContactState s) { return s == ContactState::kContacting; });
}

TEST(ContactRrt, ModesOfTheRestingCube) {
  Doubles d(1, {}, /*push_only=*/true);
  ContactRrt rrt(d.checker, At(0, 0, 0.5), At(1, 0, 0.5), FloorOptions());
  ASSERT_EQ(rrt.size(), 1);
  EXPECT_EQ(rrt.node(0).contacts.size(), 4u);  // the bottom corners
  EXPECT_EQ(rrt.node(0).placement, Placement{-1});
  const auto& modes = rrt.Modes(0);
  ASSERT_EQ(modes.size(), 10u);
  EXPECT_TRUE(AllContacting(modes.front()));
  EXPECT_TRUE(std::none_of(modes.back().states.begin(), modes.back().states.end(),
                           [](ContactState s) { return s == ContactState::kContacting; }));
  EXPECT_DOUBLE_EQ(rrt.Distance(At(0, 0, 0.5), At(1, 0, 0.5)), 1.0);
}

// The goal 2.5 away: at least three extensions of at most 1 each. The path starts at the root, chains parents,
// ends within the goal threshold, is marked explored (and nothing else is), and every edge of the tree is
// consistent and feasible as Level 2 checks it. With push_only, each step must have a finger pushing the cube
// along its motion, which the edge records.
TEST(ContactRrt, ExploreReachesAReachableGoalAlongAWellFormedPath) {
  Doubles d(1, {}, /*push_only=*/true);
  const Pose goal = At(2.5, 0, 0.5);
  ContactRrt rrt(d.checker, At(0, 0, 0.5), goal, FloorOptions());
  Rng rng(7);
  const std::vector<int> path = rrt.Explore(0, 0, rng, Deadline::Never());
  ASSERT_GE(path.size(), 4u) << "a path of " << path.size() << " nodes";
  EXPECT_EQ(path.front(), 0);
  EXPECT_LE(rrt.Distance(rrt.node(path.back()).pose, goal), rrt.options().goal_threshold);
  for (std::size_t k = 1; k < path.size(); ++k) EXPECT_EQ(rrt.node(path[k]).parent, path[k - 1]) << k;
  const std::set<int> on_path(path.begin(), path.end());
  for (int i = 0; i < rrt.size(); ++i) EXPECT_EQ(rrt.node(i).explored, on_path.count(i) == 1) << "node " << i;
  // Only the selected mode is tried at the root.
  for (int i = 1; i < rrt.size(); ++i) {
    if (rrt.node(i).parent == 0) {
      EXPECT_EQ(rrt.node(i).edge_cs_index, 0) << "node " << i;
    }
  }
  ExpectTreeWellFormed(rrt, d.checker);
  // The path slides on the floor (the cube is never lifted: nothing pushes it up) and every step is pushed.
  for (std::size_t k = 1; k < path.size(); ++k) {
    const RrtNode& n = rrt.node(path[k]);
    for (std::size_t j = 0; j + 1 < n.edge_path.size(); ++j) {
      EXPECT_NEAR(n.edge_path[j].position.z(), 0.5, 1e-3);
      const Twist twist = BodyTwistTowards(n.edge_path[j], n.edge_path[j + 1]);
      const RobotContacts fingers = d.checker.ToRobotContacts(n.edge_placements[j]);
      EXPECT_TRUE(d.mechanics.Pushes(twist, d.robot.PointContacts(fingers, n.edge_path[j])))
          << "node " << path[k] << " step " << j;
    }
  }
}

// A second Explore in the same mode returns a new path: through no node the first one handed out, except the root.
TEST(ContactRrt, ASecondExploreHandsOutNewNodesOnly) {
  Doubles d(1, {}, /*push_only=*/true);
  const Pose goal = At(1.5, 0, 0.5);
  ContactRrt rrt(d.checker, At(0, 0, 0.5), goal, FloorOptions());
  Rng rng(3);
  const std::vector<int> first = rrt.Explore(0, 0, rng, Deadline::Never());
  ASSERT_GE(first.size(), 2u);
  const std::vector<int> second = rrt.Explore(0, 0, rng, Deadline::Never());
  ASSERT_GE(second.size(), 2u);
  EXPECT_EQ(second.front(), 0);
  EXPECT_LE(rrt.Distance(rrt.node(second.back()).pose, goal), rrt.options().goal_threshold);
  for (std::size_t k = 1; k < second.size(); ++k) {
    EXPECT_EQ(std::count(first.begin(), first.end(), second[k]), 0) << "node " << second[k] << " handed out twice";
    EXPECT_EQ(rrt.node(second[k]).parent, second[k - 1]);
    EXPECT_TRUE(rrt.node(second[k]).explored);
  }
  ExpectTreeWellFormed(rrt, d.checker);
}

// 20 away with 5 samples of at most 1 (plus the projection) each: out of reach of the budget. The tree grew
// (so the failure is the budget's, not an immobile cube's) but no path was handed out.
TEST(ContactRrt, ExploreReturnsNothingWhenTheGoalIsBeyondTheBudget) {
  Doubles d(1, {}, /*push_only=*/true);
  RrtOptions options = FloorOptions();
  options.max_samples = 5;
  options.bounds_upper = Vector3(21, 1.5, 0.5);
  const Pose goal = At(20, 0, 0.5);
  ContactRrt rrt(d.checker, At(0, 0, 0.5), goal, options);
  Rng rng(7);
  EXPECT_TRUE(rrt.Explore(0, 0, rng, Deadline::Never()).empty());
  EXPECT_GT(rrt.size(), 1);
  for (int i = 0; i < rrt.size(); ++i) {
    EXPECT_FALSE(rrt.node(i).explored) << "node " << i;
    EXPECT_GT(rrt.Distance(rrt.node(i).pose, goal), 10.0) << "node " << i;
  }
  ExpectTreeWellFormed(rrt, d.checker);
}

// A fingertip that reaches nothing cannot push: no extension is feasible, nothing is added, nothing returned.
TEST(ContactRrt, ExploreReturnsNothingWhenNoContactsCanMoveTheObject) {
  Doubles d(1, [](int, const Vector3&) { return false; }, /*push_only=*/true);
  ContactRrt rrt(d.checker, At(0, 0, 0.5), At(0.5, 0, 0.5), FloorOptions());
  Rng rng(7);
  EXPECT_TRUE(rrt.Explore(0, 0, rng, Deadline::Never()).empty());
  EXPECT_EQ(rrt.size(), 1);
  EXPECT_FALSE(rrt.node(0).explored);
}

// An expired deadline: not a single extension.
TEST(ContactRrt, ExploreStopsAtTheDeadline) {
  Doubles d(1, {}, /*push_only=*/true);
  ContactRrt rrt(d.checker, At(0, 0, 0.5), At(0.5, 0, 0.5), FloorOptions());
  Rng rng(7);
  const Deadline deadline = Deadline::Never();
  deadline.Cancel();
  EXPECT_TRUE(rrt.Explore(0, 0, rng, deadline).empty());
  EXPECT_EQ(rrt.size(), 1);
  EXPECT_EQ(d.mechanics.calls, 0);
}

// keep_contacts: the robot relocates at nodes only, so each edge is made with one placement throughout, and a
// child starts with its parent's contacts or with ones a valid relocation reaches from them. A finger pushes only
// within 25 degrees of its normal here, so no face can push the cube diagonally: the path needs both the -x and
// the -y face, and a relocation between them.
TEST(ContactRrt, KeepContactsHoldsOnePlacementPerEdge) {
  Doubles d(1, {}, /*push_only=*/true, /*push_cos=*/0.9);
  RrtOptions options = FloorOptions();
  options.feasibility = ContactFeasibility::kKeepContacts;
  const Pose goal = At(1.2, 1.2, 0.5);
  ContactRrt rrt(d.checker, At(0, 0, 0.5), goal, options);
  Rng rng(4);
  const std::vector<int> path = rrt.Explore(0, 0, rng, Deadline::Never());
  ASSERT_GE(path.size(), 2u);
  EXPECT_LE(rrt.Distance(rrt.node(path.back()).pose, goal), options.goal_threshold);
  ExpectTreeWellFormed(rrt, d.checker);
  int relocations = 0;
  for (int i = 1; i < rrt.size(); ++i) {
    const RrtNode& n = rrt.node(i);
    for (const Placement& p : n.edge_placements) EXPECT_EQ(p, n.placement) << "node " << i;
    const RrtNode& parent = rrt.node(n.parent);
    if (d.checker.IsEmpty(parent.placement) || parent.placement == n.placement) continue;
    ++relocations;
    EXPECT_TRUE(d.checker.RelocationFeasible(parent.pose, parent.contacts, parent.placement, n.placement)) << i;
  }
  EXPECT_GT(relocations, 0);
  std::set<Placement> on_path;
  for (std::size_t k = 1; k < path.size(); ++k) on_path.insert(rrt.node(path[k]).placement);
  EXPECT_GE(on_path.size(), 2u);
}

// chain_contacts carries contacts along edges and changes them mid-edge, as Level 2 needs them: two fingers, the
// first reaching world x <= 0.9 only, the second x >= 0.6 only, push the cube 2.5 along +x by its -x face (at
// world x - 0.5), so the first must hand over to the second on the way. Each step's contacts still reach the
// object where the step ends (the robot changes contacts there), every change mid-edge is a valid relocation, and
// the carried sequence along the path is a complete Level-2 plan as it stands.
TEST(ContactRrt, ChainContactsCarriesASequenceLevel2Keeps) {
  Doubles d(2, [](int finger, const Vector3& p) { return finger == 0 ? p.x() <= 0.9 : p.x() >= 0.6; },
            /*push_only=*/true);
  RrtOptions options = FloorOptions();
  options.feasibility = ContactFeasibility::kChainContacts;
  options.goal_bias = 0.9;
  const Pose goal = At(2.5, 0, 0.5);
  ContactRrt rrt(d.checker, At(0, 0, 0.5), goal, options);
  Rng rng(5);
  const std::vector<int> path = rrt.Explore(0, 0, rng, Deadline::Never());
  ASSERT_GE(path.size(), 2u);
  EXPECT_LE(rrt.Distance(rrt.node(path.back()).pose, goal), options.goal_threshold);
  ExpectTreeWellFormed(rrt, d.checker);
  int changes = 0;
  for (int i = 1; i < rrt.size(); ++i) {
    const RrtNode& n = rrt.node(i);
    for (std::size_t j = 0; j + 1 < n.edge_path.size(); ++j) {
      EXPECT_TRUE(d.checker.RobotHolds(n.edge_path[j + 1], n.edge_placements[j])) << "node " << i << " step " << j;
      if (j == 0 || n.edge_placements[j] == n.edge_placements[j - 1]) continue;
      ++changes;
      EXPECT_TRUE(d.checker.RelocationFeasible(n.edge_path[j], n.edge_contacts[j], n.edge_placements[j - 1],
                                               n.edge_placements[j]))
          << "node " << i << " step " << j;
    }
  }
  std::set<Placement> used;
  for (std::size_t k = 1; k < path.size(); ++k) {
    for (const Placement& p : rrt.node(path[k]).edge_placements) used.insert(p);
  }
  EXPECT_GE(used.size(), 2u) << "no hand-over on the path";
  EXPECT_GT(changes, 0);
  // The carried sequence, as Level 1 hands it to Level 2.
  const auto trajectory = MakeTrajectory(rrt, path, 0.3, /*at_contact_changes=*/true);
  std::vector<TimedPlacement> carried;
  for (int t = 0; t + 1 < trajectory->size(); ++t) {
    const Placement& p = trajectory->step_placements[static_cast<std::size_t>(t)];
    if (carried.empty() || carried.back().placement != p) carried.push_back({t, p});
  }
  Level2Search level2(d.checker, trajectory, Level2Options{}, rrt.node(0).placement);
  EXPECT_TRUE(level2.AddCandidatePath(carried));
}

// The object trajectory of a path: one timestep per node (no refinement), each step the node's edge, with its
// contacts and the placement that held it; with refinement, extra timesteps inside edges, each step at most about
// the refinement distance long, and still the same poses end to end.
TEST(MakeTrajectory, FollowsThePathsEdges) {
  Doubles d(1, {}, /*push_only=*/true);
  ContactRrt rrt(d.checker, At(0, 0, 0.5), At(2.5, 0, 0.5), FloorOptions());
  Rng rng(7);
  const std::vector<int> path = rrt.Explore(0, 0, rng, Deadline::Never());
  ASSERT_GE(path.size(), 3u);

  const auto coarse = MakeTrajectory(rrt, path, 0.0, false);
  ASSERT_EQ(coarse->size(), static_cast<int>(path.size()));
  ASSERT_EQ(coarse->step_paths.size(), path.size() - 1);
  ASSERT_EQ(coarse->step_contacts.size(), path.size() - 1);
  ASSERT_EQ(coarse->step_placements.size(), path.size() - 1);
  ASSERT_EQ(coarse->contacts.size(), path.size());
  for (std::size_t t = 0; t < path.size(); ++t) {
    EXPECT_TRUE(SamePose(coarse->poses[t], rrt.node(path[t]).pose)) << t;
    EXPECT_EQ(coarse->contacts[t].size(), rrt.node(path[t]).contacts.size()) << t;
    EXPECT_EQ(coarse->level1_state[t], static_cast<int>(t));
  }
  for (std::size_t t = 0; t + 1 < path.size(); ++t) {
    const RrtNode& n = rrt.node(path[t + 1]);
    EXPECT_EQ(coarse->step_paths[t].size(), n.edge_path.size()) << t;
    EXPECT_EQ(coarse->step_contacts[t].size(), coarse->step_paths[t].size()) << t;
    EXPECT_EQ(coarse->step_placements[t], n.placement) << t;
  }

  const double refine = 0.3;
  const auto fine = MakeTrajectory(rrt, path, refine, false);
  ASSERT_GT(fine->size(), coarse->size());
  ASSERT_EQ(fine->step_paths.size() + 1, static_cast<std::size_t>(fine->size()));
  ASSERT_EQ(fine->level1_state.size(), static_cast<std::size_t>(fine->size()));
  EXPECT_EQ(fine->level1_state.front(), 0);
  EXPECT_EQ(fine->level1_state.back(), static_cast<int>(path.size()) - 1);
  std::vector<Pose> joined{fine->poses.front()};
  for (int t = 0; t + 1 < fine->size(); ++t) {
    const auto& step = fine->step_paths[static_cast<std::size_t>(t)];
    EXPECT_TRUE(SamePose(step.front(), fine->poses[static_cast<std::size_t>(t)])) << t;
    EXPECT_TRUE(SamePose(step.back(), fine->poses[static_cast<std::size_t>(t) + 1])) << t;
    EXPECT_LE(fine->level1_state[static_cast<std::size_t>(t)], fine->level1_state[static_cast<std::size_t>(t) + 1]);
    // A step ends at the first pose at least `refine` from its start, or at the end of its edge; poses are at
    // most one integration step (0.04) apart.
    EXPECT_LT(rrt.Distance(step.front(), step[step.size() - 2]), refine) << t;
    joined.insert(joined.end(), step.begin() + 1, step.end());
  }
  std::vector<Pose> edges{rrt.node(0).pose};
  for (std::size_t k = 1; k < path.size(); ++k) {
    const auto& e = rrt.node(path[k]).edge_path;
    edges.insert(edges.end(), e.begin() + 1, e.end());
  }
  ASSERT_EQ(joined.size(), edges.size());
  for (std::size_t i = 0; i < joined.size(); ++i) EXPECT_TRUE(SamePose(joined[i], edges[i])) << i;
}

}  // namespace
}  // namespace dexplan
