// Level 1 on a problem small enough to follow every iteration: the unit cube on the floor is to be lifted 1 straight
// up. Of the 10 CS modes of its four floor contacts, the all-contacting one (mode 0) allows no upward motion at all
// and the all-separating one (the last) lifts it to the goal in one extension; with goal_bias 1 an Explore tries
// exactly that extension, so the RRT adds a node only when Level 1 explores the last mode. The task gives the
// modes the prior the test sets, a Level-1 reward of 0.5 for every plan, and lambda 0 until a plan exists.
#include "dexplan/search/level1.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "search_test_support.h"

namespace dexplan {
namespace {

using namespace dexplan::search_test;

RrtOptions LiftOptions() {
  RrtOptions o;
  o.max_samples = 5;
  o.goal_bias = 1.0;
  o.goal_threshold = 0.1;
  return o;
}

/// The searches here end within milliseconds; a broken one may never commit to a plan. This deadline only turns
/// such a hang into a failure (the tests require that it did not stop the search).
Deadline SafetyNet() { return Deadline::After(10); }

Level1Options SmallLevel1() {
  Level1Options o;
  o.first_iterations = 8;
  o.iterations = 2;
  o.level2_first_iterations = 5;
  o.level2_iterations = 2;
  o.final_level2_first_iterations = 5;
  o.final_level2_iterations = 2;
  o.level2.candidates = 20;
  return o;
}

/// The prior of the lift problem: p0 on the all-contacting mode, 1 - p0 on the all-separating one, 0 elsewhere.
std::vector<double> LiftPrior(std::size_t modes, double p0) {
  std::vector<double> prior;
  for (std::size_t m = 0; m < modes; ++m) prior.push_back(m == 0 ? p0 : m + 1 == modes ? 1.0 - p0 : 0.0);
  return prior;
}

struct LiftCase {
  double p0;
  /// The iteration that first explores the lifting mode. At the root (visits N, eta 0.1) UCT scores a mode
  /// value + lambda * estimate + 0.1 * prior * sqrt(N) / (1 + visits of the mode). Until the lift is tried every
  /// reward is 0 and lambda is 0, so: at N = 0 every mode scores 0 and the first, mode 0, is taken; afterwards
  /// mode 0 (visited N times) scores 0.1 p0 sqrt(N) / (1 + N) and the lift 0.1 (1 - p0) sqrt(N), so the lift is
  /// taken at the first N with (1 - p0) (1 + N) > p0, at iteration N + 1.
  int first_lift_iteration;
};

class LiftSelection : public testing::TestWithParam<LiftCase> {};

// p0 = 0.4: N = 1 (0.6 * 2 > 0.4): iteration 2. p0 = 0.7: N = 2 (0.3 * 3 = 0.9 > 0.7; at N = 1, 0.6 < 0.7):
// iteration 3. p0 = 0.85: N = 5 (0.15 * 6 = 0.9 > 0.85; at N = 4, 0.75 < 0.85): iteration 6.
INSTANTIATE_TEST_SUITE_P(Priors, LiftSelection,
                         testing::Values(LiftCase{0.4, 2}, LiftCase{0.7, 3}, LiftCase{0.85, 6}),
                         [](const testing::TestParamInfo<LiftCase>& p) {
                           return "p0_" + std::to_string(static_cast<int>(std::lround(100 * p.param.p0)));
                         });

TEST_P(LiftSelection, UctWithTheModePriorDecidesWhenTheLiftIsFirstTried) {
  const LiftCase c = GetParam();
  Doubles d(1);
  const Pose goal = At(0, 0, 1.5);
  ContactRrt rrt(d.checker, At(0, 0, 0.5), goal, LiftOptions());
  const std::size_t modes = rrt.Modes(0).size();
  ASSERT_EQ(modes, 10u);
  d.task.mode_prior = LiftPrior(modes, c.p0);
  Level1Search search(d.checker, rrt, SmallLevel1(), Placement{-1});
  Rng rng(1);
  const SearchOutcome outcome = search.Run(rng, SafetyNet());

  ASSERT_FALSE(outcome.stats.stopped_by_budget);
  ASSERT_TRUE(outcome.found);
  const auto& history = outcome.stats.reward_history;
  ASSERT_GE(history.size(), static_cast<std::size_t>(c.first_lift_iteration));
  for (int i = 0; i + 1 < c.first_lift_iteration; ++i) {
    EXPECT_EQ(history[static_cast<std::size_t>(i)].reward, 0.0) << "iteration " << i + 1 << " found a plan";
  }
  EXPECT_EQ(history[static_cast<std::size_t>(c.first_lift_iteration) - 1].reward, 0.5)
      << "iteration " << c.first_lift_iteration << " did not lift";
  // Only the lift ever added a node: the root and its one child in the last mode, the plan's Level-1 states.
  ASSERT_EQ(rrt.size(), 2);
  EXPECT_EQ(rrt.node(1).parent, 0);
  EXPECT_EQ(rrt.node(1).edge_cs_index, static_cast<int>(modes) - 1);
  EXPECT_LE(rrt.Distance(rrt.node(1).pose, goal), 0.1);
  EXPECT_EQ(outcome.level1_states, (std::vector<int>{0, 1}));
  // The Level-1 tree: the root, its 10 mode nodes, and the leaf; the leaf was evaluated by one Level-2 search
  // (later visits reuse its reward).
  EXPECT_EQ(outcome.stats.level1_nodes, 12);
  EXPECT_EQ(outcome.stats.rrt_nodes, 2);
  EXPECT_EQ(outcome.stats.level2_searches, 1);
}

// The statistics of a run agree with one another and with the plan: one reward sample per iteration, numbered in
// order, the best column the running maximum, the outcome's reward the task's reward of the outcome's features.
TEST(Level1Search, RewardHistoryAndStatisticsAgreeWithThePlan) {
  Doubles d(1);
  const Pose start = At(0, 0, 0.5);
  const Pose goal = At(0, 0, 1.5);
  ContactRrt rrt(d.checker, start, goal, LiftOptions());
  d.task.mode_prior = LiftPrior(rrt.Modes(0).size(), 0.7);
  d.task.level1_reward = 0.75;
  Level1Search search(d.checker, rrt, SmallLevel1(), Placement{-1});
  Rng rng(1);
  const SearchOutcome outcome = search.Run(rng, SafetyNet());

  ASSERT_TRUE(outcome.found);
  EXPECT_FALSE(outcome.stats.stopped_by_budget);
  const auto& history = outcome.stats.reward_history;
  ASSERT_EQ(history.size(), static_cast<std::size_t>(outcome.stats.level1_iterations));
  // The first 8 iterations from the root, then at least one from the committed mode node.
  EXPECT_GT(outcome.stats.level1_iterations, 8);
  double best = 0.0;
  for (std::size_t i = 0; i < history.size(); ++i) {
    EXPECT_EQ(history[i].iteration, static_cast<int>(i) + 1);
    EXPECT_TRUE(history[i].reward == 0.0 || history[i].reward == 0.75) << history[i].reward;
    best = std::max(best, history[i].reward);
    EXPECT_EQ(history[i].best_reward, best) << "iteration " << i + 1;
    if (i > 0) {
      EXPECT_GE(history[i].seconds, history[i - 1].seconds);
    }
  }
  EXPECT_EQ(outcome.reward, best);
  EXPECT_EQ(outcome.reward, d.task.Level1Reward(outcome.level1_features));
  EXPECT_EQ(FeatureValue(outcome.level1_features, "states"), 2.0);
  EXPECT_GE(outcome.stats.time_to_first_plan_s, 0.0);

  // The trajectory is the Level-1 states' path, and the robot plan holds it: the root placement (no finger) at
  // timestep 0, then the finger put down at once (nothing can lift the cube without one).
  ASSERT_NE(outcome.trajectory, nullptr);
  ASSERT_EQ(outcome.trajectory->size(), 2);
  EXPECT_TRUE(SamePose(outcome.trajectory->poses.front(), start));
  EXPECT_TRUE(SamePose(outcome.trajectory->poses.back(), rrt.node(1).pose));
  const RobotPlan& plan = outcome.robot_plan;
  ASSERT_TRUE(plan.found);
  ASSERT_EQ(plan.placements.size(), 2u);
  EXPECT_EQ(plan.placements[0].timestep, 0);
  EXPECT_EQ(plan.placements[0].placement, Placement{-1});
  EXPECT_EQ(plan.placements[1].timestep, 0);
  ASSERT_EQ(plan.placements[1].placement.size(), 1u);
  EXPECT_GE(plan.placements[1].placement[0], 0);
  EXPECT_NE(plan.placements[1].placement[0], kBottom);  // under the cube, in the floor
  EXPECT_DOUBLE_EQ(plan.reward, 0.5);                   // 1 / (2 placements)
  // What the task was shown for the plan: the two states and the robot path on Level-1 states.
  ASSERT_FALSE(d.task.level1_paths.empty());
  const PathSummary& shown = d.task.level1_paths.back();
  EXPECT_EQ(shown.object_poses.size(), 2u);
  EXPECT_TRUE(SamePose(shown.goal, goal));
  EXPECT_EQ(shown.last_feasible_timestep, 1);
  ASSERT_EQ(shown.robot_path.size(), 2u);
  EXPECT_EQ(shown.robot_path[1].surface_points, plan.placements[1].placement);
}

// Same seed, same search.
TEST(Level1Search, IsDeterministicForASeed) {
  auto run = [](std::uint64_t seed) {
    Doubles d(1);
    ContactRrt rrt(d.checker, At(0, 0, 0.5), At(0, 0, 1.5), LiftOptions());
    d.task.mode_prior = LiftPrior(rrt.Modes(0).size(), 0.7);
    Level1Search search(d.checker, rrt, SmallLevel1(), Placement{-1});
    Rng rng(seed);
    return search.Run(rng, SafetyNet());
  };
  const SearchOutcome a = run(11);
  const SearchOutcome b = run(11);
  ASSERT_TRUE(a.found && b.found);
  ASSERT_FALSE(a.stats.stopped_by_budget || b.stats.stopped_by_budget);
  EXPECT_EQ(a.stats.level1_iterations, b.stats.level1_iterations);
  EXPECT_EQ(a.level1_states, b.level1_states);
  ASSERT_EQ(a.robot_plan.placements.size(), b.robot_plan.placements.size());
  for (std::size_t i = 0; i < a.robot_plan.placements.size(); ++i) {
    EXPECT_EQ(a.robot_plan.placements[i].timestep, b.robot_plan.placements[i].timestep);
    EXPECT_EQ(a.robot_plan.placements[i].placement, b.robot_plan.placements[i].placement);
  }
}

// Starting within the goal threshold, the plan is to hold the object where it is: no iteration, one state, and a
// robot plan that holds the cube at rest (the floor does, without a finger).
TEST(Level1Search, AtTheGoalAlreadyThePlanIsToHoldTheObject) {
  Doubles d(1);
  ContactRrt rrt(d.checker, At(0, 0, 0.5), At(0.05, 0, 0.5), LiftOptions());
  Level1Search search(d.checker, rrt, SmallLevel1(), Placement{-1});
  Rng rng(1);
  const SearchOutcome outcome = search.Run(rng, SafetyNet());
  ASSERT_FALSE(outcome.stats.stopped_by_budget);
  ASSERT_TRUE(outcome.found);
  EXPECT_EQ(outcome.level1_states, std::vector<int>{0});
  ASSERT_NE(outcome.trajectory, nullptr);
  EXPECT_EQ(outcome.trajectory->size(), 1);
  EXPECT_EQ(outcome.stats.level1_iterations, 0);
  EXPECT_TRUE(outcome.stats.reward_history.empty());
  ASSERT_TRUE(outcome.robot_plan.found);
  ASSERT_EQ(outcome.robot_plan.placements.size(), 1u);
  EXPECT_EQ(outcome.robot_plan.placements[0].placement, Placement{-1});
  EXPECT_EQ(outcome.reward, 0.5);
  EXPECT_EQ(rrt.size(), 1);
}

// A finger that reaches nothing cannot lift the cube: every iteration explores in vain and scores 0, no plan is
// made up, and the search stops when its deadline expires (here cancelled by the task after 20 root selections:
// the lift problem's root is selected once per iteration).
TEST(Level1Search, FindsNothingWhenNothingCanMoveTheObjectAndStopsAtTheDeadline) {
  Doubles d(1, [](int, const Vector3&) { return false; });
  ContactRrt rrt(d.checker, At(0, 0, 0.5), At(0, 0, 1.5), LiftOptions());
  const Deadline deadline = SafetyNet();
  d.task.cancel_after_mode_queries = 20;
  d.task.to_cancel = deadline;
  Level1Search search(d.checker, rrt, SmallLevel1(), Placement{-1});
  Rng rng(1);
  const SearchOutcome outcome = search.Run(rng, deadline);
  EXPECT_FALSE(outcome.found);
  EXPECT_TRUE(outcome.stats.stopped_by_budget);
  EXPECT_EQ(outcome.stats.level1_iterations, 20);
  ASSERT_EQ(outcome.stats.reward_history.size(), 20u);
  for (const auto& sample : outcome.stats.reward_history) EXPECT_EQ(sample.best_reward, 0.0);
  EXPECT_EQ(outcome.stats.level2_searches, 0);
  EXPECT_EQ(rrt.size(), 1);
  EXPECT_FALSE(outcome.robot_plan.found);
}


// With any_contacts the RRT changes the robot contacts inside an edge where those it has stop working. Here the
// lift to the goal takes two fingers in turn on the cube's sides: finger 0 reaches them up to a height of 1,
// finger 1 from 0.8 up. No placement holds the whole edge, so Level 2 on the path's own two timesteps finds
// nothing; Level 1 then gives it a timestep where the RRT handed over, and the plan relocates there from finger 0
// to finger 1.
TEST(Level1Search, WithAnyContactsLevel2MayRelocateWhereTheRrtChangedContacts) {
  std::vector<ContactPoint> sides = FaceCentres();
  sides.resize(4);  // +x, -x, +y, -y
  Doubles d(
      2, [](int finger, const Vector3& p) { return finger == 0 ? p.z() <= 1.0 : p.z() >= 0.8; }, false, 0.5, sides);
  ContactRrt rrt(d.checker, At(0, 0, 0.5), At(0, 0, 1.5), LiftOptions());
  ASSERT_EQ(rrt.options().feasibility, ContactFeasibility::kAnyContacts);
  d.task.mode_prior = LiftPrior(rrt.Modes(0).size(), 0.4);
  Level1Search search(d.checker, rrt, SmallLevel1(), Placement{-1, -1});
  Rng rng(1);
  const SearchOutcome outcome = search.Run(rng, SafetyNet());

  ASSERT_TRUE(outcome.found);
  ASSERT_EQ(outcome.level1_states.size(), 2u);
  ASSERT_NE(outcome.trajectory, nullptr);
  const int last = outcome.trajectory->size() - 1;
  EXPECT_GT(last, 1) << "no timestep inside the edge";
  // On the path's own timesteps Level 2 has no plan.
  const auto coarse = MakeTrajectory(rrt, outcome.level1_states, 0.0, /*at_contact_changes=*/false);
  ASSERT_EQ(coarse->size(), 2);
  Level2Search level2(d.checker, coarse, SmallLevel1().level2, Placement{-1, -1});
  EXPECT_FALSE(level2.Search(20, 5, rng, SafetyNet()).found);
  // The plan: finger 0 first, then finger 1 from a timestep inside the edge on.
  const auto& placements = outcome.robot_plan.placements;
  ASSERT_GE(placements.size(), 3u);
  bool handed_over = false;
  for (std::size_t i = 1; i < placements.size(); ++i) {
    const Placement& before = placements[i - 1].placement;
    const Placement& after = placements[i].placement;
    handed_over = handed_over || (before[0] >= 0 && after[1] >= 0 && after[0] < 0 && placements[i].timestep > 0 &&
                                  placements[i].timestep < last);
  }
  EXPECT_TRUE(handed_over);
}

}  // namespace
}  // namespace dexplan
