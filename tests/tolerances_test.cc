// Every length tolerance of the search and the verifier comes from the task: its contact threshold is its length
// resolution. A task plans and its plans verify whatever the threshold (the verifier once used a fixed 0.03 for
// the gap of a recorded environment contact, and refused every plan of a task with a threshold of 0.05), and the
// same task with every length scaled by 100 plans and verifies too.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "dexplan/config/task_file.h"
#include "dexplan/config/task_source.h"
#include "dexplan/config/yaml_config.h"
#include "dexplan/session/session.h"
#include "dexplan/session/task_plugins.h"

namespace dexplan {
namespace {

namespace fs = std::filesystem;

const std::string kPickCard = std::string(DEXPLAN_CONFIGS_DIR) + "/pick_card.yaml";

// configs/pick_card.yaml with every length multiplied by 100 (sizes, positions, the finger radius, the grasp
// length, the RRT's translation step and bounds, the contact threshold) and the pose metric's translation weight
// divided by 100, so that the metric, the goal threshold and the rotation steps stay what they are.
const char* kPickCardTimes100 = R"(
object: {box: {size: [200, 200, 50]}, surface_points: 100}
environment: [{box: {size: [400, 400, 20], at: [0, 0, -10]}}]
physics: {friction: {robot: 0.7, environment: 0.2}, weight: [0, 0, -0.1, 0, 0, 0], contact_threshold: 2}
robot: {plugin: free_spheres, config: {fingers: 2, radius: 15, contact: patch}}
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity, config: {grasp_characteristic_length: 25}}
start: [0, 0, 25, 0, 0, 0, 1]
goal: [250, 0, 150, 0, -0.7071068, 0, 0.7071068]
search:
  time_budget_s: 60
  rrt: {goal_threshold: 0.35, extend_translation: 75, extend_rotation_deg: 35, translation_weight: 0.01,
        rotation_weight: 0.4, bounds: {lower: [-100, -100, 0], upper: [500, 100, 200]}}
  mcts: {level1_first_iterations: 5, level1_iterations: 3}
)";

// Plans `task` with `seed` (ending by its iteration limits, not the clock) and verifies the plan.
void PlansAndVerifies(TaskSpec task, std::uint64_t seed, const std::string& what) {
  task.search.seed = seed;
  task.search.time_budget_s = 60;
  const TaskPlugins plugins = CreateTaskPlugins(task);
  const PlanningSetup setup = PlanningSetup::Build(task, plugins);
  const Plan plan = setup.MakePlan(task);
  ASSERT_TRUE(plan.found) << what << ", seed " << seed;
  const VerifyReport report = setup.Verify(plan);
  EXPECT_TRUE(report.ok) << what << ", seed " << seed << ": " << report.Summary(5);
}

Config WithThreshold(double threshold) {
  Config set = Config::Map();
  Config physics = Config::Map();
  physics.Set("contact_threshold", Config::Double(threshold));
  set.Set("physics", physics);
  return set;
}

class ContactThreshold : public testing::TestWithParam<double> {};

TEST_P(ContactThreshold, PlansAndVerifies) {
  const double threshold = GetParam();
  const TaskSpec task = LoadTaskSource(kPickCard, WithThreshold(threshold));
  ASSERT_DOUBLE_EQ(task.world.physics.contact_threshold, threshold);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    PlansAndVerifies(task, seed, "pick_card with contact threshold " + std::to_string(threshold));
  }
}

INSTANTIATE_TEST_SUITE_P(FromFiveThousandthsToATenth, ContactThreshold, testing::Values(0.005, 0.01, 0.02, 0.05, 0.1),
                         [](const testing::TestParamInfo<double>& p) {
                           std::string name = "threshold_" + NumberText(p.param);
                           std::replace(name.begin(), name.end(), '.', '_');
                           return name;
                         });

// The tolerances follow the threshold: the defaults at 0.02, scaled with it.
TEST(ContactThreshold, EveryLengthToleranceIsAMultipleOfIt) {
  const TaskSpec task = LoadTaskSource(kPickCard, WithThreshold(0.08));
  const MotionOptions defaults;
  const MotionOptions& motion = task.search.rrt.motion;
  EXPECT_DOUBLE_EQ(motion.penetration_limit, 4 * defaults.penetration_limit);
  EXPECT_DOUBLE_EQ(motion.projection_tolerance, 4 * defaults.projection_tolerance);
  EXPECT_DOUBLE_EQ(motion.track_distance, 4 * defaults.track_distance);
  EXPECT_DOUBLE_EQ(motion.step, defaults.step);  // in the pose metric, not a length
  const TaskPlugins plugins = CreateTaskPlugins(task);
  const PlanningSetup setup = PlanningSetup::Build(task, plugins);
  EXPECT_DOUBLE_EQ(setup.world().contact_options().threshold, 0.08);
  EXPECT_DOUBLE_EQ(setup.world().contact_options().merge_distance, 4 * ContactDetectionOptions().merge_distance);
  EXPECT_DOUBLE_EQ(setup.world().contact_options().covered_probe, 4 * ContactDetectionOptions().covered_probe);
  const VerifyOptions& verify = setup.verify_options();
  EXPECT_DOUBLE_EQ(verify.contact_gap_limit, 4 * VerifyOptions().contact_gap_limit);
  EXPECT_DOUBLE_EQ(verify.penetration_limit, motion.penetration_limit);
  EXPECT_DOUBLE_EQ(verify.max_step, 2.5 * motion.step);
  // At the default threshold, the defaults.
  const TaskSpec plain = LoadTaskSource(kPickCard);
  EXPECT_EQ(plain.search.rrt.motion.penetration_limit, defaults.penetration_limit);
  EXPECT_EQ(plain.search.rrt.motion.track_distance, defaults.track_distance);
}

TEST(ContactThreshold, MustBePositive) {
  try {
    LoadTaskSource(kPickCard, WithThreshold(0.0));
    FAIL() << "a zero contact threshold was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'physics.contact_threshold' must be > 0"), std::string::npos) << e.what();
  }
}

TEST(ScaledTask, TheSameTaskTimes100PlansAndVerifies) {
  const fs::path dir = fs::temp_directory_path() / ("dexplan_scaled_task_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string file = (dir / "pick_card_x100.yaml").string();
  std::ofstream(file) << kPickCardTimes100;
  const TaskSpec task = LoadTaskFile(file);
  EXPECT_DOUBLE_EQ(task.search.rrt.motion.penetration_limit, 100 * MotionOptions().penetration_limit);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) PlansAndVerifies(task, seed, "pick_card x 100");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dexplan
