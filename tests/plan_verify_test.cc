// Plans through the framework's API: a plan of a shipped task verifies, survives plan.json unchanged, gives the
// original's output.csv layout, and the verifier finds each kind of damage done to it.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "config/task_file.h"
#include "plan/plan_io.h"
#include "plan/session.h"
#include "plugin_host/task_plugins.h"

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

}  // namespace
}  // namespace dexplan
