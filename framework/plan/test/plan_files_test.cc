// The plan's files: plan.json read back with every field checked and each problem at its line and column, files
// and sets of files written whole or not at all, and output folders checked with messages that say what is wrong.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dexplan/plan/plan_io.h"
#include "dexplan/sdk/errors.h"

namespace dexplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A small plan with every kind of field: two fingers, an environment contact, a relocation with its path, joints
// and an execution trajectory.
Plan SmallPlan() {
  Plan plan;
  plan.dexplan_version = "0.1.0";
  plan.sdk_version = "2.0.0";
  plan.task_file = "/tasks/box.yaml";
  plan.seed = 7;
  plan.time_budget_s = 5;
  plan.plugins = {{"robot", "free_spheres", "1.0.0", Config::Map()}};
  plan.plugins[0].config.Set("fingers", Config::Int(2));
  plan.found = true;
  plan.num_fingers = 2;
  plan.start = Pose(Vector3(0, 0, 0.5), Eigen::Quaterniond::Identity());
  plan.goal = Pose(Vector3(1, 0, 0.5), Eigen::Quaterniond::Identity());
  plan.goal_threshold = 0.1;
  for (int i = 0; i < 3; ++i) {
    PlanStep step;
    step.object_pose = Pose(Vector3(0.5 * i, 0, 0.5), Eigen::Quaterniond::Identity());
    ContactPoint ground;
    ground.position = Vector3(0, 0, -0.5);
    ground.normal = Vector3(0, 0, 1);
    step.environment_contacts = {ground};
    step.environment_mode = ContactMode::AllSticking(1);
    step.robot_contacts = RobotContacts(2);
    ContactPoint finger;
    finger.position = Vector3(-0.5, 0, 0);
    finger.normal = Vector3(1, 0, 0);
    step.robot_contacts.fingers[0] = finger;
    step.relocation = i == 0;
    step.environment_forces = {Vector3(0, 0, 1)};
    step.robot_forces = {Vector3(1, 0, 0)};
    plan.steps.push_back(step);
    plan.placements.push_back({4, -1});
    plan.timesteps.push_back(i);
    plan.joints.positions.push_back((VectorX(2) << 0.1 * i, 0.2).finished());
  }
  plan.joints.joint_names = {"a", "b"};
  RelocationPath path;
  path.status = RelocationStatus::kFound;
  path.fingertip_waypoints = {{Vector3(-1, 0, 0.5), Vector3(-0.6, 0, 0.5)}, {}};
  path.order = {0, 1};
  plan.relocation_motions = {{0, path}};
  plan.execution.joints.joint_names = {"a", "b"};
  for (int i = 0; i < 3; ++i) {
    plan.execution.joints.positions.push_back((VectorX(2) << 0.1 * i, 0.2).finished());
    plan.execution.steps.push_back(i);
    plan.execution.travelling.push_back(false);
  }
  plan.level1_features = {{"distance", 0.5}};
  plan.level1_reward = 0.7;
  plan.relocations = 1;
  plan.stats.reward_history = {{1, 0.5, 0.5, 0.01}};
  return plan;
}

// SmallPlan with the robot's visual geometry: a shared mesh drawn twice, a mesh file, a capsule that moves and a
// box that disappears at the last step.
Plan VisualPlan() {
  Plan plan = SmallPlan();
  VisualElement mesh;
  mesh.kind = VisualElement::Kind::kMesh;
  mesh.vertices = {Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0)};
  mesh.triangles = {{0, 1, 2}};
  mesh.color = 0x112233;
  VisualElement file;
  file.kind = VisualElement::Kind::kMeshFile;
  file.link = "palm_shell";
  file.mesh_file = "/hands/palm.stl";
  file.mesh_scale = Vector3(0.001, 0.001, 0.002);
  for (int i = 0; i < 3; ++i) {
    std::vector<VisualElement> elements;
    mesh.link = "plate";
    mesh.pose = Pose(Vector3(0, 0, -1), Eigen::Quaterniond::Identity());
    elements.push_back(mesh);
    mesh.link = "plate";
    mesh.pose = Pose(Vector3(2, 0, -1), Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Vector3::UnitZ())));
    elements.push_back(mesh);
    elements.push_back(file);
    const Vector3 end = Vector3(-1, 0, 1) + 0.5 * Vector3(std::cos(0.3 * i), 0, -std::sin(0.3 * i));
    elements.push_back(VisualElement::Segment("finger0_link", 0, Vector3(-1, 0, 1), end, 0.05, 0x4a6fa5, 1.0, true));
    if (i < 2) {
      elements.push_back(VisualElement::Primitive("workspace", 1, Shape::Box(Vector3(1, 2, 3)), Pose(), 0xabcdef, 0.1));
    }
    plan.visual.AddStep(elements);
  }
  return plan;
}

class PlanFiles : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dexplan_plan_files_" + std::to_string(getpid()) + "_" +
                                        testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  static std::string Read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // The error ReadPlanFile gives for `text`, or "" when it reads.
  std::string ReadError(const std::string& text) {
    const std::string file = Write("plan.json", text);
    try {
      ReadPlanFile(file);
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find("std::"), std::string::npos) << e.what();
      return e.what();
    }
    return std::string();
  }
  // "<file>:<line>:<column>: " of the value that follows `key` in the first "<key><value>" of `text`.
  std::string At(const std::string& text, const std::string& key, const std::string& value) {
    const std::size_t offset = text.find(key + value);
    EXPECT_NE(offset, std::string::npos) << key << value;
    const std::size_t at = offset + key.size();
    int line = 1;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < at; ++i) {
      if (text[i] == '\n') {
        ++line;
        line_start = i + 1;
      }
    }
    return (dir_ / "plan.json").string() + ":" + std::to_string(line) + ":" + std::to_string(at - line_start + 1) +
           ": ";
  }
  fs::path dir_;
};

TEST_F(PlanFiles, PlanJsonReadsBackByteForByte) {
  const std::string text = PlanJsonText(SmallPlan());
  const Plan back = ReadPlanFile(Write("plan.json", text));
  EXPECT_EQ(PlanJsonText(back), text);
  EXPECT_EQ(back.relocation_motions.size(), 1u);
  EXPECT_EQ(back.execution.steps.size(), 3u);
}

TEST(RobotVisual, KeepsOnlyTheChangesAndReplaysThemStepByStep) {
  RobotVisual visual;
  const auto ball = [](double x) {
    return VisualElement::Primitive("ball", 0, Shape::Sphere(0.1), Pose(Vector3(x, 0, 0), Eigen::Quaterniond::Identity()),
                                    0x4a6fa5, 1.0);
  };
  const VisualElement base =
      VisualElement::Primitive("base", -1, Shape::Box(Vector3(1, 1, 1)), Pose(), 0xabcdef, 1.0);
  visual.AddStep({base});
  visual.AddStep({base, ball(0.0)});  // a part first drawn at the second step
  visual.AddStep({base, ball(0.5)});
  visual.AddStep({ball(0.5)});        // the base is no longer drawn
  ASSERT_EQ(visual.parts.size(), 2u);
  ASSERT_EQ(visual.num_steps(), 4u);
  EXPECT_EQ(visual.changes[0].size(), 1u);
  EXPECT_EQ(visual.changes[1].size(), 1u) << "the base stays put: only the new ball is kept";
  EXPECT_EQ(visual.changes[2].size(), 1u);
  ASSERT_EQ(visual.changes[3].size(), 1u);
  EXPECT_EQ(visual.changes[3][0].part, 0);
  EXPECT_FALSE(visual.changes[3][0].pose.has_value());
  const auto first = visual.PosesAt(0);
  ASSERT_EQ(first.size(), 2u);
  EXPECT_TRUE(first[0].has_value());
  EXPECT_FALSE(first[1].has_value()) << "the ball is not drawn before its first step";
  EXPECT_EQ(visual.PosesAt(1)[1]->position.x(), 0.0);
  EXPECT_EQ(visual.PosesAt(2)[1]->position.x(), 0.5);
  EXPECT_TRUE(visual.PosesAt(2)[0].has_value());
  EXPECT_FALSE(visual.PosesAt(3)[0].has_value());
  EXPECT_EQ(visual.PosesAt(3)[1]->position.x(), 0.5);
}

TEST_F(PlanFiles, TheRobotsVisualGeometryReadsBack) {
  const Plan plan = VisualPlan();
  ASSERT_EQ(plan.visual.meshes.size(), 2u) << "the plate's mesh once, the mesh file once";
  ASSERT_EQ(plan.visual.parts.size(), 5u);
  const std::string text = PlanJsonText(plan);
  const Plan back = ReadPlanFile(Write("plan.json", text));
  EXPECT_EQ(PlanJsonText(back), text);
  ASSERT_EQ(back.visual.parts.size(), 5u);
  ASSERT_EQ(back.visual.num_steps(), 3u);
  EXPECT_EQ(back.visual.meshes[1].file, "/hands/palm.stl");
  EXPECT_EQ(back.visual.meshes[1].scale, Vector3(0.001, 0.001, 0.002));
  EXPECT_EQ(back.visual.parts[0].mesh, 0);
  EXPECT_EQ(back.visual.parts[1].mesh, 0);
  EXPECT_EQ(back.visual.parts[0].color, 0x112233u);
  EXPECT_EQ(back.visual.parts[3].shape.kind, Shape::Kind::kCapsule);
  EXPECT_EQ(back.visual.parts[3].finger, 0);
  EXPECT_EQ(back.visual.parts[4].opacity, 0.1);
  for (std::size_t s = 0; s < 3; ++s) {
    const auto poses_before = plan.visual.PosesAt(s);
    const auto poses_after = back.visual.PosesAt(s);
    for (std::size_t p = 0; p < 5; ++p) {
      const auto& before = poses_before[p];
      const auto& after = poses_after[p];
      ASSERT_EQ(before.has_value(), after.has_value()) << "step " << s << " part " << p;
      if (!before) continue;
      EXPECT_LT((before->position - after->position).norm(), 1e-6);
      EXPECT_LT(before->orientation.angularDistance(after->orientation), 1e-6);
    }
  }
  EXPECT_FALSE(back.visual.PosesAt(2)[4].has_value()) << "the box is gone at the last step";
  // Stored as changes too: the parts that stay put are kept once.
  EXPECT_EQ(back.visual.changes[0].size(), 5u);
  EXPECT_EQ(back.visual.changes[1].size(), 1u);
  EXPECT_EQ(back.visual.changes[2].size(), 2u);
  // Compact: parts that stay put are not repeated; the capsule moves, the box is removed at the last step.
  const json j = PlanToJson(plan);
  EXPECT_EQ(j["robot_visual"]["steps"][0].size(), 5u);
  EXPECT_EQ(j["robot_visual"]["steps"][1].size(), 1u);
  EXPECT_EQ(j["robot_visual"]["steps"][2].size(), 2u);
  EXPECT_EQ(j["robot_visual"]["steps"][2][1], json::array({4}));
  // A plan without it still reads, and has none.
  EXPECT_TRUE(ReadPlanFile(Write("plan.json", PlanJsonText(SmallPlan()))).visual.empty());
}

TEST_F(PlanFiles, MalformedVisualGeometryIsRefused) {
  const json good = PlanToJson(VisualPlan());
  auto error_of = [&](const std::function<void(json&)>& change) {
    json j = good;
    change(j);
    return ReadError(j.dump(1));
  };
  auto refused = [&](const std::function<void(json&)>& change, const std::string& expected) {
    const std::string error = error_of(change);
    EXPECT_NE(error.find(expected), std::string::npos) << error;
  };
  refused([](json& j) { j["robot_visual"]["steps"].erase(2); },
          "robot_visual.steps has 2 entries for the plan's 3 steps; give one per step");
  refused([](json& j) { j["robot_visual"]["steps"][1][0][0] = 9; },
          "robot_visual.steps[1][0][0] = 9 is out of range: it must be a whole number in [0, 4]");
  refused([](json& j) { j["robot_visual"]["steps"][1][0] = {3, 1, 2}; }, "robot_visual.steps[1][0] has 3 values");
  refused([](json& j) { j["robot_visual"]["steps"][0][3][7] = 3; },
          "robot_visual.steps[0][3] has a quaternion of norm");
  refused([](json& j) {
            const json again = j["robot_visual"]["steps"][1][0];
            j["robot_visual"]["steps"][1].push_back(again);
          },
          "robot_visual.steps[1][1][0] = 3 is given twice in this step");
  refused([](json& j) { j["robot_visual"]["steps"][1].push_back(json::array({4})); },
          "robot_visual.steps[2][1][0] = 4 is removed, but it is not drawn");
  refused([](json& j) { j["robot_visual"]["parts"][3]["shape"] = "cone"; },
          "robot_visual.parts[3].shape is 'cone'; a shape is one of sphere, box, cylinder, capsule, ellipsoid");
  refused([](json& j) { j["robot_visual"]["parts"][3]["size"][2] = 0; },
          "robot_visual.parts[3].size[2] = 0 must be positive");
  refused([](json& j) { j["robot_visual"]["parts"][3]["mesh"] = 0; }, "must have either a 'shape'");
  refused([](json& j) { j["robot_visual"]["parts"][0]["mesh"] = 2; },
          "robot_visual.parts[0].mesh = 2 is out of range: it must be a whole number in [0, 1]");
  refused([](json& j) { j["robot_visual"]["parts"][0]["finger"] = 2; },
          "robot_visual.parts[0].finger = 2 is out of range: it must be a whole number in [-1, 1]");
  refused([](json& j) { j["robot_visual"]["parts"][0]["color"] = "red"; },
          "robot_visual.parts[0].color is 'red'; a colour is \"#rrggbb\"");
  refused([](json& j) { j["robot_visual"]["parts"][0]["opacity"] = 0; }, "robot_visual.parts[0].opacity is 0");
  refused([](json& j) { j["robot_visual"]["parts"][0]["link"] = ""; }, "robot_visual.parts[0].link is empty");
  refused([](json& j) { j["robot_visual"]["meshes"][0]["triangles"][2] = 3; },
          "robot_visual.meshes[0].triangles[2] = 3 is out of range: it must be a whole number in [0, 2]");
  refused([](json& j) { j["robot_visual"]["meshes"][0]["vertices"].erase(0); },
          "robot_visual.meshes[0].vertices has 8 numbers");
  refused([](json& j) { j["robot_visual"]["meshes"][1]["scale"] = {1, -1, 1}; },
          "robot_visual.meshes[1].scale[1] = -1 must be positive");
  refused([](json& j) { j["robot_visual"]["meshes"][1]["file"] = ""; }, "robot_visual.meshes[1].file is empty");
  refused([](json& j) { j["robot_visual"].erase("parts"); }, "robot_visual has no 'parts'");
  refused([](json& j) { j["robot_visual"] = 3; }, "robot_visual must be an object, not a number");
}

TEST_F(PlanFiles, ANegativeFingerCountIsNamedAtItsLineAndColumn) {
  json j = PlanToJson(SmallPlan());
  j["num_fingers"] = -1;
  const std::string text = j.dump(1);
  const std::string error = ReadError(text);
  EXPECT_EQ(error.rfind(At(text, "\"num_fingers\": ", "-1") +
                            "num_fingers = -1 is out of range: it must be a whole number in [0, 1024]",
                        0),
            0u)
      << error;
  EXPECT_NE(error.find("plan the task again"), std::string::npos) << error;
}

TEST_F(PlanFiles, AWrongTypeNamesItsJsonPathAndLine) {
  json j = PlanToJson(SmallPlan());
  j["steps"][1]["object_pose"] = "here";
  const std::string text = j.dump(1);
  const std::string error = ReadError(text);
  EXPECT_EQ(error.rfind(At(text, "\"object_pose\": ", "\"here\"") +
                            "steps[1].object_pose must be an array of 7 numbers [x, y, z, qx, qy, qz, qw], not a "
                            "string",
                        0),
            0u)
      << error;
}

TEST_F(PlanFiles, AMissingFieldPointsAtItsObject) {
  json j = PlanToJson(SmallPlan());
  j["steps"][2].erase("robot_contacts");
  const std::string text = j.dump(1);
  const std::string error = ReadError(text);
  EXPECT_NE(error.find("steps[2] has no 'robot_contacts'"), std::string::npos) << error;
  // steps[2] is the third "{" after "steps": [.
  std::size_t at = text.find("\"steps\": [");
  for (int k = 0; k < 3; ++k) at = text.find("\n  {", at + 1);
  int line = 1;
  for (std::size_t i = 0; i <= at; ++i) line += text[i] == '\n' ? 1 : 0;
  EXPECT_EQ(error.rfind((dir_ / "plan.json").string() + ":" + std::to_string(line) + ":3: ", 0), 0u) << error;
}

TEST_F(PlanFiles, InconsistentFieldsAreRefused) {
  const json good = PlanToJson(SmallPlan());
  auto error_of = [&](const std::function<void(json&)>& change) {
    json j = good;
    change(j);
    return ReadError(j.dump(1));
  };
  EXPECT_NE(error_of([](json& j) { j["steps"][0]["robot_contacts"].push_back(nullptr); })
                .find("steps[0].robot_contacts has 3 entries for the plan's 2 fingers"),
            std::string::npos);
  EXPECT_NE(error_of([](json& j) { j["steps"][1]["environment_mode"] = "00"; })
                .find("steps[1].environment_mode '00' does not match the step's 1 environment contacts"),
            std::string::npos);
  EXPECT_NE(error_of([](json& j) { j["steps"][1]["robot_contacts"][0]["normal"] = {0, 0, 2}; })
                .find("steps[1].robot_contacts[0].normal has norm 2; a normal is a unit vector"),
            std::string::npos);
  EXPECT_NE(error_of([](json& j) { j["start"] = {0, 0, 0, 0, 0, 0, 0}; })
                .find("start has a quaternion of norm 0"),
            std::string::npos);
  EXPECT_NE(error_of([](json& j) { j["steps"][0]["relocation_path"]["order"] = {0, 5}; })
                .find("steps[0].relocation_path.order[1] = 5 is out of range: it must be a whole number in [0, 1]"),
            std::string::npos);
  EXPECT_NE(error_of([](json& j) { j["steps"][0].erase("joints"); })
                .find("steps[1].joints is given, but not for step 0"),
            std::string::npos);
  EXPECT_NE(error_of([](json& j) { j["execution"]["rows"][0]["step"] = 3; })
                .find("execution.rows[0].step = 3 is out of range"),
            std::string::npos);
  EXPECT_NE(error_of([](json& j) { j["seed"] = -1; }).find("seed = -1 is out of range"), std::string::npos);
  EXPECT_NE(error_of([](json& j) { j["plugins"][0]["kind"] = "gripper"; })
                .find("plugins[0].kind is 'gripper'; a plugin's kind is one of robot"),
            std::string::npos);
  EXPECT_NE(error_of([](json& j) { j["format_version"] = 2; }).find("format_version is 2"), std::string::npos);
  EXPECT_NE(error_of([](json& j) { j.erase("format"); }).find("is not a dexplan plan"), std::string::npos);
  json deep = 1;
  for (int k = 0; k < 100; ++k) deep = json::array({deep});
  EXPECT_NE(error_of([&](json& j) { j["plugins"][0]["config"]["x"] = deep; }).find("nests more than 64 levels deep"),
            std::string::npos);
}

TEST_F(PlanFiles, TextThatIsNotJsonGivesItsPositionInOurWords) {
  const std::string error = ReadError("{\n  \"format\": \"dexplan-plan\",\n  \"seed\": tru\n}\n");
  EXPECT_EQ(error.rfind((dir_ / "plan.json").string() + ":3:", 0), 0u) << error;
  EXPECT_NE(error.find("not valid JSON: syntax error"), std::string::npos) << error;
  EXPECT_EQ(ReadError("  \n"), (dir_ / "plan.json").string() + ":1:1: it is empty, not JSON; give the plan.json "
                                                               "that dexplan plan wrote");
  EXPECT_NE(ReadError("{\"seed\": 1e999}").find("not valid JSON: number overflow"), std::string::npos);
}

TEST_F(PlanFiles, AFolderIsNotAPlan) {
  const std::string folder = (dir_ / "run").string();
  fs::create_directories(folder);
  std::ofstream(dir_ / "run" / "plan.json") << PlanJsonText(SmallPlan());
  try {
    ReadPlanFile(folder);
    FAIL() << "a folder was read as a plan";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), folder + " is a folder, not a plan; give its plan.json (" + folder + "/plan.json)");
  }
}

TEST_F(PlanFiles, AFailedWriteSaysWhyNotSuccess) {
  fs::create_directories(dir_ / "output.csv" / "in_the_way");
  const std::string target = (dir_ / "output.csv").string();
  try {
    WriteFileAtomically(target, "x\n");
    FAIL() << "wrote over a folder";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("cannot write " + target + ": ", 0), 0u) << what;
    EXPECT_EQ(what.find(": Success"), std::string::npos) << what;
    EXPECT_NE(what.find("remove it, or write elsewhere"), std::string::npos) << what;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1) << "a temporary file was left";
}

TEST_F(PlanFiles, ASetIsWrittenWholeOrNotAtAll) {
  const Plan plan = SmallPlan();
  const std::string out = (dir_ / "out").string();
  WritePlanFiles(plan, out, {{"plan.html", "<html>first</html>"}});
  const std::string first_json = Read(dir_ / "out" / "plan.json");
  EXPECT_EQ(Read(dir_ / "out" / "plan.html"), "<html>first</html>");

  // The page cannot be written (a folder has its name): nothing of the new set is, the old set stays whole.
  Plan other = plan;
  other.seed = 8;
  fs::create_directories(dir_ / "blocked" / "plan.html" / "x");
  EXPECT_THROW(WritePlanFiles(other, (dir_ / "blocked").string(), {{"plan.html", "<html/>"}}), InputError);
  EXPECT_FALSE(fs::exists(dir_ / "blocked" / "plan.json"));
  EXPECT_FALSE(fs::exists(dir_ / "blocked" / "output.csv"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "blocked"), fs::directory_iterator()), 1)
      << "the temporary folder was left";

  // A set over an earlier one replaces every file; execution.csv of a robot without joints goes.
  other.execution = ExecutionTrajectory();
  WritePlanFiles(other, out, {{"plan.html", "<html>second</html>"}});
  EXPECT_NE(Read(dir_ / "out" / "plan.json"), first_json);
  EXPECT_EQ(Read(dir_ / "out" / "plan.html"), "<html>second</html>");
  EXPECT_FALSE(fs::exists(dir_ / "out" / "execution.csv"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "out"), fs::directory_iterator()), 3);
}

TEST_F(PlanFiles, ASetWithAFileThatCannotBeWrittenLeavesTheOldOne) {
  const std::string out = (dir_ / "out").string();
  WriteFilesAtomically(out, {{"a.txt", "old a"}, {"b.txt", "old b"}});
  // The second file's name is a path into a folder that is not there: it cannot be written, so a.txt is not either.
  EXPECT_THROW(WriteFilesAtomically(out, {{"a.txt", "new a"}, {"missing/b.txt", "new b"}}), InputError);
  EXPECT_EQ(Read(dir_ / "out" / "a.txt"), "old a");
  EXPECT_EQ(Read(dir_ / "out" / "b.txt"), "old b");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "out"), fs::directory_iterator()), 2);
}

TEST_F(PlanFiles, OutputFoldersThatCannotBeAreNamedWithTheReason) {
  EXPECT_EQ(OutputFolderProblem(""), "the output folder is an empty path");
  const std::string file = Write("file.txt", "x");
  EXPECT_EQ(OutputFolderProblem(file), file + " is a file, not a folder");
  EXPECT_EQ(OutputFolderProblem(file + "/sub"), file + " is a file, not a folder, so " + file + "/sub cannot be made in it");
  EXPECT_EQ(OutputFolderProblem("/dev/null/x"), "/dev/null is not a folder, so /dev/null/x cannot be made in it");
  EXPECT_NE(OutputFolderProblem("/proc/dexplan_out").find("is in a kernel file system"), std::string::npos);
  EXPECT_NE(OutputFolderProblem((dir_ / std::string(300, 'a')).string()).find("300 bytes long, more than the 255"),
            std::string::npos);
  EXPECT_EQ(OutputFolderProblem((dir_ / "new" / "deeper").string()), "");
  EXPECT_EQ(OutputFolderProblem(dir_.string()), "");
  try {
    CreateOutputFolder(file, "give --out a folder");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), file + " is a file, not a folder; give --out a folder");
  }
  CreateOutputFolder((dir_ / "new" / "deeper").string(), "unused");
  EXPECT_TRUE(fs::is_directory(dir_ / "new" / "deeper"));
}

}  // namespace
}  // namespace dexplan

namespace dexplan {
namespace {

// The one-line cause names the most common refusal of the level that failed, its share, and the finger most
// often at fault in the sample.
TEST(SearchDiagnosis, TheCauseNamesTheMostCommonRefusalOfTheLevelThatFailed) {
  SearchDiagnosis d;
  d.goal_threshold = 0.1;
  d.closest_distance = 0.75;
  d.rrt.unreachable = 5;
  d.rrt.mechanics = 20;
  d.level2.in_collision = 30;  // not used while no RRT path reached the goal
  const std::string lost = d.Cause();
  EXPECT_EQ(lost.rfind("the RRT never reached the goal region: the closest object pose was 0.75 from the goal "
                       "(threshold 0.1); of its contact checks, most often the contacts could not make the object "
                       "move as planned (80 % of 25)",
                       0),
            0u)
      << lost;

  d.goal_paths = 3;
  d.level2_best_held = 0.4;
  d.level2.unreachable = 10;
  d.level2.relocation_not_held = 20;
  d.level2.sampled = 8;
  d.level2.collision_by_finger = {1, 0, 6};
  const std::string stuck = d.Cause();
  EXPECT_EQ(stuck.rfind("3 RRT paths reached the goal, but Level 2 found no finger contacts along any (at best 40 % "
                        "of a path held); most often the robot collided with the environment, the object or itself "
                        "(50 % of 60), most often finger 2 (75 % of those sampled); ",
                        0),
            0u)
      << stuck;

  d.level2.in_collision = 0;
  EXPECT_NE(d.Cause().find("a regrasp was refused because the fingers that stay could not hold the object still "
                           "(67 % of 30)"),
            std::string::npos)
      << d.Cause();
}

}  // namespace
}  // namespace dexplan
