// End to end: every task file in configs/ planned by the `dexplan` binary with the shipped plugins, the plan
// written and checked again by `dexplan verify`; a task that cannot be solved ends within its budget; and a run is
// reproducible from its seed.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command_util.h"

namespace {

namespace fs = std::filesystem;
using namespace dexplan_test;

const std::string kConfigs = DEXPLAN_CONFIGS_DIR;

nlohmann::json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// One shipped task file, with a seed for which the search finds a plan. The budget is far above what the search
// needs (well under a second in a release build for most; the slide and pick about 3 s): the run
// ends by its own iteration limits, never by the clock, so the result depends on the seed only, on a loaded
// machine or in a sanitizer build as well.
struct ConfigCase {
  const char* name;  // configs/<name>.yaml
  int seed;
  double budget_s;
};

std::ostream& operator<<(std::ostream& os, const ConfigCase& c) { return os << c.name << " (seed " << c.seed << ")"; }

const ConfigCase kConfigCases[] = {
    {"pick_card", 1, 60},
    {"bookshelf", 1, 60},
    {"peg_out_hole", 3, 60},
    {"flip_against_wall_quasistatic", 1, 60},
    {"flip_against_wall_quasidynamic", 4, 60},
    {"pushing", 1, 60},
    {"push_along_wall", 2, 60},
    {"inhand_3_fingers", 3, 60},
    {"inhand_4_fingers", 1, 60},
    {"inhand_5_fingers", 2, 60},
    {"inhand_protocol_3_fingers", 1, 60},
    {"inhand_protocol_4_fingers", 1, 60},
    {"inhand_protocol_5_fingers", 1, 60},
    {"ddhand_flip_pinch", 1, 60},
    {"ddhand_occluded_grasp", 1, 60},
    {"ddhand_peg_in_hole_upward", 1, 60},
    {"ddhand_push_reorient", 1, 60},
    {"delta_planar_reorient", 1, 60},
    {"delta_pass_block", 1, 60},
    {"four_finger_hand_cube", 1, 60},
    {"three_finger_hand_pivot", 1, 60},
    {"three_finger_hand_slide_pick", 10, 900},
};

// The robots that plan their fingers' paths and export joints: every relocation step carries its path, and
// execution.csv has a row per step plus the waypoints.
bool HasExecution(const std::string& name) {
  for (const char* prefix : {"ddhand", "delta", "four_finger_hand", "three_finger_hand"}) {
    if (name.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

void ExpectExecution(const fs::path& out) {
  const nlohmann::json json = ReadJson(out / "plan.json");
  ASSERT_TRUE(json.contains("execution")) << "plan.json has no execution trajectory";
  const auto& rows = json.at("execution").at("rows");
  std::size_t travelling = 0;
  for (const auto& row : rows) travelling += row.at("travelling").get<bool>() ? 1 : 0;
  EXPECT_EQ(rows.size() - travelling, json.at("steps").size());
  for (const auto& step : json.at("steps")) {
    if (!step.at("relocation").get<bool>()) continue;
    ASSERT_TRUE(step.contains("relocation_path")) << step.dump();
    EXPECT_TRUE(step.at("relocation_path").at("found").get<bool>());
  }
  ASSERT_TRUE(fs::is_regular_file(out / "execution.csv"));
  std::ifstream csv(out / "execution.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("step,travelling,", 0), 0u) << header;
  std::size_t lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, rows.size());
}

class ShippedConfig : public testing::TestWithParam<ConfigCase> {};

TEST_P(ShippedConfig, PlansAndTheWrittenPlanVerifies) {
  const ConfigCase& c = GetParam();
  const fs::path config = fs::path(kConfigs) / (std::string(c.name) + ".yaml");
  ASSERT_TRUE(fs::exists(config)) << config;
  TempDir dir("dexplan_e2e_");
  const fs::path out = dir.path() / "plan";

  std::ostringstream args;
  args << "plan " << Quote(config) << " --seed " << c.seed << " --time-budget " << c.budget_s << " -q --out "
       << Quote(out);
  const CommandResult plan = Dexplan(args.str());
  ASSERT_EQ(plan.status, 0) << plan.output;
  EXPECT_NE(plan.output.find("plan found"), std::string::npos) << plan.output;
  ASSERT_TRUE(fs::is_regular_file(out / "plan.json")) << plan.output;
  ASSERT_TRUE(fs::is_regular_file(out / "output.csv")) << plan.output;
  EXPECT_GT(fs::file_size(out / "output.csv"), 0u);

  const nlohmann::json json = ReadJson(out / "plan.json");
  EXPECT_EQ(json.at("found"), true);
  EXPECT_EQ(json.at("seed"), c.seed);
  EXPECT_FALSE(json.at("steps").empty());

  if (HasExecution(c.name)) {
    ExpectExecution(out);
  } else {
    EXPECT_FALSE(fs::exists(out / "execution.csv"));
  }

  const CommandResult verify = Dexplan("verify " + Quote(out / "plan.json"));
  EXPECT_EQ(verify.status, 0) << verify.output;
  EXPECT_NE(verify.output.find("ok:"), std::string::npos) << verify.output;
}

INSTANTIATE_TEST_SUITE_P(Configs, ShippedConfig, testing::ValuesIn(kConfigCases),
                         [](const testing::TestParamInfo<ConfigCase>& p) { return std::string(p.param.name); });

TEST(ShippedConfigs, EveryTaskFileIsPlannedAbove) {
  std::size_t yaml_files = 0;
  for (const auto& entry : fs::directory_iterator(kConfigs)) {
    if (entry.path().extension() != ".yaml") continue;
    ++yaml_files;
    const std::string name = entry.path().stem().string();
    bool listed = false;
    for (const ConfigCase& c : kConfigCases) listed = listed || name == c.name;
    EXPECT_TRUE(listed) << entry.path() << " has no end-to-end test: add it to kConfigCases";
  }
  EXPECT_EQ(yaml_files, std::size(kConfigCases));
}

// The hard suite's task files (configs/hard, configs/suites/hard.yaml) are benchmarks, planned by `dexplan bench`,
// not here; each is a valid task: its file, plugins, start and goal pass everything a plan checks before it
// searches (`--dry-run`), and the suite runs every one of them.
TEST(HardTasks, EveryOneIsValidAndInTheSuite) {
  std::size_t files = 0;
  std::ifstream suite_file(fs::path(kConfigs) / "suites" / "hard.yaml");
  std::stringstream suite_text;
  suite_text << suite_file.rdbuf();
  const std::string suite = suite_text.str();
  for (const auto& entry : fs::directory_iterator(fs::path(kConfigs) / "hard")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const CommandResult r = Dexplan("plan " + Quote(entry.path()) + " --dry-run");
    EXPECT_EQ(r.status, 0) << entry.path() << ":\n" << r.output;
    EXPECT_NE(suite.find("../hard/" + entry.path().filename().string()), std::string::npos)
        << entry.path() << " is not in configs/suites/hard.yaml";
  }
  EXPECT_GE(files, 10u);
}

// A one-finger task: a unit box on a table with more environment bodies (YAML list entries, one per line) and a goal.
std::string TableTask(const std::string& bodies, const std::string& goal) {
  return "object: {box: {size: [1, 1, 1]}, surface_points: 60}\n"
         "environment:\n"
         "  - box: {size: [8, 8, 1], at: [0, 0, -0.5]}\n" +
         bodies +
         "robot: {plugin: free_spheres, config: {fingers: 1, radius: 0.1}}\n"
         "mechanics: {plugin: quasistatic}\n"
         "task: {plugin: extrinsic_dexterity}\n"
         "start: [0, 0, 0.5, 0, 0, 0, 1]\n"
         "goal: " + goal + "\n"
         "search: {seed: 1, time_budget_s: 1, rrt: {rotation_axis: [0, 0, 1]}}\n";
}

// Level 3: one line in a task file gives a timed plan that verifies, with execution.csv led by its times.
TEST(Level3, OneLineGivesATimedPlanThatVerifies) {
  TempDir dir("dexplan_e2e_");
  const fs::path task = dir.path() / "delta_timed.yaml";
  {
    std::ifstream in(fs::path(kConfigs) / "delta_planar_reorient.yaml");
    std::ofstream out(task);
    out << in.rdbuf() << "\noptimizer: {plugin: ceres_trajectory}\n";
  }
  const fs::path out = dir.path() / "plan";
  const CommandResult plan = Dexplan("plan " + Quote(task) + " --seed 1 -q --out " + Quote(out));
  ASSERT_EQ(plan.status, 0) << plan.output;
  EXPECT_NE(plan.output.find("ceres_trajectory: smoothed"), std::string::npos) << plan.output;
  const nlohmann::json json = ReadJson(out / "plan.json");
  ASSERT_TRUE(json.contains("level3")) << json.dump();
  EXPECT_TRUE(json.at("level3").at("kept").get<bool>()) << json.at("optimizer");
  EXPECT_LT(json.at("level3").at("after").at("execution_s").get<double>(),
            json.at("level3").at("before").at("execution_s").get<double>());
  double previous = -1.0;
  for (const auto& step : json.at("steps")) {
    ASSERT_TRUE(step.contains("time_s")) << step.dump();
    const double t = step.at("time_s").get<double>();
    EXPECT_GE(t, previous);
    previous = t;
  }
  std::ifstream csv(out / "execution.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t,step,travelling,", 0), 0u) << header;
  double last = -1.0;
  while (std::getline(csv, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_GE(t, last) << line;
    last = t;
  }
  EXPECT_DOUBLE_EQ(last, previous);
  const CommandResult verify = Dexplan("verify " + Quote(out / "plan.json"));
  EXPECT_EQ(verify.status, 0) << verify.output;
}

TEST(UnreachableGoal, EndsWithoutAPlanWithinTheBudget) {
  TempDir dir("dexplan_e2e_");
  // The goal pose is in a closed cage (four walls and a lid, clear of the object), so no motion can reach it.
  const fs::path task = dir.path() / "goal_in_cage.yaml";
  std::ofstream(task) << TableTask("  - box: {size: [0.5, 3, 2.5], at: [1.75, 0, 1.25]}\n"
                                   "  - box: {size: [0.5, 3, 2.5], at: [4.25, 0, 1.25]}\n"
                                   "  - box: {size: [3, 0.5, 2.5], at: [3, -1.25, 1.25]}\n"
                                   "  - box: {size: [3, 0.5, 2.5], at: [3, 1.25, 1.25]}\n"
                                   "  - box: {size: [3, 3, 0.5], at: [3, 0, 2.75]}\n",
                                   "[3, 0, 0.5, 0, 0, 0, 1]");
  const double budget_s = 1.0;
  const CommandResult r = Dexplan("plan " + Quote(task) + " -q --out " + Quote(dir.path() / "plan"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("no plan found"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "plan" / "plan.json"));
  // A loose bound (start-up, loading plugins, a slow machine), not a speed test.
  EXPECT_LT(r.seconds, budget_s + 5.0) << r.output;
  // Why: no RRT path got into the cage, said on the command line and in no-plan.json where the plan would be.
  EXPECT_NE(r.output.find("cause        the RRT never reached the goal region: the closest object pose was "),
            std::string::npos)
      << r.output;
  const fs::path no_plan = dir.path() / "plan" / "no-plan.json";
  ASSERT_TRUE(fs::exists(no_plan)) << r.output;
  std::ifstream in(no_plan);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["format"], "dexplan-no-plan");
  EXPECT_EQ(j["rrt"]["paths_to_goal"], 0);
  EXPECT_EQ(j["level2"]["searches"], 0);
  EXPECT_GT(j["closest"]["distance_to_goal"].get<double>(), j["goal_threshold"].get<double>());
  EXPECT_GT(j["rrt"]["contact_checks"]["checked"].get<long>(), 0);
  EXPECT_EQ(j["cause"].get<std::string>().rfind("the RRT never reached the goal region", 0), 0u) << j["cause"];

  // --explain prints the counts as the search goes, every second. (One thread: a search reports between its
  // Level-1 iterations, and under ASan two workers sharing the cores may each finish only one in 2 s.)
  const CommandResult explained = Dexplan("plan " + Quote(task) + " --explain --threads 1 --time-budget 2 --out " +
                                          Quote(dir.path() / "plan"));
  EXPECT_EQ(explained.status, 1) << explained.output;
  EXPECT_NE(explained.output.find(" s: "), std::string::npos) << explained.output;
  EXPECT_NE(explained.output.find(" RRT nodes, 0 at the goal, closest "), std::string::npos) << explained.output;
  EXPECT_NE(explained.output.find("      RRT contacts "), std::string::npos) << explained.output;
  EXPECT_NE(explained.output.find("      level-2 candidates 0 checked, none refused"), std::string::npos)
      << explained.output;

  // A plan written into the folder later replaces the explanation.
  const fs::path open = dir.path() / "goal_in_the_open.yaml";
  std::ofstream(open) << TableTask("", "[1, 0, 0.5, 0, 0, 0, 1]");
  const CommandResult planned = Dexplan("plan " + Quote(open) + " -q --out " + Quote(dir.path() / "plan"));
  ASSERT_EQ(planned.status, 0) << planned.output;
  EXPECT_TRUE(fs::exists(dir.path() / "plan" / "plan.json"));
  EXPECT_FALSE(fs::exists(no_plan));
}

TEST(UnreachableGoal, AGoalInsideTheEnvironmentIsAnInputError) {
  TempDir dir("dexplan_e2e_");
  // The goal pose is inside an environment block: an input error at the goal's line, before any search.
  const fs::path task = dir.path() / "goal_in_block.yaml";
  std::ofstream(task) << TableTask("  - box: {size: [1.5, 1.5, 1.5], at: [2, 0, 0.75]}\n", "[2, 0, 0.5, 0, 0, 0, 1]");
  for (const std::string& how : {std::string("plan --dry-run "), std::string("plan -q ")}) {
    const CommandResult r = Dexplan(how + Quote(task) + " --out " + Quote(dir.path() / "plan"));
    EXPECT_EQ(r.status, 2) << how << r.output;
    EXPECT_NE(r.output.find("goal_in_block.yaml:9:7: 'goal': at the goal pose the object penetrates the environment"),
              std::string::npos)
        << how << r.output;
  }
}

TEST(Determinism, TheSameSeedGivesTheSamePlan) {
  TempDir dir("dexplan_e2e_");
  const fs::path config = fs::path(kConfigs) / "pushing.yaml";
  nlohmann::json plans[2];
  for (int run = 0; run < 2; ++run) {
    const fs::path out = dir.path() / ("run" + std::to_string(run));
    // A budget far above what the search needs: it ends by its iteration limits, never by the clock.
    const CommandResult r = Dexplan("plan " + Quote(config) + " --seed 2 --time-budget 30 -q --out " + Quote(out));
    ASSERT_EQ(r.status, 0) << r.output;
    plans[run] = ReadJson(out / "plan.json");
    ASSERT_TRUE(plans[run].contains("timings"));
    ASSERT_EQ(plans[run]["timings"].at("stopped_by_budget"), false)
        << "run " << run << " was cut by the time budget, so it need not be reproducible";
    plans[run].erase("timings");
  }
  EXPECT_EQ(plans[0], plans[1]) << "the plans differ: " << nlohmann::json::diff(plans[0], plans[1]).dump(1);
}

// A plan that only puts its finger down reports no finger relocation (putting fingers down from rest is no
// regrasp), and `dexplan view --open` with no display says that nothing opened.
TEST(PlanSummary, PuttingAFingerDownIsNoRelocationAndViewSaysWhenNothingOpened) {
  TempDir dir("dexplan_e2e_");
  const fs::path out = dir.path() / "plan";
  const CommandResult r = Dexplan("plan " + Quote(fs::path(kConfigs) / "pushing.yaml") + " --seed 1 -q --out " +
                                  Quote(out));
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json json = ReadJson(out / "plan.json");
  int relocation_steps = 0;
  for (const auto& step : json.at("steps")) relocation_steps += step.at("relocation").get<bool>() ? 1 : 0;
  EXPECT_GE(relocation_steps, 1) << "the finger is put down at a relocation step";
  EXPECT_EQ(json.at("summary").at("relocations"), 0);
  EXPECT_NE(r.output.find(" 0 finger relocations,"), std::string::npos) << r.output;

  const CommandResult view =
      RunShell("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(DEXPLAN_EXE) + " view " + Quote(out / "plan.json") +
               " --open --out " + Quote(dir.path() / "page.html"));
#if DEXPLAN_HAVE_VIEWER
  EXPECT_EQ(view.status, 0) << view.output;
  EXPECT_NE(view.output.find("not opened   there is no display"), std::string::npos) << view.output;
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "page.html"));
#else
  EXPECT_EQ(view.status, 2) << view.output;
  EXPECT_NE(view.output.find("built without the viewer"), std::string::npos) << view.output;
#endif
}

// The original planner's task folders under ../shared (skipped when it is absent): every folder with a free-sphere
// robot is read as it is, and a few plan and verify; the others say which robot is not supported.
const fs::path kHidexTasks = fs::path(DEXPLAN_SHARED_DIR) / "hidex-tasks";

#define DEXPLAN_REQUIRE_HIDEX_TASKS()                                                                          \
  if (!fs::is_directory(kHidexTasks))                                                                          \
  GTEST_SKIP() << "the shared folder " << kHidexTasks << " does not exist; this test reads the original planner's " \
                  "task folders from there"

TEST(OriginalTaskFolders, EveryFreeSphereFolderIsRead) {
  DEXPLAN_REQUIRE_HIDEX_TASKS();
  for (const char* name : {"pushing", "pick_card", "bookshelf", "peg_out_hole", "wall", "reorient",
                           "reorient_quasidynamic", "inhand"}) {
    const CommandResult r = Dexplan("plan --dry-run " + Quote(kHidexTasks / name));
    EXPECT_EQ(r.status, 0) << name << ":\n" << r.output;
    EXPECT_NE(r.output.find("robot        free_spheres"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("The task and its plugins are valid."), std::string::npos) << r.output;
  }
}

TEST(OriginalTaskFolders, EveryRobotFolderMapsOntoItsPlugin) {
  DEXPLAN_REQUIRE_HIDEX_TASKS();
  const std::pair<const char*, const char*> folders[] = {
      {"ddhand_tasks/ddhand_flip_pinch", "ddhand"},          {"ddhand_tasks/ddhand_occluded_grasp", "ddhand"},
      {"ddhand_tasks/ddhand_peg_in_hole_upward", "ddhand"},  {"ddhand_tasks/ddhand_push_reorient", "ddhand"},
      {"delta_array_tasks/planar_reorient", "delta_array"},
  };
  for (const auto& [name, robot] : folders) {
    const CommandResult r = Dexplan("plan --dry-run " + Quote(kHidexTasks / name));
    EXPECT_EQ(r.status, 0) << name << ":\n" << r.output;
    EXPECT_NE(r.output.find(std::string("robot        ") + robot), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("The task and its plugins are valid."), std::string::npos) << r.output;
  }
}

class OriginalTaskFolder : public testing::TestWithParam<ConfigCase> {};

TEST_P(OriginalTaskFolder, PlansAndThePlanVerifies) {
  DEXPLAN_REQUIRE_HIDEX_TASKS();
  const ConfigCase& c = GetParam();
  TempDir dir("dexplan_e2e_");
  const fs::path out = dir.path() / "plan";
  const CommandResult r = Dexplan("plan " + Quote(kHidexTasks / c.name) + " --seed " + std::to_string(c.seed) +
                                  " --time-budget " + std::to_string(c.budget_s) + " -q --out " + Quote(out));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "output.csv"));
  if (std::string(c.name).find('/') != std::string::npos) ExpectExecution(out);  // the DDHand and delta folders
  const CommandResult v = Dexplan("verify " + Quote(out / "plan.json"));
  EXPECT_EQ(v.status, 0) << v.output;
  EXPECT_NE(v.output.find(": ok:"), std::string::npos) << v.output;
}

const ConfigCase kOriginalCases[] = {
    {"pushing", 1, 60}, {"pick_card", 1, 60}, {"bookshelf", 1, 60}, {"inhand", 1, 60}, {"reorient", 1, 60},
    {"ddhand_tasks/ddhand_push_reorient", 1, 60}, {"delta_array_tasks/planar_reorient", 1, 60},
};
INSTANTIATE_TEST_SUITE_P(Folders, OriginalTaskFolder, testing::ValuesIn(kOriginalCases),
                         [](const testing::TestParamInfo<ConfigCase>& p) {
                           std::string name = p.param.name;
                           std::replace(name.begin(), name.end(), '/', '_');
                           return name;
                         });

}  // namespace
