// Plans through the framework's API: a plan of a shipped task verifies, survives plan.json unchanged, gives the
// original's output.csv layout, and the verifier finds each kind of damage done to it.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dexplan/config/task_file.h"
#include "dexplan/plan/plan_io.h"
#include "dexplan/session/session.h"
#include "dexplan/session/task_plugins.h"
#include "dexplan/search/level1.h"
#include "dexplan/search/planner.h"
#include "dexplan/search/rrt.h"

namespace dexplan {
namespace {

namespace fs = std::filesystem;

class PlanAndVerify : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    task_ = new TaskSpec(LoadTaskFile(std::string(DEXPLAN_CONFIGS_DIR) + "/pushing.yaml"));
    task_->search.seed = 1;
    task_->search.time_budget_s = 60;  // ends by its iteration limits
    plugins_ = new TaskPlugins(CreateTaskPlugins(*task_));
    setup_ = new PlanningSetup(PlanningSetup::Build(*task_, *plugins_));
    plan_ = new Plan(setup_->MakePlan(*task_));
  }
  static void TearDownTestSuite() {
    delete plan_;
    delete setup_;
    delete plugins_;
    delete task_;
  }
  static bool Mentions(const VerifyReport& report, const std::string& text) {
    for (const auto& issue : report.issues) {
      if (issue.problem.find(text) != std::string::npos) return true;
    }
    return false;
  }
  // The first motion step with a finger in contact.
  static std::size_t FirstPushingStep() {
    for (std::size_t i = 0; i < plan_->steps.size(); ++i) {
      if (!plan_->steps[i].relocation && plan_->steps[i].robot_contacts.NumActive() > 0) return i;
    }
    return plan_->steps.size();
  }

  static TaskSpec* task_;
  static TaskPlugins* plugins_;
  static PlanningSetup* setup_;
  static Plan* plan_;
};
TaskSpec* PlanAndVerify::task_ = nullptr;
TaskPlugins* PlanAndVerify::plugins_ = nullptr;
PlanningSetup* PlanAndVerify::setup_ = nullptr;
Plan* PlanAndVerify::plan_ = nullptr;

TEST_F(PlanAndVerify, ThePlanIsFoundAndVerifies) {
  ASSERT_TRUE(plan_->found);
  ASSERT_GT(plan_->steps.size(), 10u);
  const VerifyReport report = setup_->Verify(*plan_);
  EXPECT_TRUE(report.ok) << report.Summary();
  EXPECT_EQ(report.steps_checked, static_cast<int>(plan_->steps.size()));
  EXPECT_FALSE(plan_->level1_features.empty());
  EXPECT_FALSE(plan_->level2_features.empty());
}

TEST_F(PlanAndVerify, PlanJsonRoundTripsAndStillVerifies) {
  const std::string text = PlanJsonText(*plan_);
  const Plan back = PlanFromJson(nlohmann::json::parse(text), "plan.json");
  EXPECT_EQ(PlanJsonText(back), text);
  EXPECT_TRUE(setup_->Verify(back).ok);
}

TEST_F(PlanAndVerify, OutputCsvHasTheOriginalLayout) {
  const std::string csv = OutputCsv(*plan_);
  std::istringstream in(csv);
  std::string line;
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    std::size_t fields = 1;
    for (char c : line) fields += c == ',' ? 1 : 0;
    EXPECT_EQ(fields, 6u * static_cast<std::size_t>(plan_->num_fingers) + 7u) << line;
  }
  std::size_t expected = 0;
  for (std::size_t i = 0; i < plan_->steps.size(); ++i) {
    expected += plan_->steps[i].relocation ? (i == 0 ? 0 : 5) : 1;
  }
  EXPECT_EQ(rows, expected);
}

TEST_F(PlanAndVerify, WritesBothFilesWhole) {
  const fs::path dir = fs::temp_directory_path() / ("dexplan_plan_io_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  WritePlanFiles(*plan_, dir.string());
  EXPECT_EQ(ReadPlanFile((dir / "plan.json").string()).steps.size(), plan_->steps.size());
  std::ifstream csv(dir / "output.csv");
  std::stringstream text;
  text << csv.rdbuf();
  EXPECT_EQ(text.str(), OutputCsv(*plan_));
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << entry.path();
  }
  fs::remove_all(dir);
}

TEST_F(PlanAndVerify, FindsAJump) {
  Plan bad = *plan_;
  const std::size_t i = bad.steps.size() / 2;
  bad.steps[i].object_pose.position.y() += 0.3;
  EXPECT_TRUE(Mentions(setup_->Verify(bad), "jumps")) << setup_->Verify(bad).Summary();
}

TEST_F(PlanAndVerify, FindsAPenetration) {
  Plan bad = *plan_;
  const std::size_t i = bad.steps.size() / 2;
  bad.steps[i].object_pose.position.z() -= 0.2;
  EXPECT_TRUE(Mentions(setup_->Verify(bad), "penetrates")) << setup_->Verify(bad).Summary();
}

TEST_F(PlanAndVerify, FindsAFingerOffTheSurface) {
  Plan bad = *plan_;
  const std::size_t i = FirstPushingStep();
  ASSERT_LT(i, bad.steps.size());
  for (auto& f : bad.steps[i].robot_contacts.fingers) {
    if (f) f->position.z() += 0.1;
  }
  EXPECT_TRUE(Mentions(setup_->Verify(bad), "not on an object surface point")) << setup_->Verify(bad).Summary();
}

TEST_F(PlanAndVerify, FindsAPushWithoutTheFinger) {
  Plan bad = *plan_;
  const std::size_t i = FirstPushingStep();
  ASSERT_LT(i, bad.steps.size());
  bad.steps[i].robot_contacts = RobotContacts(bad.steps[i].robot_contacts.size());
  for (auto& p : bad.placements[i]) p = -1;
  EXPECT_TRUE(Mentions(setup_->Verify(bad), "mechanics do not allow")) << setup_->Verify(bad).Summary();
}

TEST_F(PlanAndVerify, FindsAPlanThatStopsShortOfTheGoal) {
  Plan bad = *plan_;
  bad.steps.resize(bad.steps.size() / 2);
  bad.placements.resize(bad.steps.size());
  bad.timesteps.resize(bad.steps.size());
  if (bad.joints.positions.size() > bad.steps.size()) bad.joints.positions.resize(bad.steps.size());
  EXPECT_TRUE(Mentions(setup_->Verify(bad), "from the goal")) << setup_->Verify(bad).Summary();
}

TEST_F(PlanAndVerify, FindsARecordedContactThatIsNotThere) {
  Plan bad = *plan_;
  const std::size_t i = FirstPushingStep();
  ASSERT_LT(i, bad.steps.size());
  ASSERT_FALSE(bad.steps[i].environment_contacts.empty());
  bad.steps[i].environment_contacts.front().position.z() += 0.5;
  EXPECT_TRUE(Mentions(setup_->Verify(bad), "away from the environment")) << setup_->Verify(bad).Summary();
}

TEST_F(PlanAndVerify, FindsRecordedForcesThatSlipOrDoNotBalance) {
  const std::size_t i = FirstPushingStep();
  ASSERT_LT(i, plan_->steps.size());
  ASSERT_FALSE(plan_->steps[i].robot_forces.empty()) << "the search records the forces of every step";
  {
    // A finger force turned far from its normal: outside the friction cone.
    Plan bad = *plan_;
    Vector3& f = bad.steps[i].robot_forces.front();
    f = Vector3(f.norm() + 1.0, 0, 0).cross(Vector3::UnitZ()) * 3.0 + 0.01 * f;
    EXPECT_TRUE(Mentions(setup_->Verify(bad), "outside its friction cone")) << setup_->Verify(bad).Summary();
  }
  {
    Plan bad = *plan_;
    bad.steps[i].robot_forces.push_back(Vector3::UnitZ());
    EXPECT_TRUE(Mentions(setup_->Verify(bad), "robot forces for")) << setup_->Verify(bad).Summary();
  }
}

TEST(VerifyForces, AQuasiStaticPlansForcesMustBalance) {
  TaskSpec task = LoadTaskFile(std::string(DEXPLAN_CONFIGS_DIR) + "/flip_against_wall_quasistatic.yaml");
  task.search.seed = 1;
  const TaskPlugins plugins = CreateTaskPlugins(task);
  const PlanningSetup setup = PlanningSetup::Build(task, plugins);
  const Plan plan = setup.MakePlan(task);
  ASSERT_TRUE(plan.found);
  ASSERT_TRUE(setup.Verify(plan).ok) << setup.Verify(plan).Summary();
  // Every force of a step doubled: still inside the cones, but holding the object up twice as hard.
  Plan bad = plan;
  const std::size_t i = bad.steps.size() / 2;
  for (Vector3& f : bad.steps[i].robot_forces) f *= 2.0;
  for (Vector3& f : bad.steps[i].environment_forces) f *= 2.0;
  const VerifyReport report = setup.Verify(bad);
  bool mentioned = false;
  for (const auto& issue : report.issues) mentioned = mentioned || issue.problem.find("do not balance") != std::string::npos;
  EXPECT_TRUE(mentioned) << report.Summary();
}

// A stop given to MakePlan ends the search as its budget would: cancelled from another thread (the Python module's
// Ctrl-C), a search with a minute's budget returns within a fraction of a second, with no plan.
TEST(MakePlan, AStopCancelledFromAnotherThreadEndsTheSearch) {
  TaskSpec task = LoadTaskFile(std::string(DEXPLAN_CONFIGS_DIR) + "/pushing.yaml");
  task.search.time_budget_s = 60;
  task.search.threads = 1;
  task.goal.position.z() += 40;  // out of reach: the search would run its whole budget
  const TaskPlugins plugins = CreateTaskPlugins(task);
  const PlanningSetup setup = PlanningSetup::Build(task, plugins);
  const Deadline stop = Deadline::Never();
  std::thread canceller([&stop] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stop.Cancel();
  });
  const auto started = std::chrono::steady_clock::now();
  const Plan plan = setup.MakePlan(task, {}, &stop);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  canceller.join();
  EXPECT_FALSE(plan.found);
  EXPECT_GE(seconds, 0.25) << "the search ended before the cancel: this test did not test it";
  EXPECT_LT(seconds, 10.0) << "the cancel did not reach the search";
}

// What `dexplan verify` and the Python module's verify say when a task is not the one a plan was made for.
TEST_F(PlanAndVerify, PluginMismatchesNameEachPluginThatDiffers) {
  EXPECT_TRUE(PluginMismatches(*plan_, *plugins_).empty());
  Plan other = *plan_;
  for (PluginRecord& r : other.plugins) {
    if (r.kind == "mechanics") r.id = "force_closure";
  }
  const std::vector<std::string> lines = PluginMismatches(other, *plugins_);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "the plan was made with mechanics 'force_closure', the task now names '" +
                          plugins_->mechanics->plugin_id() + "'");
}

TEST_F(PlanAndVerify, PlanForTaskChecksAgainstTheTasksStartAndGoal) {
  bool differs = true;
  Plan same = PlanForTask(*plan_, *task_, &differs);
  EXPECT_FALSE(differs);
  EXPECT_TRUE(setup_->Verify(same).ok);
  TaskSpec moved = *task_;
  moved.goal.position.x() += 1.0;
  const Plan checked = PlanForTask(*plan_, moved, &differs);
  EXPECT_TRUE(differs);
  EXPECT_EQ(checked.goal.position, moved.goal.position);
  const VerifyReport report = setup_->Verify(checked);
  EXPECT_FALSE(report.ok) << "a plan that ends 1 from the goal it is checked against verified";
}

// rrt.feasibility chain_contacts: the RRT records the contacts each step of an edge was checked with, prefers
// keeping them or a valid relocation from them, and the object trajectory handed to Level 2 gets a timestep
// wherever they change, each step carrying its own contacts.
bool SamePose(const Pose& a, const Pose& b) {
  return a.position == b.position && a.orientation.coeffs() == b.orientation.coeffs();
}

TEST(ChainContacts, EdgesRecordTheirContactsAndTimestepsSplitWhereTheyChange) {
  TaskSpec task = LoadTaskFile(std::string(DEXPLAN_CONFIGS_DIR) + "/inhand_protocol_4_fingers.yaml");
  ASSERT_EQ(task.search.rrt.feasibility, ContactFeasibility::kChainContacts);
  const TaskPlugins plugins = CreateTaskPlugins(task);
  const PlanningSetup setup = PlanningSetup::Build(task, plugins);
  ContactRrt rrt(setup.checker(), task.start, task.goal, task.search.rrt);
  Rng rng(3);
  for (int round = 0; round < 6; ++round) rrt.Explore(0, 0, rng, Deadline::After(5));
  ASSERT_GT(rrt.size(), 5);
  int changes = 0, kept_or_relocated = 0;
  for (int n = 1; n < rrt.size(); ++n) {
    const RrtNode& node = rrt.node(n);
    ASSERT_EQ(node.edge_placements.size() + 1, node.edge_path.size()) << "node " << n;
    // A child starts with its parent's contacts where they hold.
    const Placement& parent = rrt.node(node.parent).placement;
    if (!setup.checker().IsEmpty(parent) && node.edge_placements.front() == parent) ++kept_or_relocated;
    for (std::size_t j = 1; j < node.edge_placements.size(); ++j) {
      if (node.edge_placements[j] == node.edge_placements[j - 1]) continue;
      ++changes;
      const bool relocation = setup.checker().RelocationFeasible(node.edge_path[j], node.edge_contacts[j],
                                                                  node.edge_placements[j - 1], node.edge_placements[j]);
      kept_or_relocated += relocation ? 1 : 0;
    }
    // The trajectory of this node's branch: every step carries the contacts its first pose was checked with, and
    // a change of contacts inside an edge starts a new timestep.
    std::vector<int> branch;
    for (int k = n; k >= 0; k = rrt.node(k).parent) branch.insert(branch.begin(), k);
    const auto trajectory = MakeTrajectory(rrt, branch, 0.0, /*at_contact_changes=*/true);
    ASSERT_EQ(trajectory->step_placements.size(), trajectory->step_paths.size());
    for (std::size_t t = 0; t < trajectory->step_paths.size(); ++t) {
      const Pose& first = trajectory->step_paths[t].front();
      const RrtNode& owner = rrt.node(branch[static_cast<std::size_t>(trajectory->level1_state[t] + 1)]);
      bool found = false;
      for (std::size_t j = 0; j + 1 < owner.edge_path.size() && !found; ++j) {
        if (!SamePose(owner.edge_path[j], first)) continue;
        EXPECT_EQ(trajectory->step_placements[t], owner.edge_placements[j]) << "node " << n << ", step " << t;
        found = true;
      }
      EXPECT_TRUE(found) << "node " << n << ", step " << t;
      for (std::size_t j = 0; j + 1 < trajectory->step_paths[t].size(); ++j) {
        for (std::size_t k = 0; k + 1 < owner.edge_path.size(); ++k) {
          if (SamePose(owner.edge_path[k], trajectory->step_paths[t][j])) {
            EXPECT_EQ(owner.edge_placements[k], trajectory->step_placements[t]) << "a change inside step " << t;
          }
        }
      }
    }
  }
  EXPECT_GT(kept_or_relocated, 0);
  EXPECT_GT(changes, 0) << "no edge changed its contacts: the splitting above went untested";
}

}  // namespace
}  // namespace dexplan
