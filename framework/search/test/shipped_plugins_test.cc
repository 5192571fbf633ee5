// The search with the shipped plugins, loaded from the build tree's plugin folder through the plugin host: a unit box
// on a table pushed along the table by one free spherical fingertip (free_spheres), quasi-static mechanics
// (quasistatic) and the extrinsic-dexterity task, in a real world (framework/world). What the search returns is
// checked again with the same plugins, step by step.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "dexplan/plugin_host/plugin_host.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/search/level1.h"
#include "dexplan/search/options.h"
#include "dexplan/search/planner.h"
#include "dexplan/world/world.h"
#include "search_test_support.h"

namespace dexplan {
namespace {

using namespace dexplan::search_test;

#ifdef DEXPLAN_BUILD_PLUGIN_DIR

Config ConfigOf(std::initializer_list<std::pair<std::string, Config>> entries) {
  Config c = Config::Map();
  for (const auto& [key, value] : entries) c.Set(key, value);
  return c;
}

WorldDescription BoxOnATable() {
  WorldDescription w;
  w.object.geometry.kind = Geometry::Kind::kBox;
  w.object.geometry.size = Vector3::Ones();
  w.object.surface_points = 60;
  w.object.disabled_normal_directions = {Vector3(0, 0, -1), Vector3(0, 0, 1)};
  EnvironmentBody table;
  table.geometry.kind = Geometry::Kind::kBox;
  table.geometry.size = Vector3(8, 8, 1);
  table.pose = At(0, 0, -0.5);
  w.environment = {table};
  w.physics.robot_friction = 0.8;
  w.physics.environment_friction = 0.3;
  return w;
}

/// A host that looks in the build tree's plugin folder first.
PluginHost Host() {
  return PluginHost(std::vector<PluginSearchPath>{{std::string(DEXPLAN_BUILD_PLUGIN_DIR), "the build tree's plugin folder"}});
}

class ShippedPlugins : public testing::Test {
 protected:
  void SetUp() override {
    PluginHost host = Host();
    robot_ = host.Create<Robot>("free_spheres", ConfigOf({{"fingers", Config::Int(1)},
                                                         {"radius", Config::Double(0.1)},
                                                         {"contact", Config::String("patch")}}));
    mechanics_ = host.Create<Mechanics>("quasistatic", Config());
    task_ = host.Create<Task>("extrinsic_dexterity", Config());
    Rng world_rng(1);
    world_ = World::Build(BoxOnATable(), world_rng);
    checker_ = std::make_unique<FeasibilityChecker>(*world_, world_->object().properties(), *robot_, *mechanics_, *task_);
  }

  static RrtOptions PushOptions() {
    RrtOptions o;
    o.goal_threshold = 0.1;
    o.rotation_axis = Vector3::UnitZ();
    o.bounds_lower = Vector3(-1, -1, 0.5);
    o.bounds_upper = Vector3(2.5, 1.5, 0.5);
    return o;
  }

  PluginPtr<Robot> robot_;
  PluginPtr<Mechanics> mechanics_;
  PluginPtr<Task> task_;
  std::unique_ptr<World> world_;
  std::unique_ptr<FeasibilityChecker> checker_;
};

// Explore in the sliding mode reaches the goal; the tree is well formed and every step of it is feasible with the
// robot and the mechanics as Level 2 checks it. The finger held the box from behind: on a face it can push +x
// from (a normal into the box with a positive x part).
// Putting a finger down is a relocation too: the object must stay at rest meanwhile, held by the fingers present
// and the environment. Found by the soak: the search checked this only when a finger was lifted, so a plan could
// place a finger while the object hung in the air from another, and fail verification.
TEST_F(ShippedPlugins, PlacingAFingerNeedsTheObjectHeldStill) {
  const Placement none{-1};
  Placement one{-1};
  const auto& points = world_->ObjectSurfacePoints();
  for (std::size_t k = 0; k < points.size() && one[0] < 0; ++k) {
    if (points[k].normal.x() < -0.9) one[0] = static_cast<int>(k);  // on the +x side, pushing in
  }
  ASSERT_GE(one[0], 0);
  // On the table: the table holds the box while the finger is put down.
  const Pose on_table = At(0, 0, 0.5);
  const std::vector<ContactPoint> table = world_->EnvironmentContacts(on_table);
  ASSERT_FALSE(table.empty());
  EXPECT_TRUE(checker_->RelocationFeasible(on_table, table, none, one));
  // In the air, with nothing else: one finger cannot hold the box still against gravity.
  const Pose in_air = At(0, 0, 3.0);
  ASSERT_TRUE(world_->EnvironmentContacts(in_air).empty());
  EXPECT_FALSE(checker_->RelocationFeasible(in_air, {}, none, one));
}

TEST_F(ShippedPlugins, RrtPushesTheBoxToTheGoal) {
  const Pose start = At(0, 0, 0.5);
  const Pose goal = At(1.5, 0, 0.5);
  ContactRrt rrt(*checker_, start, goal, PushOptions());
  ASSERT_EQ(rrt.node(0).contacts.size(), 4u);
  Rng rng(1);
  const std::vector<int> path = rrt.Explore(0, 0, rng, Deadline::Never());
  ASSERT_GE(path.size(), 3u);  // 1.5 in extensions of at most 1
  EXPECT_EQ(path.front(), 0);
  EXPECT_LE(rrt.Distance(rrt.node(path.back()).pose, goal), 0.1);
  for (std::size_t k = 1; k < path.size(); ++k) EXPECT_EQ(rrt.node(path[k]).parent, path[k - 1]);
  ExpectTreeWellFormed(rrt, *checker_);
  const auto& points = checker_->surface_points();
  for (std::size_t k = 1; k < path.size(); ++k) {
    const RrtNode& n = rrt.node(path[k]);
    ASSERT_FALSE(checker_->IsEmpty(n.placement)) << "the box moved without a finger";
    for (std::size_t j = 0; j + 1 < n.edge_path.size(); ++j) {
      const int p = n.edge_placements[j][0];
      ASSERT_GE(p, 0);
      const Vector3 motion = n.edge_path[j + 1].position - n.edge_path[j].position;
      // In the world frame: the finger's push has a component along the motion.
      EXPECT_GT((n.edge_path[j].orientation * points[static_cast<std::size_t>(p)].normal).dot(motion), 0.0)
          << "node " << path[k] << " step " << j;
    }
  }
  // A finger whose workspace is far from the box cannot push it: the same search fails and adds nothing.
  PluginHost host = Host();
  const Eigen::VectorXd far_box = (Eigen::VectorXd(6) << 5, 6, 5, 6, 5, 6).finished();
  auto far = host.Create<Robot>("free_spheres",
                                ConfigOf({{"fingers", Config::Int(1)}, {"workspaces", Config::VectorList({far_box})}}));
  FeasibilityChecker unreachable(*world_, world_->object().properties(), *far, *mechanics_, *task_);
  ContactRrt stuck(unreachable, start, goal, PushOptions());
  Rng rng2(1);
  EXPECT_TRUE(stuck.Explore(0, 0, rng2, Deadline::Never()).empty());
  EXPECT_EQ(stuck.size(), 1);
}

// The whole search, pushing the box 1.7 and turning it by 0.8 rad, with Level 2 relocating inside edges too: it
// finds a plan whose reward is the task's reward of its features, whose trajectory runs from the start to the
// goal, and whose robot plan holds every step of it (each placement from its timestep to the next, the last one at
// rest at the goal, every relocation valid), as a fresh Level-2 search over the same trajectory checks; the same
// seed gives the same plan.
TEST_F(ShippedPlugins, PlannerFindsAPlanThatHoldsUnderTheSamePlugins) {
  SearchOptions options;
  options.seed = 4;
  options.rrt = PushOptions();
  options.level1.refine_distance = 0.3;  // Level 2 may relocate every 0.3 inside edges
  options.level1.first_iterations = 3;
  options.level1.iterations = 2;
  options.level1.level2_first_iterations = 10;
  options.level1.level2_iterations = 3;
  options.level1.final_level2_first_iterations = 10;
  options.level1.final_level2_iterations = 3;
  options.level1.level2.candidates = 50;
  const Pose start = At(0, 0, 0.5);
  const Pose goal(Vector3(1.6, 0.6, 0.5), Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Vector3::UnitZ())));
  // A safety net only: the search ends long before it, and a search stopped by it fails the test.
  const Deadline budget = Deadline::After(20);
  const SearchOutcome outcome = RunPlanner(*checker_, start, goal, options, budget);
  ASSERT_TRUE(outcome.found);
  ASSERT_FALSE(outcome.stats.stopped_by_budget);
  EXPECT_DOUBLE_EQ(outcome.reward, task_->Level1Reward(outcome.level1_features));
  EXPECT_GT(outcome.reward, 0.0);
  ASSERT_EQ(outcome.stats.reward_history.size(), static_cast<std::size_t>(outcome.stats.level1_iterations));
  EXPECT_DOUBLE_EQ(outcome.stats.reward_history.back().best_reward, outcome.reward);

  ASSERT_NE(outcome.trajectory, nullptr);
  const ObjectTrajectory& traj = *outcome.trajectory;
  ASSERT_GE(traj.size(), 2);
  EXPECT_TRUE(SamePose(traj.poses.front(), start));
  EXPECT_LE(PoseDistance(traj.poses.back(), goal, 1.0, 1.0), options.rrt.goal_threshold);
  EXPECT_EQ(outcome.level1_states.size(), static_cast<std::size_t>(traj.level1_state.back()) + 1);

  const RobotPlan& plan = outcome.robot_plan;
  ASSERT_TRUE(plan.found);

  // No finger at the start, then one put down, and (turning the box on the way) at least one relocation.
  ASSERT_GE(plan.placements.size(), 3u);
  EXPECT_EQ(plan.placements.front().timestep, 0);
  EXPECT_TRUE(checker_->IsEmpty(plan.placements.front().placement));
  Level2Search check(*checker_, outcome.trajectory, Level2Options{}, plan.placements.front().placement);
  for (std::size_t i = 0; i < plan.placements.size(); ++i) {
    const TimedPlacement& p = plan.placements[i];
    const int end = i + 1 < plan.placements.size() ? plan.placements[i + 1].timestep : traj.size();
    ASSERT_LE(p.timestep, end) << "placement " << i;
    for (int t = p.timestep; t < end; ++t) {
      EXPECT_TRUE(check.StepValid(p.placement, t)) << PlacementKey(p.placement) << " at step " << t;
    }
    if (i + 1 < plan.placements.size()) {
      const auto e = static_cast<std::size_t>(end);
      EXPECT_TRUE(checker_->RelocationFeasible(traj.poses[e], traj.contacts[e], p.placement,
                                               plan.placements[i + 1].placement))
          << "relocation at " << end;
    }
  }
  EXPECT_EQ(check.LastFeasibleTimestep(plan.placements.back().placement, plan.placements.back().timestep),
            traj.size() - 1);

  const SearchOutcome again = RunPlanner(*checker_, start, goal, options, budget);
  ASSERT_TRUE(again.found);
  EXPECT_EQ(again.level1_states.size(), outcome.level1_states.size());
  EXPECT_EQ(again.reward, outcome.reward);
  EXPECT_EQ(again.stats.level1_iterations, outcome.stats.level1_iterations);
  ASSERT_EQ(again.robot_plan.placements.size(), plan.placements.size());
  for (std::size_t i = 0; i < plan.placements.size(); ++i) {
    EXPECT_EQ(again.robot_plan.placements[i].timestep, plan.placements[i].timestep);
    EXPECT_EQ(again.robot_plan.placements[i].placement, plan.placements[i].placement);
  }
}

// The parallel search (root parallelism): workers with plugin instances of their own over the one world.
class ParallelSearch : public ShippedPlugins {
 protected:
  /// Worker k's checks over fresh instances of the fixture's plugins (the plugin contract: one thread each).
  const FeasibilityChecker* Worker(int k) {
    if (k == 0) return checker_.get();
    PluginHost host = Host();
    robots_.push_back(host.Create<Robot>("free_spheres", ConfigOf({{"fingers", Config::Int(1)},
                                                                   {"radius", Config::Double(0.1)},
                                                                   {"contact", Config::String("patch")}})));
    mechanics_list_.push_back(host.Create<Mechanics>("quasistatic", Config()));
    tasks_.push_back(host.Create<Task>("extrinsic_dexterity", Config()));
    checkers_.push_back(std::make_unique<FeasibilityChecker>(*world_, world_->object().properties(), *robots_.back(),
                                                             *mechanics_list_.back(), *tasks_.back()));
    return checkers_.back().get();
  }
  std::vector<const FeasibilityChecker*> Workers(int n) {
    std::vector<const FeasibilityChecker*> all;
    for (int k = 0; k < n; ++k) all.push_back(Worker(k));
    return all;
  }
  static SearchOptions Options() {
    SearchOptions options;
    options.seed = 7;
    options.rrt = PushOptions();
    options.level1.first_iterations = 3;
    options.level1.iterations = 2;
    options.level1.level2_first_iterations = 5;
    options.level1.level2_iterations = 2;
    options.level1.final_level2_first_iterations = 5;
    options.level1.final_level2_iterations = 2;
    return options;
  }

  std::vector<PluginPtr<Robot>> robots_;
  std::vector<PluginPtr<Mechanics>> mechanics_list_;
  std::vector<PluginPtr<Task>> tasks_;
  std::vector<std::unique_ptr<FeasibilityChecker>> checkers_;
};

const Pose kStart = At(0, 0, 0.5);
const Pose kGoal(Vector3(1.4, 0.4, 0.5), Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Vector3::UnitZ())));

void ExpectSamePlan(const SearchOutcome& a, const SearchOutcome& b) {
  ASSERT_EQ(a.found, b.found);
  EXPECT_EQ(a.level1_states, b.level1_states);
  EXPECT_EQ(a.reward, b.reward);
  ASSERT_EQ(a.robot_plan.placements.size(), b.robot_plan.placements.size());
  for (std::size_t i = 0; i < a.robot_plan.placements.size(); ++i) {
    EXPECT_EQ(a.robot_plan.placements[i].timestep, b.robot_plan.placements[i].timestep);
    EXPECT_EQ(a.robot_plan.placements[i].placement, b.robot_plan.placements[i].placement);
  }
  ASSERT_EQ(a.trajectory == nullptr, b.trajectory == nullptr);
  if (a.trajectory) {
    ASSERT_EQ(a.trajectory->size(), b.trajectory->size());
    for (int t = 0; t < a.trajectory->size(); ++t) {
      EXPECT_TRUE(SamePose(a.trajectory->poses[static_cast<std::size_t>(t)], b.trajectory->poses[static_cast<std::size_t>(t)]));
    }
  }
}

TEST(WorkerSeeds, WorkerZeroKeepsTheSeedAndTheOthersDiffer) {
  EXPECT_EQ(WorkerSeed(42, 0), 42u);
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < 64; ++k) seeds.push_back(WorkerSeed(42, k));
  std::sort(seeds.begin(), seeds.end());
  EXPECT_EQ(std::unique(seeds.begin(), seeds.end()), seeds.end());
  EXPECT_EQ(WorkerSeed(42, 5), WorkerSeed(42, 5));
  EXPECT_NE(WorkerSeed(42, 5), WorkerSeed(43, 5));
  EXPECT_EQ(ResolveThreads(3), 3);
  EXPECT_GE(ResolveThreads(0), 1);
}

// DEXPLAN_THREADS is the default where neither the command line nor the task sets a number; a bad value is an
// input error naming it, never a silent fallback.
TEST(ResolveThreads, TakesTheDefaultFromDexplanThreads) {
  const char* before = std::getenv("DEXPLAN_THREADS");
  const std::optional<std::string> saved = before ? std::optional<std::string>(before) : std::nullopt;
  setenv("DEXPLAN_THREADS", "3", 1);
  EXPECT_EQ(ResolveThreads(0), 3);
  EXPECT_EQ(ResolveThreads(2), 2);
  for (const char* bad : {"0", "-2", "two", "3x", "257"}) {
    setenv("DEXPLAN_THREADS", bad, 1);
    try {
      ResolveThreads(0);
      ADD_FAILURE() << "DEXPLAN_THREADS=" << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("DEXPLAN_THREADS is '") + bad + "'"), std::string::npos);
    }
    EXPECT_EQ(ResolveThreads(4), 4);
  }
  unsetenv("DEXPLAN_THREADS");
  EXPECT_EQ(ResolveThreads(0), std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
  if (saved) setenv("DEXPLAN_THREADS", saved->c_str(), 1);
}

// The rule, recomputed: each worker's search on its own (serially, with its seed) finishes with some number of
// checks; the parallel search returns the plan of the one with the fewest, the same plan the serial search of its
// seed finds; and the same again on a second run.
//
// The test needs a seed where another worker than the first wins (else it shows little): the first of seeds 7, 8,
// ... that gives one.
TEST_F(ParallelSearch, ThePlanIsThatOfTheWorkerFinishingWithTheFewestChecks) {
  SearchOptions options = Options();
  const std::vector<const FeasibilityChecker*> workers = Workers(3);
  int expected = -1;
  std::vector<SearchOutcome> serial;
  for (; options.seed < Options().seed + 10 && expected <= 0; ++options.seed) {
    expected = -1;
    std::uint64_t fewest = 0;
    serial.clear();
    for (int k = 0; k < 3; ++k) {
      SearchOptions mine = options;
      mine.seed = WorkerSeed(options.seed, k);
      serial.push_back(RunPlanner(*workers[static_cast<std::size_t>(k)], kStart, kGoal, mine, Deadline::After(30)));
      ASSERT_FALSE(serial.back().stats.stopped_by_budget) << "worker " << k;
      const std::uint64_t work = workers[static_cast<std::size_t>(k)]->work();
      if (serial.back().found && (expected < 0 || work < fewest)) expected = k, fewest = work;
    }
  }
  --options.seed;
  ASSERT_GT(expected, 0) << "in seeds " << Options().seed << " to " << options.seed
                         << " the first worker always won or none found a plan";
  const SearchOutcome parallel = RunParallelPlanner(workers, kStart, kGoal, options, Deadline::After(30));
  ASSERT_TRUE(parallel.found);
  EXPECT_EQ(parallel.stats.threads, 3);
  EXPECT_EQ(parallel.stats.worker, expected);
  ExpectSamePlan(parallel, serial[static_cast<std::size_t>(expected)]);
  const SearchOutcome again = RunParallelPlanner(workers, kStart, kGoal, options, Deadline::After(30));
  EXPECT_EQ(again.stats.worker, expected);
  ExpectSamePlan(again, parallel);
}

TEST_F(ParallelSearch, OneWorkerIsTheSerialSearch) {
  const SearchOptions options = Options();
  const SearchOutcome serial = RunPlanner(*checker_, kStart, kGoal, options, Deadline::After(30));
  const SearchOutcome one = RunParallelPlanner({checker_.get()}, kStart, kGoal, options, Deadline::After(30));
  EXPECT_EQ(one.stats.threads, 1);
  EXPECT_EQ(one.stats.worker, 0);
  ExpectSamePlan(one, serial);
}

TEST_F(ParallelSearch, AnytimeReturnsAFinishedPlan) {
  SearchOptions options = Options();
  options.anytime = true;
  const SearchOutcome outcome = RunParallelPlanner(Workers(2), kStart, kGoal, options, Deadline::After(30));
  ASSERT_TRUE(outcome.found);
  EXPECT_FALSE(outcome.stats.stopped_by_budget);
  EXPECT_EQ(outcome.stats.threads, 2);
}

// A cancel of the caller's deadline (Ctrl-C) stops every worker, and the diagnosis of no plan sums theirs.
TEST_F(ParallelSearch, ACancelStopsEveryWorkerAndTheCountsAreSummed) {
  const SearchOptions options = Options();
  const Pose unreachable = At(30, 0, 0.5);  // outside the sampling box: the RRT never gets there
  const Deadline deadline = Deadline::Never();
  std::thread canceller([deadline] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    deadline.Cancel();
  });
  const auto started = std::chrono::steady_clock::now();
  const SearchOutcome outcome = RunParallelPlanner(Workers(2), kStart, unreachable, options, deadline);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  canceller.join();
  EXPECT_FALSE(outcome.found);
  EXPECT_LT(seconds, 5.0);
  EXPECT_TRUE(outcome.stats.stopped_by_budget);
  EXPECT_EQ(outcome.stats.threads, 2);
  const std::uint64_t checked = checker_->counters().rrt.checked + checkers_.front()->counters().rrt.checked;
  EXPECT_EQ(outcome.stats.diagnosis.rrt.checked, checked);
  EXPECT_GT(outcome.stats.diagnosis.rrt.checked, checker_->counters().rrt.checked);
}

// Restarts: a search that stalls with no plan starts again from a new tree and seed, at points counted in checks,
// so the same seed gives the same restarts and the same plan; the counts of the runs given up are kept.
TEST_F(ParallelSearch, RestartsAreReproducibleAndCounted) {
  SearchOptions options = Options();
  options.restart_checks = 30;  // tiny: many searches stall early
  options.rrt.max_samples = 5;
  // The first seed whose search restarts and then finds a plan.
  SearchOutcome first;
  for (options.seed = 1; options.seed <= 40; ++options.seed) {
    first = RunPlanner(*checker_, kStart, kGoal, options, Deadline::After(60));
    if (first.found && first.stats.restarts > 0) break;
  }
  ASSERT_TRUE(first.found) << "no seed up to 40 restarted and found a plan";
  EXPECT_FALSE(first.stats.stopped_by_budget);
  EXPECT_GE(first.stats.restarts, 1);
  ASSERT_EQ(first.stats.reward_history.size(), static_cast<std::size_t>(first.stats.level1_iterations));
  for (std::size_t i = 1; i < first.stats.reward_history.size(); ++i) {
    EXPECT_GT(first.stats.reward_history[i].iteration, first.stats.reward_history[i - 1].iteration);
  }
  const SearchOutcome again = RunPlanner(*checker_, kStart, kGoal, options, Deadline::After(60));
  EXPECT_EQ(again.stats.restarts, first.stats.restarts);
  ExpectSamePlan(again, first);
  // Without restarts the same seed searches differently (the first run is given up here).
  options.restart_checks = 0;
  const SearchOutcome plain = RunPlanner(*checker_, kStart, kGoal, options, Deadline::After(60));
  EXPECT_EQ(plain.stats.restarts, 0);
}

// A finger that reaches nowhere near the box: the RRT never moves it, so the search makes no progress after its
// first checks, keeps restarting until its budget, and the diagnosis sums the runs.
TEST_F(ParallelSearch, AStalledSearchRestartsUntilItsBudget) {
  PluginHost host = Host();
  const Eigen::VectorXd far_box = (Eigen::VectorXd(6) << 5, 6, 5, 6, 5, 6).finished();
  auto far = host.Create<Robot>("free_spheres",
                                ConfigOf({{"fingers", Config::Int(1)}, {"workspaces", Config::VectorList({far_box})}}));
  const FeasibilityChecker stuck(*world_, world_->object().properties(), *far, *mechanics_, *task_);
  SearchOptions options = Options();
  options.restart_checks = 20;
  const SearchOutcome outcome = RunPlanner(stuck, kStart, kGoal, options, Deadline::After(1.0));
  EXPECT_FALSE(outcome.found);
  EXPECT_TRUE(outcome.stats.stopped_by_budget);
  EXPECT_GE(outcome.stats.restarts, 1);
  EXPECT_EQ(outcome.stats.diagnosis.rrt.checked, stuck.counters().rrt.checked);
  EXPECT_GT(outcome.stats.diagnosis.closest_distance, 0.0);
}

/// Quasi-static mechanics that fail as a broken plugin would, on every call.
class BrokenMechanics : public Mechanics {
 public:
  BrokenMechanics() { Configure(Config()); }

 protected:
  MechanicsResult DoCheckStep(const MechanicsQuery&, const ObjectProperties&) const override {
    throw PluginError(ErrorKind::kPluginFailure, "broken mechanics: no model");
  }
};

// A plugin error in one worker stops the others and reaches the caller.
TEST_F(ParallelSearch, AWorkersErrorReachesTheCaller) {
  const BrokenMechanics broken;
  const FeasibilityChecker bad(*world_, world_->object().properties(), *robot_, broken, *task_);
  std::vector<const FeasibilityChecker*> workers = {checker_.get(), &bad};
  EXPECT_THROW(RunParallelPlanner(workers, kStart, kGoal, Options(), Deadline::After(30)), PluginError);
}

#else

TEST(ShippedPlugins, NotBuilt) { GTEST_SKIP() << "the plugins are not built (DEXPLAN_BUILD_PLUGINS=OFF)"; }

#endif

}  // namespace
}  // namespace dexplan
