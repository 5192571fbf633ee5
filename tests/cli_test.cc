// The `dexplan` command line, run as a user runs it: exit status and what it prints.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "command_util.h"

namespace {

namespace fs = std::filesystem;
using namespace dexplan_test;

const std::string kGood = DEXPLAN_GOOD_PLUGIN_DIR;
const std::string kBad = DEXPLAN_BAD_PLUGIN_DIR;

// A folder with a task file naming the template plugins, built in the test tree.
class PlanCommand : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dexplan_cli_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  std::string Task(const std::string& physics = "{friction: {robot: 0.9, environment: 0.1}}",
                   const std::string& robot_config = "{fingers: 3}") {
    return "plugin_paths: [" + kGood + "]\n"
           "object: {box: {size: [1, 4, 4]}, surface_points: 80}\n"
           "environment: [{box: {size: [10, 10, 1], at: [0, 0, -0.5]}}]\n"
           "physics: " + physics + "\n"
           "robot: {plugin: template_robot, config: " + robot_config + "}\n"
           "mechanics: {plugin: template_mechanics}\n"
           "task: {plugin: template_task}\n"
           "optimizer: {plugin: template_optimizer}\n"
           "start: [0, 0, 2, 0, 0, 0, 1]\n"
           "goal: [0, -4, 4, 0, 0, 0, 1]\n"
           "search: {seed: 1, time_budget_s: 5}\n";
  }

  fs::path dir_;
};

TEST(PluginsCommand, ListsEveryPluginWithItsKind) {
  const CommandResult r = Dexplan("plugins --path " + kGood);
  EXPECT_EQ(r.status, 0) << r.output;
  // The columns' widths follow the longest id, so match kind, id and version with the spacing collapsed.
  std::string collapsed;
  for (char c : r.output) {
    if (c != ' ' || collapsed.empty() || collapsed.back() != ' ') collapsed += c;
  }
  for (const char* line : {"\nrobot template_robot 0.1.0 ", "\nmechanics template_mechanics 0.1.0 ",
                           "\ntask template_task 0.1.0 ", "\noptimizer template_optimizer 0.1.0 ",
                           "\nrobot free_spheres 1.0.0 ", "\nmechanics quasistatic "}) {
    EXPECT_NE(collapsed.find(line), std::string::npos) << "missing '" << line << "' in\n" << r.output;
  }
}

TEST(PluginsCommand, VerboseDocumentsParameters) {
  const CommandResult r = Dexplan("plugins --verbose --path " + kGood);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("fingertip_radius  double [m] in [1e-06, 10], default 0.05"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("radius of each spherical fingertip"), std::string::npos);
}

TEST(PluginsCommand, ReportsDuplicatesAndBrokenLibraries) {
  CommandResult r = Dexplan("plugins --path " + kBad + "/twins");
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.output.find("dexplan: duplicate plugin: id 'twin' is offered by 2 libraries"), std::string::npos) << r.output;
  r = Dexplan("plugins --path " + kBad + "/no_entry_point");
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.output.find("it has no entry point 'dexplan_plugin_library'"), std::string::npos) << r.output;
}

TEST_F(PlanCommand, AValidTaskLoadsItsPluginsAndReports) {
  const std::string task = Write("task.yaml", Task());
  const CommandResult r = Dexplan("plan --dry-run " + task);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("robot        template_robot  {fingers: 3, fingertip_radius: 0.05"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("The task and its plugins are valid."), std::string::npos);
}

TEST_F(PlanCommand, AMisspelledKeySuggestsTheRightOne) {
  const std::string task = Write("task.yaml", Task("{frction: {robot: 0.9}}"));
  const CommandResult r = Dexplan("plan " + task);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "dexplan: config error: " + task +
                          ":4:11: unknown key 'frction' in physics; did you mean 'friction'? Valid keys: friction, "
                          "weight, contact_threshold\n");
}

TEST_F(PlanCommand, AWrongTypeAndAnOutOfRangeValueAreNamed) {
  CommandResult r = Dexplan("plan " + Write("a.yaml", Task("{friction: {robot: lots}}")));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("a.yaml:4:29: 'robot' in physics.friction must be a number, got string \"lots\""),
            std::string::npos)
      << r.output;
  r = Dexplan("plan " + Write("b.yaml", Task("{friction: {robot: -1}}")));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("b.yaml:4:29: 'robot' in physics.friction = -1 is out of range: it must be in [0, inf)"),
            std::string::npos)
      << r.output;
}

TEST_F(PlanCommand, APluginConfigIsCheckedAgainstThePluginsSchema) {
  const std::string task = Write("task.yaml", Task("{}", "{fingers: 3, radius: 0.1}"));
  const CommandResult r = Dexplan("plan " + task);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "dexplan: config error: " + task +
                          ":5:54: unknown key 'radius' in robot 'template_robot' config; did you mean "
                          "'fingertip_radius'? Valid keys: fingers, fingertip_radius, workspace_lower, "
                          "workspace_upper\n");
}

TEST_F(PlanCommand, MalformedYamlGivesItsPosition) {
  const std::string task = Write("task.yaml", "object: {box: {size: [1, 2, 3]}\nrobot: [\n");
  const CommandResult r = Dexplan("plan " + task);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output.rfind("dexplan: config error: " + task + ":", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("malformed YAML"), std::string::npos) << r.output;
}

TEST_F(PlanCommand, AnUnknownPluginIsAPluginError) {
  std::string text = Task();
  text.replace(text.find("template_mechanics"), 18, "quasi_static");
  const std::string task = Write("task.yaml", text);
  const CommandResult r = Dexplan("plan " + task);
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.output.find("dexplan: plugin not found: " + task + ":6:21: no mechanics plugin 'quasi_static' was found."),
            std::string::npos)
      << r.output;
}

TEST_F(PlanCommand, AnErrorInTheLastPluginMeansNothingRan) {
  std::string text = Task();
  text.replace(text.find("{plugin: template_optimizer}"), 28, "{plugin: template_optimizer, config: {max_speed: 0}}");
  const CommandResult r = Dexplan("plan " + Write("task.yaml", text));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("'max_speed' in optimizer 'template_optimizer' config = 0 is out of range"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("robot "), std::string::npos) << "a partial report was printed:\n" << r.output;
}

// A dry run checks everything planning would before its search: files the world reads, and the poses against
// the environment. Each problem is exit 2 at its file and line, in the dry run as in the plan.
TEST_F(PlanCommand, ADryRunChecksWhatPlanningWould) {
  std::string text = Task();
  text.replace(text.find("start: [0, 0, 2,"), 16, "start: [0, 0, 1.75,");
  const std::string inside = Write("inside.yaml", text);
  for (const std::string& how : {std::string("plan --dry-run "), std::string("plan --time-budget 1 ")}) {
    const CommandResult r = Dexplan(how + inside);
    EXPECT_EQ(r.status, 2) << how << r.output;
    EXPECT_NE(r.output.find(inside + ":9:8: 'start': at the start pose the object penetrates the environment by 0.25,"),
              std::string::npos)
        << how << r.output;
  }
  Write("points.csv", "0.5,0,0,-1,0,0\n-0.5,0,0,1,0,0\n1e6,0,0,-1,0,0\n");
  text = Task();
  text.replace(text.find("surface_points: 80}"), 19, "surface_points: 80, surface_points_file: points.csv}");
  const CommandResult r = Dexplan("plan --dry-run " + Write("csv.yaml", text));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find((dir_ / "points.csv").string() + ":3: the point (1e+06, 0, 0) is 1e+06 outside the object's surface"),
            std::string::npos)
      << r.output;
}

TEST_F(PlanCommand, HostileYamlIsAnInputErrorNotACrash) {
  std::string text = Task();
  text.replace(text.find("goal: [0, -4, 4, 0, 0, 0, 1]"), 28, "goal: &g [1, *g]");
  CommandResult r = Dexplan("plan --dry-run " + Write("alias.yaml", text));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(":10:14: the alias *g is used inside its own anchor"), std::string::npos) << r.output;
  r = Dexplan("plan --dry-run " + Write("two.yaml", Task() + "---\nobject: {}\n"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(":12:1: a second YAML document starts here"), std::string::npos) << r.output;
  std::string cr = Task();
  for (char& c : cr) c = c == '\n' ? '\r' : c;
  r = Dexplan("plan --dry-run " + Write("cr.yaml", cr));
  EXPECT_EQ(r.status, 0) << r.output;
}

TEST_F(PlanCommand, SeedsAndBudgetsAreReadStrictly) {
  const std::string task = Write("task.yaml", Task());
  auto error = [&](const std::string& options) {
    const CommandResult r = Dexplan("plan " + task + " " + options);
    EXPECT_EQ(r.status, 2) << options << "\n" << r.output;
    return r.output;
  };
  EXPECT_EQ(error("--seed -1"),
            "dexplan: input error: --seed '-1' is not a seed; give a whole number from 0 to 18446744073709551615\n");
  EXPECT_EQ(error("--seed 99999999999999999999"),
            "dexplan: input error: --seed 99999999999999999999 is too large for a seed; give a whole number from 0 to "
            "18446744073709551615\n");
  EXPECT_EQ(error("--seed ''").rfind("dexplan: input error: --seed is empty: give it a value, or leave --seed out for "
                                     "its default",
                                     0),
            0u);
  EXPECT_NE(error("--time-budget ''").find("--time-budget is empty"), std::string::npos);
  EXPECT_EQ(error("--time-budget nan"),
            "dexplan: input error: --time-budget 'nan' is not a number of seconds; give seconds in [0.001, 1e+06]\n");
  EXPECT_EQ(error("--time-budget 0"), "dexplan: input error: --time-budget 0 is out of range; give seconds in [0.001, "
                                      "1e+06]\n");
  EXPECT_NE(error("--out ''").find("--out is empty"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "task.plan"));
}

TEST_F(PlanCommand, AnOutputFolderThatCannotBeIsNamedBeforeTheSearch) {
  const std::string task = Write("task.yaml", Task());
  const std::string file = Write("a_file", "x");
  const std::string advice = "; give --out a folder you can write into (it is created if needed)\n";
  CommandResult r = Dexplan("plan " + task + " -q --out " + file);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("dexplan: input error: " + file + " is a file, not a folder" + advice), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("search "), std::string::npos) << "it searched first:\n" << r.output;
  r = Dexplan("plan " + task + " -q --out /dev/null/x");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("input error: /dev/null is not a folder, so /dev/null/x cannot be made in it" + advice),
            std::string::npos)
      << r.output;
  r = Dexplan("plan " + task + " -q --out /proc/dexplan_out");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("input error: /proc/dexplan_out is in a kernel file system"), std::string::npos) << r.output;
  r = Dexplan("plan " + task + " -q --out " + (dir_ / std::string(300, 'n')).string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("is 300 bytes long, more than the 255 a file name may have"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
}

TEST_F(PlanCommand, VerifyAndViewNameTheFieldAndLineOfABadPlan) {
  const std::string plan = Write("plan.json", "{\n \"format\": \"dexplan-plan\",\n \"format_version\": 1,\n"
                                              " \"task_file\": \"task.yaml\",\n \"seed\": 1,\n \"plugins\": [],\n"
                                              " \"found\": true,\n \"num_fingers\": -1,\n \"steps\": []\n}\n");
  const std::string expected = "dexplan: input error: " + plan + ":8:17: num_fingers = -1 is out of range: it must be "
                               "a whole number in [0, 1024]; plan the task again for a new plan.json, or correct this "
                               "field\n";
  CommandResult r = Dexplan("verify " + plan);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, expected);
  r = Dexplan("view " + plan);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.output == expected || r.output.find("built without the viewer") != std::string::npos) << r.output;

  const std::string broken = Write("broken.json", "{\"format\": \"dexplan-plan\",\n \"seed\": [1, 2,]}\n");
  r = Dexplan("verify " + broken);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output.rfind("dexplan: input error: " + broken + ":2:16: not valid JSON: syntax error", 0), 0u)
      << r.output;
  EXPECT_EQ(r.output.find("json.exception"), std::string::npos) << r.output;
}

TEST_F(PlanCommand, AFolderGivenToVerifyIsAnInputError) {
  const CommandResult r = Dexplan("verify " + dir_.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "dexplan: input error: " + dir_.string() + " is a folder, not a plan; give its plan.json\n");
  const CommandResult empty = Dexplan("verify ''");
  EXPECT_EQ(empty.status, 2);
  EXPECT_EQ(empty.output, "dexplan: input error: the plan argument of dexplan verify is empty: give the plan.json to "
                          "check\n");
}

// `dexplan new-plugin robot NAME --urdf HAND.urdf`: a hand's task file for the urdf_hand robot, no C++.
class NewPluginCommand : public PlanCommand {
 protected:
  CommandResult NewHand(const std::string& urdf, const std::string& name = "my_hand") {
    return Dexplan("new-plugin robot " + name + " --urdf " + Quote(urdf) + " --dest " + Quote(dir_));
  }
  static std::string Read(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
};

#ifdef DEXPLAN_URDF_HAND_TASKS
TEST_F(NewPluginCommand, AUrdfHandIsATaskFileThatPassesADryRun) {
  const std::string urdf = std::string(DEXPLAN_SOURCE_DIR) + "/configs/robots/four_finger_hand/four_finger_hand.urdf";
  const CommandResult r = NewHand(urdf);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("as fingertips: index_tip middle_tip ring_tip thumb_tip"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" plan " + (dir_ / "my_hand/my_hand.yaml").string() + " --dry-run"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("librobot_urdf_hand.so --config " + (dir_ / "my_hand/check.yaml").string()),
            std::string::npos)
      << r.output;
  const std::string task = Read(dir_ / "my_hand/my_hand.yaml");
  // The URDF's path relative to the new file, its four leaf links with the tip spheres' centres (the links'
  // origins in this hand) and radii, centimetres.
  const std::string relative =
      fs::weakly_canonical(urdf).lexically_relative(fs::weakly_canonical(dir_ / "my_hand")).string();
  EXPECT_NE(task.find("    urdf: " + relative + "   # relative to this file\n"), std::string::npos) << task;
  for (const char* tip : {"index_tip", "middle_tip", "ring_tip", "thumb_tip"}) {
    EXPECT_NE(task.find(std::string("- {link: ") + tip + ", point: [0, 0, 0], radius: 0.012, model: point}\n"),
              std::string::npos) << task;
  }
  EXPECT_NE(task.find("scale: 100 "), std::string::npos) << task;
  EXPECT_NE(task.find("task: {plugin: inhand}"), std::string::npos) << task;
  const CommandResult dry = Dexplan("plan --dry-run " + Quote(dir_ / "my_hand/my_hand.yaml"));
  EXPECT_EQ(dry.status, 0) << dry.output;
  EXPECT_NE(dry.output.find("robot        urdf_hand"), std::string::npos) << dry.output;
  EXPECT_NE(dry.output.find("The task and its plugins are valid."), std::string::npos) << dry.output;
  // check.yaml is the same robot config as a map of its own.
  const std::string check = Read(dir_ / "my_hand/check.yaml");
  EXPECT_NE(check.find("\nurdf: " + relative + "   # relative to this file\n"), std::string::npos) << check;
  EXPECT_NE(check.find("\n  - {link: thumb_tip, point: [0, 0, 0]"), std::string::npos) << check;
  EXPECT_EQ(check.find("plugin:"), std::string::npos) << check;
  // The folder is not overwritten.
  const CommandResult again = NewHand(urdf);
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.output.find("my_hand already exists"), std::string::npos) << again.output;
}
#endif

TEST_F(NewPluginCommand, ABadUrdfIsAnInputErrorNamingItsFileAndLine) {
  CommandResult r = NewHand((dir_ / "nowhere.urdf").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "dexplan: input error: cannot read the URDF file " + (dir_ / "nowhere.urdf").string() +
                          ": No such file or directory; give the path of the hand's .urdf file\n");
  // A folder, and a device that would never end.
  r = NewHand(dir_.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(dir_.string() + ": it is a folder; give the path"), std::string::npos) << r.output;
  r = NewHand("/dev/zero");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("/dev/zero: it is not a regular file"), std::string::npos) << r.output;
  std::string deep = "<robot name=\"r\">\n";
  for (int i = 0; i < 1000; ++i) deep += "<a>";
  // Each bad file, and what follows "<file>:" in its message.
  const struct {
    const char* name;
    const char* text;
    const char* message;
  } cases[] = {
      {"text.urdf", "robot: {links: 3}\n",
       "1: this is not XML: it starts with text, not with '<'; a URDF is an XML file"},
      {"unclosed.urdf", "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n",
       "4: this is not XML: </robot> closes <link> of line 3"},
      {"not_robot.urdf", "<model>\n</model>\n", "1: the root element is <model>, not <robot>: this is not a URDF"},
      {"no_leaf.urdf", "<robot name=\"r\">\n  <!-- <link name=\"x\"/> -->\n  <link name=\"palm\"/>\n</robot>\n",
       "1: the URDF has no leaf links (a link that a joint leads to and no joint leaves, such as a finger's tip), so "
       "no fingertips to name; it has 1 link and 0 joints"},
      {"dangling.urdf",
       "<robot name=\"r\">\n<link name=\"palm\"/>\n<joint name=\"j\" type=\"fixed\">\n  <parent link=\"palm\"/>"
       "<child link=\"tip\"/>\n</joint>\n</robot>\n",
       "3: <joint name=\"j\"> names the link 'tip', which is not in the file"},
      {"deep.urdf", deep.c_str(), "2: this is not a URDF: its elements nest deeper than 100 levels"},
  };
  for (const auto& c : cases) {
    const std::string file = Write(c.name, c.text);
    r = NewHand(file);
    EXPECT_EQ(r.status, 2) << c.name;
    EXPECT_EQ(r.output, "dexplan: input error: " + file + ":" + c.message + "\n");
  }
  EXPECT_FALSE(fs::exists(dir_ / "my_hand"));
  // --urdf makes a robot only.
  r = Dexplan("new-plugin mechanics my_model --urdf " + Quote(dir_ / "dangling.urdf") + " --dest " + Quote(dir_));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--urdf makes a hand, so a robot"), std::string::npos) << r.output;
}

TEST_F(NewPluginCommand, TheRobotTemplateMentionsTheUrdfWay) {
  const CommandResult r = Dexplan("new-plugin robot cpp_hand --dest " + Quote(dir_));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("A hand described by a URDF needs no C++: dexplan new-plugin robot NAME --urdf "
                          "path/to/hand.urdf writes a task"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "cpp_hand/cpp_hand.cc"));
  const CommandResult mechanics = Dexplan("new-plugin mechanics cpp_model --dest " + Quote(dir_));
  EXPECT_EQ(mechanics.status, 0) << mechanics.output;
  EXPECT_EQ(mechanics.output.find("--urdf"), std::string::npos) << mechanics.output;
}

TEST(PlanCommandInput, AMissingFileIsInvalidInput) {
  const CommandResult r = Dexplan("plan /nonexistent/task.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "dexplan: input error: task file /nonexistent/task.yaml does not exist\n");
}

}  // namespace
