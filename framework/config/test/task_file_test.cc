#include "dexplan/config/task_file.h"
#include "dexplan/config/task_source.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "dexplan/config/config_reader.h"
#include "dexplan/config/yaml_config.h"
#include "dexplan/world/world.h"

namespace dexplan {
namespace {

namespace fs = std::filesystem;

const char* kTask =
    "object: {box: {size: [1, 4, 4]}, surface_points: 80, disabled_normal_directions: [[0, 0, 1]]}\n"
    "environment:\n"
    "  - {box: {size: [10, 10, 1], at: [0, 0, -0.5]}}\n"
    "  - {cylinder: {radius: 0.5, height: 2, at: [3, 0, 1]}}\n"
    "  - {sphere: {radius: 0.25, at: [0, 3, 0.25]}}\n"
    "physics: {friction: {robot: 0.9, environment: 0.1}, weight: [0, 0, -1, 0, 0, 0]}\n"
    "robot: {plugin: free_spheres, config: {fingers: 3}}\n"
    "mechanics: {plugin: quasistatic}\n"
    "task: {plugin: extrinsic_dexterity}\n"
    "start: [0, 0, 2, 0, 0, 0, 1]\n"
    "goal: [0, -4, 4, 0, 0, 0.7071068, 0.7071068]\n"
    "search:\n"
    "  seed: 7\n"
    "  time_budget_s: 2\n"
    "  rrt: {max_samples: 40, goal_bias: 0.8, bounds: {lower: [-1, -6, 0], upper: [1, 1, 12]}, rotation_axis: [0, 0, 2]}\n"
    "  mcts: {eta1: 0.2, level2_iterations: 4}\n";

std::string ErrorOf(const std::string& text) {
  try {
    ReadTaskSpec(ParseYaml(text, "t.yaml"), "t.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) ADD_FAILURE() << "'" << from << "' not in the task";
  return text.replace(at, from.size(), to);
}

TEST(TaskFile, ReadsEverySection) {
  const TaskSpec t = ReadTaskSpec(ParseYaml(kTask, "t.yaml"), "t.yaml");
  EXPECT_EQ(t.world.object.geometry.kind, Geometry::Kind::kBox);
  EXPECT_EQ(t.world.object.geometry.size, Vector3(1, 4, 4));
  EXPECT_EQ(t.world.object.surface_points, 80);
  ASSERT_EQ(t.world.object.disabled_normal_directions.size(), 1u);
  ASSERT_EQ(t.world.environment.size(), 3u);
  EXPECT_EQ(t.world.environment[1].geometry.kind, Geometry::Kind::kCylinder);
  EXPECT_EQ(t.world.environment[1].pose.position, Vector3(3, 0, 1));
  EXPECT_EQ(t.world.environment[2].geometry.size, Vector3::Constant(0.25));
  EXPECT_DOUBLE_EQ(t.world.physics.environment_friction, 0.1);
  EXPECT_DOUBLE_EQ(t.world.physics.contact_threshold, 0.02);  // default
  const std::string with_threshold = Replace(kTask, "0, 0, 0]}", "0, 0, 0], contact_threshold: 0.05}");
  EXPECT_DOUBLE_EQ(ReadTaskSpec(ParseYaml(with_threshold, "t.yaml"), "t.yaml").world.physics.contact_threshold, 0.05);
  EXPECT_EQ(t.robot.id, "free_spheres");
  EXPECT_EQ(t.robot.config.GetInt("fingers"), 3);
  EXPECT_EQ(t.robot.where.ToString(), "t.yaml:7:17");
  EXPECT_FALSE(t.optimizer.has_value());
  EXPECT_NEAR(t.goal.orientation.norm(), 1.0, 1e-12);
  EXPECT_EQ(t.search.seed, 7u);
  EXPECT_EQ(t.search.rrt.max_samples, 40);
  EXPECT_EQ(t.search.rrt.bounds_upper, Vector3(1, 1, 12));
  ASSERT_TRUE(t.search.rrt.rotation_axis.has_value());
  EXPECT_EQ(*t.search.rrt.rotation_axis, Vector3(0, 0, 1));
  EXPECT_DOUBLE_EQ(t.search.level1.eta, 0.2);
  EXPECT_EQ(t.search.level1.level2_iterations, 4);
  EXPECT_EQ(t.search.level1.iterations, 3);  // default
}

TEST(TaskFile, DefaultBoundsSpanStartAndGoal) {
  const std::string text = Replace(kTask, "bounds: {lower: [-1, -6, 0], upper: [1, 1, 12]}, ", "");
  const TaskSpec t = ReadTaskSpec(ParseYaml(text, "t.yaml"), "t.yaml");
  EXPECT_TRUE((t.search.rrt.bounds_lower.array() <= t.start.position.array().min(t.goal.position.array())).all());
  EXPECT_TRUE((t.search.rrt.bounds_upper.array() >= t.start.position.array().max(t.goal.position.array())).all());
}

TEST(TaskFile, AMisspelledKeySuggestsTheValidOne) {
  EXPECT_EQ(ErrorOf(Replace(kTask, "{friction:", "{frction:")),
            "t.yaml:6:11: unknown key 'frction' in physics; did you mean 'friction'? Valid keys: friction, weight, "
            "contact_threshold");
  EXPECT_EQ(ErrorOf(Replace(kTask, "  seed: 7", "  sead: 7")),
            "t.yaml:13:3: unknown key 'sead' in search; did you mean 'seed'? Valid keys: seed, time_budget_s, threads, anytime, restart_checks, rrt, mcts");
  EXPECT_EQ(ErrorOf(Replace(kTask, "start:", "strat:")),
            "t.yaml:10:1: unknown key 'strat' in the task file; did you mean 'start'? Valid keys: plugin_paths, "
            "object, environment, physics, robot, mechanics, task, optimizer, start, goal, search");
}

TEST(TaskFile, WrongTypesAndRangesAreNamedWithTheirPosition) {
  EXPECT_EQ(ErrorOf(Replace(kTask, "max_samples: 40", "max_samples: many")),
            "t.yaml:15:22: 'max_samples' in search.rrt must be an integer, got string \"many\"");
  EXPECT_EQ(ErrorOf(Replace(kTask, "goal_bias: 0.8", "goal_bias: 1.5")),
            "t.yaml:15:37: 'goal_bias' in search.rrt = 1.5 is out of range: it must be in [0, 1]");
  EXPECT_EQ(ErrorOf(Replace(kTask, "size: [1, 4, 4]", "size: [1, 4]")),
            "t.yaml:1:22: 'size' in object.box must have 3 numbers, got 2");
  EXPECT_EQ(ErrorOf(Replace(kTask, "goal: [0, -4, 4, 0, 0, 0.7071068, 0.7071068]", "goal: [0, -4, 4, 0, 0, 1, 1]")),
            "t.yaml:11:7: 'goal' is [x, y, z, qx, qy, qz, qw]; its quaternion has norm 1.41421, it must be a unit "
            "quaternion (within 1e-3)");
  EXPECT_EQ(ErrorOf(Replace(kTask, "lower: [-1, -6, 0]", "lower: [-1, 6, 0]")),
            "t.yaml:15:58: search.rrt.bounds: lower[1] = 6 is above upper[1] = 1");
}

TEST(TaskFile, EveryNumberIsFiniteAtItsLine) {
  // Infinity and NaN, where the range is open and where it is not.
  EXPECT_EQ(ErrorOf(Replace(kTask, "surface_points: 80,", "surface_points: 80, mass: .inf,")),
            "t.yaml:1:60: 'mass' in object = inf is not a finite number: it must be in [1e-12, inf), written as a "
            "number");
  EXPECT_EQ(ErrorOf(Replace(kTask, "goal: [0, -4, 4,", "goal: [.inf, -4, 4,")),
            "t.yaml:11:8: 'goal' in the task file[0] = inf is not a finite number: it must be in (-inf, inf), written "
            "as a number");
  EXPECT_NE(ErrorOf(Replace(kTask, "robot: 0.9,", "robot: .nan,")).find("t.yaml:6:29: 'robot' in physics.friction = .nan is not a finite number"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kTask, "max_samples: 40, goal_bias: 0.8", "max_samples: 40, goal_bias: .nan"))
                .find("t.yaml:15:37: 'goal_bias' in search.rrt = .nan is not a finite number"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kTask, "at: [0, 3, 0.25]", "at: [0, -.inf, 0.25]"))
                .find("'at' in environment[2].sphere[1] = -inf is not a finite number"),
            std::string::npos)
      << ErrorOf(Replace(kTask, "at: [0, 3, 0.25]", "at: [0, -.inf, 0.25]"));
}

TEST(TaskFile, NumbersStayFarFromOverflow) {
  // Finite, but it overflows in use: every number of a task file is at most 1e9 in magnitude.
  EXPECT_EQ(ErrorOf(Replace(kTask, "weight: [0, 0, -1, 0, 0, 0]", "weight: [1e308, 0, -1e308, 0, 0, 0]")),
            "t.yaml:6:62: 'weight' in physics[0] = 1e+308 is too large: numbers in a task file are at most 1e+09 in "
            "magnitude");
  EXPECT_NE(ErrorOf(Replace(kTask, "surface_points: 80,", "surface_points: 80, inertia: [1, 1, 1, 1, 1, .nan],"))
                .find("'inertia' in object[5] = .nan is not a finite number"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kTask, "surface_points: 80,", "surface_points: 80, inertia: [1, 1, 1, 1, 1, 2e9],"))
                .find("'inertia' in object[5] = 2e+09 is too large"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kTask, "max_samples: 40,", "max_samples: 40, extend_translation: 1e300,"))
                .find("'extend_translation' in search.rrt = 1e+300 is too large"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kTask, "lower: [-1, -6, 0]", "lower: [-1e20, -6, 0]")).find("'bounds' in search.rrt.lower[0] = -1e+20 is too large"),
            std::string::npos);
  // Integers keep their own ranges: a large seed is fine.
  EXPECT_EQ(ErrorOf(Replace(kTask, "seed: 7", "seed: 9000000000000000000")), "");
}

TEST(TaskFile, TheStartAndGoalPositionsAreKept) {
  const TaskSpec t = ReadTaskSpec(ParseYaml(kTask, "t.yaml"), "t.yaml");
  EXPECT_EQ(t.start_where.ToString(), "t.yaml:10:8");
  EXPECT_EQ(t.goal_where.ToString(), "t.yaml:11:7");
}

TEST(TaskFile, StructuralProblems) {
  EXPECT_EQ(ErrorOf(Replace(kTask, "object: {box: {size: [1, 4, 4]},", "object: {box: {size: [1, 4, 4]}, mesh: {file: a.stl},")),
            "t.yaml:1:34: object takes only one of box, cylinder, ellipsoid, mesh, got both 'box' and 'mesh'");
  EXPECT_EQ(ErrorOf(Replace(kTask, "mechanics: {plugin: quasistatic}\n", "")), "t.yaml:1:1: missing required key 'mechanics' in the task file");
  EXPECT_EQ(ErrorOf(Replace(kTask, "{plugin: quasistatic}", "{plugin: QuasiStatic}")),
            "t.yaml:8:21: plugin id 'QuasiStatic' is not a valid id ([a-z][a-z0-9_]*)");
  EXPECT_EQ(ErrorOf(Replace(kTask, "{plugin: quasistatic}", "{plugin: quasistatic, config: 3}")),
            "t.yaml:8:42: 'mechanics.config' must be a map of the plugin's parameters");
  EXPECT_EQ(ErrorOf(""), "t.yaml:1:1: the task file is empty");
}

TEST(TaskFile, FilesAreResolvedAgainstTheTaskFolder) {
  const fs::path dir = fs::temp_directory_path() / "dexplan_task_file_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "assets");
  std::ofstream(dir / "assets" / "points.csv") << "0.5, 0, 0, -1, 0, 0\n";
  std::string text = Replace(kTask, "surface_points: 80,", "surface_points: 80, surface_points_file: assets/points.csv,");
  std::ofstream(dir / "task.yaml") << text;
  const TaskSpec t = LoadTaskFile((dir / "task.yaml").string());
  EXPECT_EQ(t.world.object.surface_points_file, (dir / "assets" / "points.csv").string());
  EXPECT_EQ(t.file, (dir / "task.yaml").string());
  std::ofstream(dir / "bad.yaml") << Replace(text, "assets/points.csv", "assets/missing.csv");
  try {
    LoadTaskFile((dir / "bad.yaml").string());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.problem(), "file 'assets/missing.csv' (object.surface_points_file) does not exist (relative to the task "
                           "file, so " + (dir / "assets" / "missing.csv").string() + ")");
  }
  EXPECT_THROW(LoadTaskFile(dir.string()), InputError);
  fs::remove_all(dir);
}


// The world a task file describes: the config layer's translation into the world's description, built.
TEST(TaskFile, DescribesTheWorldItBuilds) {
  const fs::path dir = fs::temp_directory_path() / "dexplan_task_file_world";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "task.yaml") << "object: {box: {size: [2, 2, 2]}, surface_points: 30}\n"
                                      "environment: [{box: {size: [10, 10, 1], at: [0, 0, -0.5]}}]\n"
                                      "physics: {contact_threshold: 0.05}\n"
                                      "robot: {plugin: r}\nmechanics: {plugin: m}\ntask: {plugin: t}\n"
                                      "start: [0, 0, 1, 0, 0, 0, 1]\ngoal: [0, 0, 1, 0, 0, 0, 1]\n";
  const TaskSpec task = LoadTaskFile((dir / "task.yaml").string());
  Rng rng(1);
  const auto world = World::Build(task.world, rng);
  EXPECT_EQ(world->ObjectSurfacePoints().size(), 30u);
  EXPECT_DOUBLE_EQ(world->contact_options().threshold, 0.05);
  const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
  EXPECT_EQ(world->EnvironmentContacts(Pose(Vector3(0, 0, 1.04), identity)).size(), 4u);
  EXPECT_TRUE(world->EnvironmentContacts(Pose(Vector3(0, 0, 1.06), identity)).empty());
  fs::remove_all(dir);
}

// "~/" in paths is the home folder, as in a shell (the README's own plugin_paths example uses it).
TEST(TaskFile, AHomeFolderTildeIsExpanded) {
  const fs::path home = fs::temp_directory_path() / "dexplan_task_file_home";
  fs::remove_all(home);
  fs::create_directories(home / "plugins");
  std::ofstream(home / "points.csv") << "0.5,0,0,-1,0,0\n";
  const char* old_home = std::getenv("HOME");
  const std::string saved = old_home != nullptr ? old_home : "";
  setenv("HOME", home.c_str(), 1);
  const std::string text = Replace(kTask, "object: {box: {size: [1, 4, 4]}, surface_points: 80,",
                                   "plugin_paths: [~/plugins]\nobject: {box: {size: [1, 4, 4]}, surface_points: 80, "
                                   "surface_points_file: ~/points.csv,");
  const TaskSpec t = ReadTaskSpec(ParseYaml(text, (home / "task.yaml").string()), (home / "task.yaml").string());
  ASSERT_EQ(t.plugin_paths.size(), 1u);
  EXPECT_EQ(t.plugin_paths[0], fs::weakly_canonical(home / "plugins").string());
  EXPECT_EQ(t.world.object.surface_points_file, fs::weakly_canonical(home / "points.csv").string());
  EXPECT_EQ(ExpandHome("~"), home.string());
  EXPECT_EQ(ExpandHome("~user/x"), "~user/x");
  EXPECT_EQ(ExpandHome("a/~/b"), "a/~/b");
  if (old_home != nullptr) {
    setenv("HOME", saved.c_str(), 1);
  } else {
    unsetenv("HOME");
  }
  fs::remove_all(home);
}

// A plugin path given in an override (a suite's or manifest's `set:`, the Python module's overrides) is relative to
// the file it was written in, as a mesh path there is, not to the task file.
TEST(TaskFile, APluginPathOfAnOverrideIsRelativeToTheOverridesFile) {
  const fs::path dir = fs::temp_directory_path() / "dexplan_task_file_override_paths";
  fs::remove_all(dir);
  fs::create_directories(dir / "tasks");
  fs::create_directories(dir / "suites" / "my_plugins");
  std::ofstream(dir / "tasks" / "task.yaml") << kTask;
  const Config set = ParseYaml("plugin_paths: [my_plugins]\n", (dir / "suites" / "suite.yaml").string());
  const TaskSpec t = LoadTaskSource((dir / "tasks" / "task.yaml").string(), set);
  ASSERT_EQ(t.plugin_paths.size(), 1u);
  EXPECT_EQ(t.plugin_paths[0], fs::weakly_canonical(dir / "suites" / "my_plugins").string());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dexplan
