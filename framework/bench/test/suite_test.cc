#include "dexplan/bench/suite.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dexplan/bench/runner.h"
#include "dexplan/sdk/errors.h"

namespace dexplan::bench {
namespace {

namespace fs = std::filesystem;

const std::string kConfigs = std::string(DEXPLAN_SOURCE_DIR) + "/configs";

class SuiteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dexplan_suite_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
};

TEST_F(SuiteTest, ExpandsTasksTimesSeedsWithOverrides) {
  const std::string suite = Write("s.yaml", "seeds: 3\ntime_budget_s: 2\ntasks:\n"
                                            "  - task: " + kConfigs + "/pushing.yaml\n"
                                            "  - {task: " + kConfigs + "/pick_card.yaml, name: card, seeds: 2, first_seed: 10,"
                                            " time_budget_s: 4, goal_threshold: 0.2}\n");
  const auto problems = ExpandSuite(suite, (dir_ / "out").string());
  ASSERT_EQ(problems.size(), 5u);
  EXPECT_EQ(problems[0].id, "pushing/1");
  EXPECT_EQ(problems[2].id, "pushing/3");
  EXPECT_EQ(problems[0].group, "pushing");
  EXPECT_EQ(*problems[0].time_budget_s, 2.0);
  EXPECT_EQ(problems[3].id, "card/10");
  EXPECT_EQ(problems[4].seed, 11u);
  EXPECT_EQ(*problems[4].time_budget_s, 4.0);
  EXPECT_EQ(*problems[4].goal_threshold, 0.2);
  EXPECT_EQ(problems[4].out, (dir_ / "out" / "runs" / "card" / "11").string());

  ExpandOptions options;
  options.seeds = 1;
  options.time_budget_s = 0.5;
  const auto fewer = ExpandSuite(suite, (dir_ / "out").string(), options);
  ASSERT_EQ(fewer.size(), 2u);
  EXPECT_EQ(*fewer[1].time_budget_s, 0.5);

  const TaskSpec task = LoadProblemTask(problems[4]);
  EXPECT_EQ(task.search.seed, 11u);
  EXPECT_EQ(task.search.time_budget_s, 4.0);
  EXPECT_EQ(task.search.rrt.goal_threshold, 0.2);
}

TEST_F(SuiteTest, RandomOrientationsAreDrawnPerSeedAndReproducible) {
  const std::string suite = Write("s.yaml", "seeds: 3\ntasks:\n  - {task: " + kConfigs +
                                                "/inhand_4_fingers.yaml, random: {orientations: so3}, goal_threshold_deg: 5}\n");
  const auto a = ExpandSuite(suite, (dir_ / "out").string());
  const auto b = ExpandSuite(suite, (dir_ / "out").string());
  ASSERT_EQ(a.size(), 3u);
  Problem plain;
  plain.task = kConfigs + "/inhand_4_fingers.yaml";
  const TaskSpec base = LoadProblemTask(plain);
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_TRUE(a[k].start && a[k].goal);
    EXPECT_TRUE(a[k].start->orientation.isApprox(b[k].start->orientation));
    EXPECT_FALSE(a[k].start->orientation.isApprox(a[k].goal->orientation, 1e-3));
    EXPECT_TRUE(a[k].start->position.isApprox(base.start.position));
    EXPECT_NEAR(*a[k].goal_threshold, base.search.rrt.motion.rotation_weight * 5.0 * M_PI / 180.0, 1e-12);
  }
  EXPECT_FALSE(a[0].start->orientation.isApprox(a[1].start->orientation, 1e-3));
}

TEST_F(SuiteTest, ManifestRoundTripKeepsEveryField) {
  const std::string suite = Write("s.yaml", "seeds: 2\ntasks:\n  - {task: " + kConfigs +
                                                "/inhand_4_fingers.yaml, random: {orientations: so3}, timeout_s: 9,"
                                                " set: {object: {surface_points: 60}}}\n");
  const auto problems = ExpandSuite(suite, (dir_ / "out").string());
  const std::string manifest = (dir_ / "out" / "manifest.jsonl").string();
  fs::create_directories(dir_ / "out");
  WriteManifest(manifest, problems);
  const auto back = ReadManifest(manifest);
  ASSERT_EQ(back.size(), problems.size());
  for (std::size_t k = 0; k < back.size(); ++k) {
    EXPECT_EQ(back[k].id, problems[k].id);
    EXPECT_EQ(back[k].task, problems[k].task);
    EXPECT_EQ(back[k].seed, problems[k].seed);
    EXPECT_EQ(back[k].out, problems[k].out);
    EXPECT_EQ(back[k].timeout_s, 9.0);
    EXPECT_TRUE(back[k].start->orientation.isApprox(problems[k].start->orientation, 1e-12));
    EXPECT_EQ(back[k].set, problems[k].set);
  }
  EXPECT_EQ(LoadProblemTask(back[0]).world.object.surface_points, 60);
}

TEST_F(SuiteTest, SettingsReplaceShapesAndResolvePathsAgainstTheSuite) {
  fs::create_directories(dir_ / "assets");
  // A null removes the task file's shape key; a relative path is relative to the suite file.
  Write("assets/points.csv", "0.5, 0, 0, -1, 0, 0\n-0.5, 0, 0, 1, 0, 0\n0, 0.5, 0, 0, -1, 0\n");
  const std::string suite = Write("s.yaml", "seeds: 1\ntasks:\n  - task: " + kConfigs + "/inhand_4_fingers.yaml\n"
                                            "    set: {object: {box: null, ellipsoid: {semi_axes: [0.5, 0.5, 0.5]}, surface_points_file: assets/points.csv}}\n");
  const auto problems = ExpandSuite(suite, (dir_ / "out").string());
  const TaskSpec task = LoadProblemTask(problems[0]);
  EXPECT_EQ(task.world.object.geometry.kind, Geometry::Kind::kEllipsoid);
  EXPECT_EQ(fs::path(task.world.object.surface_points_file), fs::canonical(dir_ / "assets" / "points.csv"));
}

TEST_F(SuiteTest, BadSuitesSayWhereAndWhat) {
  const std::string typo = Write("typo.yaml", "seeds: 2\ntasks:\n  - {task: " + kConfigs + "/pushing.yaml, sedes: 3}\n");
  try {
    ExpandSuite(typo, (dir_ / "out").string());
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("typo.yaml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("seeds"), std::string::npos) << e.what();
  }
  const std::string missing = Write("missing.yaml", "tasks:\n  - task: nowhere.yaml\n");
  EXPECT_THROW(ExpandSuite(missing, (dir_ / "out").string()), ConfigError);
  const std::string twice = Write("twice.yaml", "tasks:\n  - task: " + kConfigs + "/pushing.yaml\n  - task: " + kConfigs +
                                                "/pushing.yaml\n");
  EXPECT_THROW(ExpandSuite(twice, (dir_ / "out").string()), ConfigError);
  const std::string loop = Write("loop.yaml", "include: [loop.yaml]\n");
  EXPECT_THROW(ExpandSuite(loop, (dir_ / "out").string()), InputError);
  EXPECT_THROW(ExpandSuite((dir_ / "none.yaml").string(), (dir_ / "out").string()), InputError);
}

TEST_F(SuiteTest, ProjectSuitesExpand) {
  // The suites in configs/suites that need only the repository.
  for (const char* name : {"env", "inhand", "all"}) {
    const auto problems = ExpandSuite(kConfigs + "/suites/" + name + ".yaml", (dir_ / "out").string());
    EXPECT_GE(problems.size(), 20u * 6) << name;
    for (const auto& p : problems) EXPECT_NO_THROW(LoadProblemTask(p)) << p.id;
  }
}

TEST_F(SuiteTest, ManifestErrorsNameTheLine) {
  const std::string bad = Write("m.jsonl", "{\"task\": \"" + kConfigs + "/pushing.yaml\", \"seed\": 1}\n\n"
                                           "{\"task\": \"" + kConfigs + "/pushing.yaml\", \"seed\": 1}\n");
  try {
    ReadManifest(bad);
    FAIL() << "expected an error for the duplicate id";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m.jsonl:3"), std::string::npos) << e.what();
  }
  const std::string typo = Write("t.jsonl", "{\"task\": \"x.yaml\", \"seeed\": 1}\n");
  EXPECT_THROW(ReadManifest(typo), ConfigError);
}

TEST(ShardIndices, SplitsEveryNth) {
  EXPECT_EQ(ShardIndices(7, "0/3"), (std::vector<std::size_t>{0, 3, 6}));
  EXPECT_EQ(ShardIndices(7, "2/3"), (std::vector<std::size_t>{2, 5}));
  EXPECT_EQ(ShardIndices(2, "3/4"), (std::vector<std::size_t>{}));
  EXPECT_THROW(ShardIndices(7, "3/3"), InputError);
  EXPECT_THROW(ShardIndices(7, "1"), InputError);
  EXPECT_THROW(ShardIndices(7, "a/b"), InputError);
}

}  // namespace
}  // namespace dexplan::bench
