// Reading the original planner's task folders: a setup.yaml written here (no ../shared needed) maps onto the
// same TaskSpec a task file gives, keys read differently are noted, and mistakes name their setup.yaml position.
#include "dexplan/config/hidex_import.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "dexplan/sdk/errors.h"

namespace dexplan {
namespace {

namespace fs = std::filesystem;

class OriginalFolder : public testing::Test {
 protected:
  OriginalFolder() {
    dir_ = fs::temp_directory_path() / ("dexplan_hidex_" + std::to_string(getpid()) + "_" +
                                        testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "assets");
    std::ofstream(dir_ / "assets" / "points.csv") << "0.5,0,0,-1,0,0\n-0.5,0,0,1,0,0\n0,0,0.5,0,0,-1\n";
  }
  ~OriginalFolder() override { fs::remove_all(dir_); }

  static std::string Replace(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) ADD_FAILURE() << "'" << from << "' not in " << text;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  }

  void Write(const std::string& text) { std::ofstream(dir_ / "setup.yaml") << text; }

  static std::string Setup(const std::string& object, const std::string& robot) {
    return object +
           "maximum_surface_contact_points: 50\n"
           "environment:\n"
           "  block_1:\n"
           "    dimension: [8, 8, 1]\n"
           "    location: [0, 0, -0.5]\n"
           "characteristic_length: 1\n"
           "robot_object_friction_coefficient: 0.7\n"
           "environment_object_friction_coefficient: 0.4\n"
           "task_dynamics: \"quasistatic\"\n"
           "object_weight: [0, 0, -1, 0, 0, 0]\n" +
           robot +
           "object_start_pose: [0, 0, 0.5, 0, 0, 0, 1]\n"
           "object_goal_pose: [1, 0, 0.5, 0, 0, 0, 1]\n"
           "random_seed: 7\n"
           "rrt_options:\n"
           "  max_samples: 40\n"
           "  goal_biased_prob: 0.8\n"
           "  goal_thr: 0.1\n"
           "  extend_epsilon: {translation: 0.5, rotation_degree: 30}\n"
           "  weight: {rotation: 0.5, translation: 1}\n"
           "  sample:\n"
           "    position_upper_bound: [2, 1, 1]\n"
           "    position_lower_bound: [-1, -1, 0]\n"
           "    rotation: {SO3_enabled: false, axis: [0, 0, 1]}\n"
           "mcts_options:\n"
           "  max_time: 3\n"
           "  l1_1st_max_iterations: 6\n"
           "  l1_max_iterations: 2\n"
           "  l2_1st_max_iterations: 11\n"
           "  l2_max_iterations: 4\n"
           "  final_l2_1st_max_iterations: 21\n"
           "  final_l2_max_iterations: 3\n"
           "transition_pruning: true\n"
           "my_extra_key: 3\n";
  }
  static std::string Box() {
    return "box_object:\n  shape: [1, 2, 1]\n  contact_file: \"assets/points.csv\"\n  negate_contact_normal: false\n";
  }
  static std::string Spheres() {
    return "free_sphere_robot:\n  number_of_contacts: 2\n  radius: 0.15\n  patch_contact: false\n";
  }

  fs::path dir_;
};

TEST_F(OriginalFolder, MapsOntoTheSameTaskAsATaskFile) {
  Write(Setup(Box(), Spheres()));
  ASSERT_TRUE(IsOriginalTaskFolder(dir_.string()));
  const ImportedTask imported = ImportOriginalTaskFolder(dir_.string());
  const TaskSpec& t = imported.task;
  EXPECT_EQ(t.world.object.geometry.kind, Geometry::Kind::kBox);
  EXPECT_EQ(t.world.object.geometry.size, Vector3(1, 2, 1));
  EXPECT_EQ(fs::path(t.world.object.surface_points_file).filename(), "points.csv");
  EXPECT_EQ(t.world.object.surface_points, 50);
  ASSERT_EQ(t.world.environment.size(), 1u);
  EXPECT_EQ(t.world.environment[0].geometry.size, Vector3(8, 8, 1));
  EXPECT_DOUBLE_EQ(t.world.physics.robot_friction, 0.7);
  EXPECT_DOUBLE_EQ(t.world.physics.environment_friction, 0.4);
  EXPECT_EQ(t.robot.id, "free_spheres");
  EXPECT_EQ(t.robot.config.At("fingers").AsInt(), 2);
  EXPECT_EQ(t.robot.config.At("contact").AsString(), "point");
  EXPECT_EQ(t.mechanics.id, "quasistatic");
  EXPECT_EQ(t.task.id, "extrinsic_dexterity");
  EXPECT_NEAR(t.goal.position.x(), 1.0, 1e-12);
  EXPECT_EQ(t.search.seed, 7u);
  EXPECT_DOUBLE_EQ(t.search.time_budget_s, 3.0);
  EXPECT_EQ(t.search.rrt.max_samples, 40);
  EXPECT_DOUBLE_EQ(t.search.rrt.goal_bias, 0.8);
  EXPECT_DOUBLE_EQ(t.search.rrt.extend_rotation, 30.0 * M_PI / 180.0);
  EXPECT_DOUBLE_EQ(t.search.rrt.motion.rotation_weight, 0.5);
  ASSERT_TRUE(t.search.rrt.rotation_axis.has_value());
  EXPECT_EQ(t.search.rrt.bounds_upper, Vector3(2, 1, 1));
  EXPECT_EQ(t.search.level1.first_iterations, 6);
  EXPECT_EQ(t.search.level1.final_level2_iterations, 3);
  // Keys read differently or not at all are noted, each with its position.
  bool pruning = false, unknown = false;
  for (const auto& n : imported.notes) {
    pruning = pruning || n.find("'transition_pruning: true' is not used") != std::string::npos;
    unknown = unknown || (n.find("setup.yaml:") != std::string::npos && n.find("'my_extra_key' is not used") != std::string::npos);
  }
  EXPECT_TRUE(pruning);
  EXPECT_TRUE(unknown);
}

TEST_F(OriginalFolder, DeltaArrayKeysMapOntoThePlugin) {
  Write(Setup(Box(), "delta_array:\n  finger_radius: 0.5\n  workspace_radius: 2.4\n  workspace_height: 6\n"
                     "  patch_contact: false\n  locations:\n    robot_1: [1, 2, 0]\n    robot_2: [3, 4, 0]\n"
                     "    robot_4: [9, 9, 0]\n"));
  const auto imported = ImportOriginalTaskFolder(dir_.string());
  const auto& robot = imported.task.robot;
  EXPECT_EQ(robot.id, "delta_array");
  ASSERT_EQ(robot.config.At("locations").AsList().size(), 2u);  // reading stops at the first gap, as the original
  EXPECT_EQ(robot.config.At("locations").AsList()[1].AsVector(), Eigen::Vector3d(3, 4, 0));
  EXPECT_DOUBLE_EQ(robot.config.At("finger_radius").AsDouble(), 0.5);
  EXPECT_DOUBLE_EQ(robot.config.At("workspace_height").AsDouble(), 6.0);
  EXPECT_EQ(robot.config.At("contact").AsString(), "point");
  bool gap = false;
  for (const auto& n : imported.notes) gap = gap || n.find("'delta_array.locations.robot_4' is not used") != std::string::npos;
  EXPECT_TRUE(gap);
}

TEST_F(OriginalFolder, DdhandKeysMapOntoThePlugin) {
  Write(Setup(Box(), "fixed_ddhand:\n  hand_pose: [0, 0, 8.3, 0, 0, 0, 1]\n  finger_type: \"vertical\"\n  scale: 100\n"
                     "  relocation_distance_to_surface: 0.8\n  calibration_location: [-1.7, 0, 0.5]\n"));
  const auto imported = ImportOriginalTaskFolder(dir_.string());
  const auto& robot = imported.task.robot;
  EXPECT_EQ(robot.id, "ddhand");
  EXPECT_EQ(robot.config.At("finger_type").AsString(), "vertical");
  EXPECT_DOUBLE_EQ(robot.config.At("scale").AsDouble(), 100.0);
  EXPECT_DOUBLE_EQ(robot.config.At("relocation_distance").AsDouble(), 0.8);
  EXPECT_DOUBLE_EQ(robot.config.At("hand_pose").AsVector()[2], 8.3);
  bool calibration = false;
  for (const auto& n : imported.notes) calibration = calibration || n.find("'fixed_ddhand.calibration_location' is not used") != std::string::npos;
  EXPECT_TRUE(calibration);
}

TEST_F(OriginalFolder, AMissingRobotIsNamedWithTheKeysToUse) {
  Write(Setup(Box(), ""));
  try {
    ImportOriginalTaskFolder(dir_.string());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("free_sphere_robot, fixed_ddhand or delta_array"), std::string::npos) << what;
  }
}

TEST_F(OriginalFolder, TwoObjectsAreAnError) {
  Write(Setup(Box() + "ellipsoid_object:\n  semi_axis: [1, 1, 1]\n  contact_file: \"assets/points.csv\"\n", Spheres()));
  EXPECT_THROW(ImportOriginalTaskFolder(dir_.string()), ConfigError);
}

TEST_F(OriginalFolder, AMissingContactFileIsNamed) {
  std::string setup = Setup(Box(), Spheres());
  setup.replace(setup.find("assets/points.csv"), 17, "assets/missing.csv");
  Write(setup);
  try {
    ImportOriginalTaskFolder(dir_.string());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.csv"), std::string::npos) << e.what();
  }
}

// random_seed may be left out: seed 0, with no note (the note is for the original's time-seeded -1).
TEST_F(OriginalFolder, ARandomSeedLeftOutIsSeedZero) {
  std::string setup = Setup(Box(), Spheres());
  const std::string seed_line = "random_seed: 7\n";
  setup.erase(setup.find(seed_line), seed_line.size());
  Write(setup);
  const ImportedTask imported = ImportOriginalTaskFolder(dir_.string());
  EXPECT_EQ(imported.task.search.seed, 0u);
  for (const auto& n : imported.notes) EXPECT_EQ(n.find("random_seed"), std::string::npos) << n;
  Write(setup + "random_seed: -1\n");
  const ImportedTask time_seeded = ImportOriginalTaskFolder(dir_.string());
  EXPECT_EQ(time_seeded.task.search.seed, 0u);
  bool noted = false;
  for (const auto& n : time_seeded.notes) noted = noted || n.find("'random_seed: -1'") != std::string::npos;
  EXPECT_TRUE(noted);
}

// Each bad value is a ConfigError at its own line of setup.yaml, saying what is wrong.
TEST_F(OriginalFolder, BadValuesAreNamedAtTheirLine) {
  struct Case {
    std::string from, to;
    std::string says;
  };
  const std::vector<Case> cases = {
      {"characteristic_length: 1", "characteristic_length: .nan", "'characteristic_length' = .nan is not a finite number"},
      {"object_start_pose: [0, 0, 0.5,", "object_start_pose: [.nan, 0, 0.5,", "'object_start_pose[0]' = .nan is not a finite number"},
      {"object_start_pose: [0, 0, 0.5,", "object_start_pose: [nan, 0, 0.5,", "'object_start_pose[0]' must be a number, got string \"nan\""},
      {"object_start_pose: [0, 0, 0.5, 0, 0, 0, 1]", "object_start_pose: [0, 0, 0.5, 0, 0, 0, 3]",
       "'object_start_pose' is [x, y, z, qx, qy, qz, qw]; its quaternion has norm 3, it must be a unit quaternion"},
      {"object_goal_pose: [1, 0,", "object_goal_pose: [.inf, 0,", "'object_goal_pose[0]' = .inf is not a finite number"},
      {"object_weight: [0, 0, -1,", "object_weight: [0, 0, .nan,", "'object_weight[2]' = .nan is not a finite number"},
      {"object_weight: [0, 0, -1,", "object_weight: [1e308, 0, -1,", "'object_weight[0]' = 1e+308 is too large"},
      {"robot_object_friction_coefficient: 0.7", "robot_object_friction_coefficient: .nan", "is not a finite number"},
      {"environment_object_friction_coefficient: 0.4", "environment_object_friction_coefficient: -0.4",
       "'environment_object_friction_coefficient' = -0.4 must be >= 0"},
      {"shape: [1, 2, 1]", "shape: [-1, 1, 1]", "'box_object.shape[0]' = -1 must be > 0"},
      {"max_samples: 40", "max_samples: -1", "'rrt_options.max_samples' = -1 must be in [1, 1e+07]"},
      {"max_samples: 40", "max_samples: 2.5", "'rrt_options.max_samples' = 2.5 must be a whole number"},
      {"goal_biased_prob: 0.8", "goal_biased_prob: 2", "'rrt_options.goal_biased_prob' = 2 must be in [0, 1]"},
      {"goal_thr: 0.1", "goal_thr: -1", "'rrt_options.goal_thr' = -1 must be >= 0"},
      {"rotation_degree: 30", "rotation_degree: 0", "'rrt_options.extend_epsilon.rotation_degree' = 0 must be in (0, 360]"},
      {"weight: {rotation: 0.5, translation: 1}", "weight: {rotation: 0, translation: 0}", "cannot both be 0"},
      {"maximum_surface_contact_points: 50", "maximum_surface_contact_points: .nan", "is not a finite number"},
      {"maximum_surface_contact_points: 50", "maximum_surface_contact_points: 0", "must be in [1, 100000]"},
      {"environment:\n  block_1:\n    dimension: [8, 8, 1]\n    location: [0, 0, -0.5]\n", "environment: x\n",
       "'environment' must be a map of keys, got string \"x\""},
      {"dimension: [8, 8, 1]", "dimension: [8, 0, 1]", "'environment.block_1.dimension[1]' = 0 must be > 0"},
      {"number_of_contacts: 2", "number_of_contacts: .inf", "is not a finite number"},
      {"max_time: 3", "max_time: 1e7", "must be in [0.001, 1e6] seconds"},
      {"max_time: 3", "max_time: 0", "must be in [0.001, 1e6] seconds (dexplan's search always has a time budget)"},
      {"l2_max_iterations: 4", "l2_max_iterations: .nan", "is not a finite number"},
      {"random_seed: 7", "random_seed: 0.5", "must be a whole number"},
      {"transition_pruning: true", "refine_object_trajectory: 3\ntransition_pruning: true",
       "'refine_object_trajectory' must be a map of keys, got integer 3"},
  };
  for (const Case& c : cases) {
    std::string setup = Setup(Box(), Spheres());
    const auto at = setup.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    const int line = 1 + static_cast<int>(std::count(setup.begin(), setup.begin() + static_cast<long>(at), '\n'));
    setup.replace(at, c.from.size(), c.to);
    Write(setup);
    try {
      ImportOriginalTaskFolder(dir_.string());
      ADD_FAILURE() << c.to << ": no error";
    } catch (const ConfigError& e) {
      EXPECT_NE(e.problem().find(c.says), std::string::npos) << c.to << ": " << e.what();
      EXPECT_EQ(e.location().line, line) << c.to << ": " << e.what();
      EXPECT_EQ(fs::path(e.location().file).filename(), "setup.yaml") << e.what();
    }
  }
}

TEST_F(OriginalFolder, TheInertiaMustBeASpatialInertia) {
  std::string inertia = "object_inertia: [";
  for (int i = 0; i < 36; ++i) inertia += std::string(i ? ", " : "") + (i % 7 == 0 ? "1" : "0");
  const std::string good = inertia + "]\n";
  Write(Setup(Box(), Spheres()) + good);
  EXPECT_DOUBLE_EQ(ImportOriginalTaskFolder(dir_.string()).task.world.object.mass, 1.0);
  for (const auto& [bad, says] : std::vector<std::pair<std::string, std::string>>{
           {Replace(good, "[1,", "[.nan,"), "'object_inertia[0]' = .nan is not a finite number"},
           {Replace(good, "[1,", "[-1,"), "'object_inertia' must be positive definite"},
           {Replace(good, "[1, 0,", "[1, 0.5,"), "'object_inertia' must be symmetric"}}) {
    Write(Setup(Box(), Spheres()) + bad);
    try {
      ImportOriginalTaskFolder(dir_.string());
      ADD_FAILURE() << bad << ": no error";
    } catch (const ConfigError& e) {
      EXPECT_NE(e.problem().find(says), std::string::npos) << e.what();
    }
  }
}

TEST_F(OriginalFolder, AMeshScaleMustBePositive) {
  std::ofstream(dir_ / "assets" / "part.stl") << "solid x\nendsolid x\n";
  Write(Setup("mesh_object:\n  mesh_file: \"assets/part.stl\"\n  scale: -1\n  contact_file: none\n", Spheres()));
  try {
    ImportOriginalTaskFolder(dir_.string());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(e.problem().find("'mesh_object.scale' = -1 must be > 0"), std::string::npos) << e.what();
    EXPECT_EQ(e.location().line, 3) << e.what();
  }
}

// The original's contact files are taken as they are, but a point off the object is noted (with the CSV's line)
// and dropped; a line that is no point is an error.
TEST_F(OriginalFolder, ContactFilePointsOffTheObjectAreNotedAndDropped) {
  // 1 from the top of a box of diagonal 2.4: dropped with a note, as peg_out_hole's file needs.
  std::ofstream(dir_ / "assets" / "points.csv") << "0.5,0,0,-1,0,0\n0,0,1.5,0,0,-1\n0,0,0.5,0,0,-1\n";
  Write(Setup(Box(), Spheres()));
  const ImportedTask imported = ImportOriginalTaskFolder(dir_.string());
  EXPECT_TRUE(imported.task.world.object.drop_surface_points_off_object);
  bool noted = false;
  for (const auto& n : imported.notes) {
    noted = noted || (n.find("setup.yaml:3:") != std::string::npos && n.find("points.csv:2: the point (0, 0, 1.5)") !=
                                                                        std::string::npos &&
                      n.find("the point is not used") != std::string::npos);
  }
  EXPECT_TRUE(noted);
  // Errors at line 2 of the CSV: a point further than the object's size from it (the file is not for this
  // object), and a line that is no point.
  for (const auto& [csv, says] : std::vector<std::pair<std::string, std::string>>{
           {"0.5,0,0,-1,0,0\n0,0,1e6,0,0,-1\n0,0,0.5,0,0,-1\n", "the point (0, 0, 1e+06) is 1e+06 outside the object's surface"},
           {"0.5,0,0,-1,0,0\n0,0,abc,0,0,-1\n", "field 3 (z) 'abc' is not a number"}}) {
    std::ofstream(dir_ / "assets" / "points.csv") << csv;
    try {
      ImportOriginalTaskFolder(dir_.string());
      ADD_FAILURE() << "no error for " << csv;
    } catch (const ConfigError& e) {
      EXPECT_EQ(fs::path(e.location().file).filename(), "points.csv");
      EXPECT_EQ(e.location().line, 2);
      EXPECT_NE(e.problem().find(says), std::string::npos) << e.what();
    }
  }
}

TEST_F(OriginalFolder, TheStartAndGoalPositionsAreKept) {
  Write(Setup(Box(), Spheres()));
  const TaskSpec t = ImportOriginalTaskFolder(dir_.string()).task;
  EXPECT_EQ(fs::path(t.start_where.file).filename(), "setup.yaml");
  EXPECT_EQ(t.start_where.line, 19);
  EXPECT_EQ(t.goal_where.line, 20);
}

TEST_F(OriginalFolder, AFolderWithoutSetupYamlIsNotOne) {
  EXPECT_FALSE(IsOriginalTaskFolder(dir_.string()));
  EXPECT_THROW(ImportOriginalTaskFolder(dir_.string()), InputError);
}

}  // namespace
}  // namespace dexplan
