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

TEST_F(SuiteTest, ASuitesSetAppliesToItsTasksAndItsIncludesOverTheirOwn) {
  Write("inner.yaml", "seeds: 1\ntasks:\n  - task: " + kConfigs + "/pushing.yaml\n"
                      "  - {task: " + kConfigs + "/pick_card.yaml, set: {object: {surface_points: 60}, "
                      "optimizer: {plugin: none_such}}}\n");
  const std::string outer = Write("outer.yaml", "include: [inner.yaml]\n"
                                                "set: {optimizer: {plugin: ceres_trajectory}}\n");
  const auto problems = ExpandSuite(outer, (dir_ / "out").string());
  ASSERT_EQ(problems.size(), 2u);
  for (const Problem& p : problems) {
    const TaskSpec task = LoadProblemTask(p);
    ASSERT_TRUE(task.optimizer) << p.id;
    EXPECT_EQ(task.optimizer->id, "ceres_trajectory") << p.id;  // the including suite's set wins
  }
  EXPECT_EQ(LoadProblemTask(problems[1]).world.object.surface_points, 60);  // the task's own set stays
  const std::string bad = Write("bad.yaml", "include: [inner.yaml]\nset: [optimizer]\n");
  EXPECT_THROW(ExpandSuite(bad, (dir_ / "out").string()), ConfigError);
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
  for (const char* name : {"env", "inhand", "all", "level3", "robots", "hard"}) {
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

TEST_F(SuiteTest, AWorkerReadsOnlyItsOwnLine) {
  // Problem 1 is on line 4; the line after it is broken, which a worker of problem 1 never reads.
  const std::string m = Write("w.jsonl", "# problems\n{\"task\": \"" + kConfigs + "/pushing.yaml\", \"seed\": 1}\n\n"
                                         "{\"task\": \"" + kConfigs + "/pushing.yaml\", \"seed\": 2, \"timeout_s\": 7}\n"
                                         "{\"task\": \"x.yaml\", \"seeed\": 1}\n");
  const Problem p = ReadManifestProblem(m, 1);
  EXPECT_EQ(p.id, "pushing/2");
  EXPECT_EQ(p.timeout_s, 7.0);
  EXPECT_EQ(p.out, (dir_ / "runs" / "pushing" / "2").string());
  try {
    ReadManifestProblem(m, 2);
    FAIL() << "no error for the broken line";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.location().line, 5) << e.what();  // the manifest's line, not the line's own first line
    EXPECT_NE(std::string(e.what()).find("seeed"), std::string::npos) << e.what();
  }
  try {
    ReadManifestProblem(m, 3);
    FAIL() << "no error past the end";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--index 3 is past the end of " + m + ", which has 3 problems (indices 0 to 2)"),
              std::string::npos)
        << e.what();
  }
}

// The message ReadManifest gives for a manifest of these lines, or "" when it reads.
std::string ManifestError(const std::string& path) {
  try {
    ReadManifest(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return std::string();
}

TEST_F(SuiteTest, ManifestIdsAreNamesThatStayInRuns) {
  const std::string task = "\"task\": \"" + kConfigs + "/pushing.yaml\"";
  fs::create_directories(dir_ / "a" / "b");
  auto line = [&](const std::string& fields) {
    const std::string m = (dir_ / "a" / "b" / "m.jsonl").string();
    std::ofstream(m) << "# one problem\n{" + task + ", " + fields + "}\n";
    return ManifestError(m);
  };
  const std::string m = (dir_ / "a" / "b" / "m.jsonl").string();
  std::string error = line("\"id\": \"../../escape\"");
  EXPECT_EQ(error.rfind(m + ":2:", 0), 0u) << error;
  EXPECT_NE(error.find("the id '../../escape' cannot be a run's name (its part '..': it starts with '.')"),
            std::string::npos)
      << error;
  EXPECT_NE(line("\"id\": \"\"").find("the id '' cannot be a run's name (it is empty)"), std::string::npos);
  EXPECT_NE(line("\"id\": \"a b\"").find("(it holds ' ')"), std::string::npos);
  EXPECT_NE(line("\"id\": \".hidden\"").find("(it starts with '.')"), std::string::npos);
  EXPECT_NE(line("\"id\": \"/etc/x\"").find("(its part '': it is empty)"), std::string::npos);
  EXPECT_NE(line("\"id\": \"" + std::string(129, 'x') + "\"").find("(it is 129 characters long)"), std::string::npos);
  EXPECT_NE(line("\"group\": \"../up\"").find("the default id '../up/1' (<group>/<seed>) cannot be a run's name"),
            std::string::npos);
  EXPECT_NE(line("\"out\": \"\"").find("'out' is empty"), std::string::npos);
  EXPECT_NE(line("\"out\": \"..\"").find("'out' .. leaves the manifest's folder"), std::string::npos);
  EXPECT_NE(line("\"out\": \"../../escape\"").find("'out' ../../escape leaves the manifest's folder"),
            std::string::npos);
  EXPECT_NE(line("\"out\": \"" + dir_.string() + "\"").find("is the manifest's folder or holds it"),
            std::string::npos);
  EXPECT_EQ(line("\"id\": \"pushing/3\""), "");
  EXPECT_EQ(ReadManifest(m)[0].out, (dir_ / "a" / "b" / "runs" / "pushing" / "3").string());
  // An absolute 'out' may be anywhere, but not shared.
  EXPECT_EQ(line("\"out\": \"" + (dir_ / "elsewhere").string() + "\""), "");
  EXPECT_EQ(ReadManifest(m)[0].out, (dir_ / "elsewhere").string());
  const std::string twice = Write("twice.jsonl", "{" + task + ", \"id\": \"a\", \"out\": \"x\"}\n{" + task +
                                                     ", \"id\": \"b\", \"out\": \"x\"}\n");
  EXPECT_NE(ManifestError(twice).find("twice.jsonl:2: the run's folder " + (dir_ / "x").string() + " is line 1's too"),
            std::string::npos)
      << ManifestError(twice);
}

TEST_F(SuiteTest, AManifestIsAFileWithProblems) {
  fs::create_directories(dir_ / "runs");
  std::ofstream(dir_ / "runs" / "manifest.jsonl") << "\n";
  const std::string folder = (dir_ / "runs").string();
  EXPECT_EQ(ManifestError(folder), folder + " is a folder, not a manifest; give the manifest file (JSONL, one "
                                            "problem per line), such as " + folder + "/manifest.jsonl");
  const std::string empty = Write("empty.jsonl", "# nothing\n\n");
  EXPECT_NE(ManifestError(empty).find("holds no problems"), std::string::npos) << ManifestError(empty);
}

TEST_F(SuiteTest, SuiteTaskNamesAreOneSafeName) {
  const std::string escape = Write("escape.yaml", "tasks:\n  - {task: " + kConfigs + "/pushing.yaml, name: ../../escape}\n");
  try {
    ExpandSuite(escape, (dir_ / "out").string());
    FAIL() << "a name with '/' expanded";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.location().line, 2) << e.what();
    EXPECT_NE(std::string(e.what()).find("the name '../../escape' cannot name the folder of the task's runs (it "
                                         "starts with '.')"),
              std::string::npos)
        << e.what();
  }
  fs::create_directories(dir_ / "my tasks");
  fs::copy_file(kConfigs + "/pushing.yaml", dir_ / "my tasks" / "push it.yaml");
  const std::string spaced = Write("spaced.yaml", "tasks:\n  - task: my tasks/push it.yaml\n");
  try {
    ExpandSuite(spaced, (dir_ / "out").string());
    FAIL() << "a name with a space expanded";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("the task's name 'push it' (from its file name)"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("give the task a 'name'"), std::string::npos) << e.what();
  }
  const std::string named = Write("named.yaml", "tasks:\n  - {task: my tasks/push it.yaml, name: push_it, seeds: 1}\n");
  const auto problems = ExpandSuite(named, (dir_ / "out").string());
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].out, (dir_ / "out" / "runs" / "push_it" / "1").string());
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
