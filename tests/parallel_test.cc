// The parallel search through the framework's API, on shipped task files that between them use every shipped
// robot, mechanics and task plugin: each worker gets plugin instances of its own, and the same seed and number of
// threads give the same plan, which verifies. Under ThreadSanitizer (the tsan preset) these runs are where a data
// race between workers, in the framework or in a plugin, would show.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dexplan/config/task_file.h"
#include "dexplan/plan/plan_json.h"
#include "dexplan/session/session.h"
#include "dexplan/session/task_plugins.h"

namespace dexplan {
namespace {

struct Case {
  const char* file;
  int threads;
};

std::string Name(const testing::TestParamInfo<Case>& info) {
  std::string name = info.param.file;
  name = name.substr(0, name.find('.'));
  return name + "_" + std::to_string(info.param.threads) + "_threads";
}

/// plan.json without what differs between runs of the same plan (timings).
nlohmann::json Comparable(const Plan& plan) { return nlohmann::json::parse(PlanJsonText(plan, false)); }

class ParallelPlans : public testing::TestWithParam<Case> {};

TEST_P(ParallelPlans, TheSameSeedAndThreadsGiveTheSamePlanAndItVerifies) {
  TaskSpec task = LoadTaskFile(std::string(DEXPLAN_CONFIGS_DIR) + "/" + GetParam().file);
  task.search.threads = GetParam().threads;
  task.search.time_budget_s = 300;  // a safety net: the searches end by their iteration limits, far sooner
  const TaskPlugins plugins = CreateTaskPlugins(task);
  const PlanningSetup setup = PlanningSetup::Build(task, plugins);
  const Plan first = setup.MakePlan(task);
  ASSERT_TRUE(first.found);
  ASSERT_FALSE(first.stats.stopped_by_budget);
  EXPECT_EQ(first.stats.threads, GetParam().threads);
  EXPECT_LT(first.stats.worker, GetParam().threads);
  const VerifyReport report = setup.Verify(first);
  EXPECT_TRUE(report.ok) << report.Summary(5);
  const Plan second = setup.MakePlan(task);
  ASSERT_TRUE(second.found);
  EXPECT_EQ(Comparable(first), Comparable(second));
}

INSTANTIATE_TEST_SUITE_P(Tasks, ParallelPlans,
                         testing::Values(Case{"pick_card.yaml", 2}, Case{"pushing.yaml", 3},
                                         Case{"inhand_3_fingers.yaml", 2}, Case{"inhand_4_fingers.yaml", 2},
                                         Case{"ddhand_push_reorient.yaml", 2}, Case{"delta_planar_reorient.yaml", 2},
                                         Case{"four_finger_hand_cube.yaml", 2}),
                         Name);

}  // namespace
}  // namespace dexplan
