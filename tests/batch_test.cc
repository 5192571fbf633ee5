// dexplan bench and dexplan batch, run as a user runs them: each problem in a worker process of its own (a crash or a
// hang is recorded and the rest go on), results that exist are not run again, and a manifest spread over GNU
// parallel merges into the same results as one process running it all.
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command_util.h"

namespace {

namespace fs = std::filesystem;
using namespace dexplan_test;
using nlohmann::json;

const std::string kConfigs = DEXPLAN_CONFIGS_DIR;

std::vector<json> JsonLines(const std::string& text) {
  std::vector<json> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.front() == '{') lines.push_back(json::parse(line));
  }
  return lines;
}

json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

void WriteFile(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// Problems that end by their iteration limits long before their budgets, so their plans depend on the seed only.
std::string Manifest(const std::string& runs) {
  std::ostringstream m;
  m << "# a comment line\n";
  m << R"({"task": ")" << kConfigs << R"(/pushing.yaml", "seed": 1, "time_budget_s": 60, "out": ")" << runs << "/a\"}\n";
  m << R"({"task": ")" << kConfigs << R"(/pushing.yaml", "seed": 2, "time_budget_s": 60, "out": ")" << runs << "/b\"}\n";
  m << R"({"task": ")" << kConfigs << R"(/pick_card.yaml", "seed": 1, "time_budget_s": 60, "out": ")" << runs << "/c\"}\n";
  m << R"({"id": "turn", "task": ")" << kConfigs
    << R"(/inhand_4_fingers.yaml", "seed": 3, "time_budget_s": 60, "goal": [0, 0, 0, 0, 0, 0.7071068, 0.7071068], "out": ")"
    << runs << "/d\"}\n";
  return m.str();
}

// The fields of a result that the seed decides (not the timings).
std::map<std::string, json> Outcomes(const std::vector<json>& records) {
  std::map<std::string, json> out;
  for (const json& r : records) {
    out[r.at("id").get<std::string>()] = {r.at("status"), r.at("steps"), r.at("relocations"),
                                          r.at("environment_contact_changes"), r.at("reward")};
  }
  return out;
}

TEST(Batch, GnuParallelShardsMergeIntoTheSameResultsAsOneProcess) {
  if (RunShell("parallel --version").status != 0) {
    GTEST_SKIP() << "GNU parallel is not installed (setup.sh installs the Debian package 'parallel')";
  }
  TempDir dir("dexplan_batch_");
  WriteFile(dir.path() / "one.jsonl", Manifest("one"));
  WriteFile(dir.path() / "spread.jsonl", Manifest("spread"));

  const CommandResult single = Dexplan("batch " + Quote(dir.path() / "one.jsonl"));
  ASSERT_EQ(single.status, 0) << single.output;
  const auto single_lines = JsonLines(single.output);
  ASSERT_EQ(single_lines.size(), 4u) << single.output;

  const CommandResult spread =
      RunShell("parallel -j2 " + std::string(DEXPLAN_EXE) + " batch " + Quote(dir.path() / "spread.jsonl") +
          " --index {} ::: 0 1 2 3");
  ASSERT_EQ(spread.status, 0) << spread.output;
  EXPECT_EQ(JsonLines(spread.output).size(), 4u) << spread.output;

  // Merged from the output folders, as examples/batch does.
  const CommandResult report =
      Dexplan("bench --report " + Quote(dir.path() / "spread") + " --out " + Quote(dir.path() / "report"));
  ASSERT_EQ(report.status, 0) << report.output;
  std::vector<json> merged;
  for (const auto& entry : fs::recursive_directory_iterator(dir.path() / "spread")) {
    if (entry.path().filename() == "result.json") merged.push_back(ReadJson(entry.path()));
  }
  ASSERT_EQ(merged.size(), 4u);
  const auto expected = Outcomes(single_lines);
  EXPECT_EQ(Outcomes(merged), expected);
  for (const auto& [id, outcome] : expected) EXPECT_EQ(outcome[0], "found") << id;
  const json summary = ReadJson(dir.path() / "report" / "report.json");
  EXPECT_EQ(summary.at("all").at("runs"), 4);
  EXPECT_EQ(summary.at("all").at("found"), 4);
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "report" / "success.svg"));
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "spread" / "d" / "plan.json"));

  // Shards split the manifest the same way: 0/2 and 1/2 together are every problem once.
  const CommandResult s0 = Dexplan("batch " + Quote(dir.path() / "one.jsonl") + " --shard 0/2");
  const CommandResult s1 = Dexplan("batch " + Quote(dir.path() / "one.jsonl") + " --shard 1/2");
  ASSERT_EQ(s0.status, 0) << s0.output;
  auto both = JsonLines(s0.output);
  for (const auto& line : JsonLines(s1.output)) both.push_back(line);
  EXPECT_EQ(Outcomes(both), expected);
}

TEST(Batch, ACrashOrAHangIsRecordedAndTheRestGoOn) {
  TempDir dir("dexplan_batch_");
  const std::string plugins = std::string(DEXPLAN_BAD_PLUGIN_DIR) + "/crashing_mechanics";
  std::ifstream in(kConfigs + "/pushing.yaml");
  std::stringstream pushing;
  pushing << in.rdbuf();
  for (const char* id : {"crashing_mechanics", "hanging_mechanics"}) {
    std::string text = pushing.str();
    const std::string from = "mechanics: {plugin: quasidynamic}";
    ASSERT_NE(text.find(from), std::string::npos) << "configs/pushing.yaml changed; update this test";
    text.replace(text.find(from), from.size(), std::string("mechanics: {plugin: ") + id + "}");
    WriteFile(dir.path() / (std::string(id) + ".yaml"), "plugin_paths: [" + plugins + "]\n" + text);
  }
  std::ostringstream m;
  m << R"({"id": "crash", "task": "crashing_mechanics.yaml", "seed": 1})" << "\n";
  m << R"({"id": "hang", "task": "hanging_mechanics.yaml", "seed": 1, "timeout_s": 2})" << "\n";
  m << R"({"id": "fine", "task": ")" << kConfigs << R"(/pushing.yaml", "seed": 1, "time_budget_s": 60})" << "\n";
  m << R"({"id": "typo", "task": "nowhere.yaml", "seed": 1})" << "\n";
  WriteFile(dir.path() / "m.jsonl", m.str());

  const CommandResult r = Dexplan("batch " + Quote(dir.path() / "m.jsonl") + " --jobs 2");
  ASSERT_EQ(r.status, 0) << r.output;
  std::map<std::string, json> by_id;
  for (const json& line : JsonLines(r.output)) by_id[line.at("id").get<std::string>()] = line;
  ASSERT_EQ(by_id.size(), 4u) << r.output;
  EXPECT_EQ(by_id["crash"]["status"], "crash") << by_id["crash"].dump();
  // A segfault; under AddressSanitizer (abort_on_error) its report ends in an abort instead.
  const int signal = by_id["crash"]["signal"].get<int>();
  EXPECT_TRUE(signal == SIGSEGV || signal == SIGABRT) << "signal " << signal;
  EXPECT_EQ(by_id["hang"]["status"], "timeout") << by_id["hang"].dump();
  EXPECT_EQ(by_id["hang"]["signal"], SIGKILL);
  EXPECT_EQ(by_id["fine"]["status"], "found") << by_id["fine"].dump();
  EXPECT_EQ(by_id["typo"]["status"], "invalid_input") << by_id["typo"].dump();
  EXPECT_NE(by_id["typo"]["message"].get<std::string>().find("nowhere.yaml"), std::string::npos);
  // The default output folders are runs/<id> beside the manifest, each with its result.
  EXPECT_EQ(ReadJson(dir.path() / "runs" / "crash" / "result.json")["status"], "crash");
  EXPECT_NE(r.output.find("4 problems: 1 crash, 1 found, 1 invalid_input, 1 timeout"), std::string::npos) << r.output;

  // A resubmission runs nothing again: the stored results come back as they were.
  const CommandResult again = Dexplan("batch " + Quote(dir.path() / "m.jsonl") + " --jobs 2");
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_LT(again.seconds, 1.5) << "the hanging problem ran again";
  std::map<std::string, json> stored;
  for (const json& line : JsonLines(again.output)) stored[line.at("id").get<std::string>()] = line;
  EXPECT_EQ(stored, by_id);
}

TEST(Bench, RunsASuiteReportsAndResumes) {
  TempDir dir("dexplan_bench_");
  WriteFile(dir.path() / "small.yaml", "seeds: 2\ntime_budget_s: 60\ntasks:\n  - task: " + kConfigs +
                                           "/pushing.yaml\n  - {task: " + kConfigs +
                                           "/inhand_4_fingers.yaml, name: turn, random: {orientations: so3},"
                                           " goal_threshold_deg: 10}\n");
  const fs::path out = dir.path() / "out";
  const CommandResult r = Dexplan("bench " + Quote(dir.path() / "small.yaml") + " --jobs 2 --out " + Quote(out));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("[4/4]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| pushing | 2 |"), std::string::npos) << r.output;
  for (const char* f : {"manifest.jsonl", "results.jsonl", "report.md", "report.json", "success.svg"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  std::ifstream results(out / "results.jsonl");
  std::stringstream text;
  text << results.rdbuf();
  const auto lines = JsonLines(text.str());
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[2]["id"], "turn/1");
  EXPECT_GT(lines[0]["peak_memory_mib"].get<double>(), 1.0);

  // Run again into the same folder: every run is done before.
  const CommandResult again = Dexplan("bench " + Quote(dir.path() / "small.yaml") + " --out " + Quote(out));
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("(done before)"), std::string::npos) << again.output;
  // Other options into the same folder are refused.
  const CommandResult other =
      Dexplan("bench " + Quote(dir.path() / "small.yaml") + " --seeds 3 --out " + Quote(out));
  EXPECT_EQ(other.status, 2) << other.output;
  EXPECT_NE(other.output.find("holds another benchmark"), std::string::npos) << other.output;

  // A comparison with itself: no change anywhere.
  const CommandResult compare =
      Dexplan("bench --report " + Quote(out / "results.jsonl") + " --compare " + Quote(out / "results.jsonl") +
              " --out " + Quote(dir.path() / "cmp"));
  ASSERT_EQ(compare.status, 0) << compare.output;
  EXPECT_NE(compare.output.find("1.00"), std::string::npos) << compare.output;
}

TEST(Bench, WritesAManifestForBatch) {
  TempDir dir("dexplan_bench_");
  const CommandResult r = Dexplan("bench " + Quote(fs::path(kConfigs) / "suites" / "env.yaml") + " --seeds 2 --out " +
                                  Quote(dir.path() / "out") + " --write-manifest " + Quote(dir.path() / "env.jsonl"));
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir.path() / "env.jsonl");
  std::stringstream text;
  text << in.rdbuf();
  const auto lines = JsonLines(text.str());
  EXPECT_EQ(lines.size(), 14u);
  EXPECT_EQ(lines[1]["id"], "pick_card/2");
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "runs"));
}

TEST(Batch, IdsThatWouldEscapeTheirFolderAreRefusedAndNothingIsWritten) {
  TempDir dir("dexplan_batch_");
  fs::create_directories(dir.path() / "a" / "b");
  const fs::path manifest = dir.path() / "a" / "b" / "m.jsonl";
  const std::string task = kConfigs + "/pushing.yaml";
  WriteFile(manifest, R"({"id": "../../escape", "task": ")" + task + R"(", "seed": 1})" "\n");
  CommandResult r = Dexplan("batch " + Quote(manifest));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(manifest.string() + ":1:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the id '../../escape' cannot be a run's name"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "a" / "escape"));
  EXPECT_FALSE(fs::exists(dir.path() / "a" / "b" / "runs"));

  WriteFile(manifest, R"({"id": "", "task": ")" + task + R"(", "seed": 1})" "\n");
  r = Dexplan("batch " + Quote(manifest));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("the id '' cannot be a run's name (it is empty)"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "a" / "b" / "runs"));
}

TEST(Batch, AFolderOrAnEmptyShardIsAnInputError) {
  TempDir dir("dexplan_batch_");
  CommandResult r = Dexplan("batch " + Quote(dir.path()));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(dir.path().string() + " is a folder, not a manifest"), std::string::npos) << r.output;
  WriteFile(dir.path() / "m.jsonl", R"({"task": ")" + kConfigs + R"(/pushing.yaml", "seed": 1})" "\n");
  r = Dexplan("batch " + Quote(dir.path() / "m.jsonl") + " --shard ''");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--shard is empty"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "runs"));
}

TEST(Bench, ATaskNameThatWouldEscapeOutIsRefused) {
  TempDir dir("dexplan_bench_");
  fs::create_directories(dir.path() / "x" / "y");
  WriteFile(dir.path() / "s.yaml", "seeds: 1\ntasks:\n  - {task: " + kConfigs + "/pushing.yaml, name: ../../escape}\n");
  const fs::path out = dir.path() / "x" / "y" / "out";
  const CommandResult r = Dexplan("bench " + Quote(dir.path() / "s.yaml") + " --out " + Quote(out));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find((dir.path() / "s.yaml").string() + ":3:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the name '../../escape' cannot name the folder of the task's runs"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir.path() / "x" / "escape"));
}

TEST(Bench, OptionsAreCheckedBeforeAnythingIsWritten) {
  TempDir dir("dexplan_bench_");
  WriteFile(dir.path() / "s.yaml", "seeds: 1\ntasks:\n  - task: " + kConfigs + "/pushing.yaml\n");
  const fs::path out = dir.path() / "out";
  const std::string bench = "bench " + Quote(dir.path() / "s.yaml") + " --out " + Quote(out) + " ";
  const std::map<std::string, std::string> expected = {
      {"--time-budget 0", "--time-budget 0 is out of range; give seconds in [0.001, 1e+06]"},
      {"--time-budget nan", "--time-budget 'nan' is not a number of seconds"},
      {"--timeout nan", "--timeout 'nan' is not a number of seconds; give seconds in [1, 1e+07]"},
      {"--timeout -1", "--timeout -1 is out of range; give seconds in [1, 1e+07]"},
      {"--time-budget 0 --write-manifest " + Quote(dir.path() / "m.jsonl"), "--time-budget 0 is out of range"},
  };
  for (const auto& [options, message] : expected) {
    const CommandResult r = Dexplan(bench + options);
    EXPECT_EQ(r.status, 2) << options << "\n" << r.output;
    EXPECT_EQ(r.output.rfind("dexplan: input error: " + message, 0), 0u) << options << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << options;
    EXPECT_FALSE(fs::exists(dir.path() / "m.jsonl")) << options;
  }
  WriteFile(dir.path() / "a_file", "x");
  const CommandResult r = Dexplan("bench " + Quote(dir.path() / "s.yaml") + " --out " + Quote(dir.path() / "a_file"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("a_file is a file, not a folder; give --out a folder"), std::string::npos) << r.output;
}

// plan.json, output.csv (and plan.html) are one set: when one cannot be written, none is.
TEST(PlanFiles, WhenOneFileCannotBeWrittenNoneIs) {
  TempDir dir("dexplan_plan_files_");
  const fs::path out = dir.path() / "out";
  fs::create_directories(out / "output.csv" / "in_the_way");
  const CommandResult r = Dexplan("plan " + kConfigs + "/pushing.yaml -q --out " + Quote(out));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("dexplan: input error: cannot write " + (out / "output.csv").string() + ": Is a directory"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out / "plan.json"));
  EXPECT_FALSE(fs::exists(out / "plan.html"));
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1) << "files were left in " << out;

  // The same in a batch worker: the run is invalid input, and no plan.json is left.
  const fs::path runs = dir.path() / "run";
  fs::create_directories(runs / "plan.json" / "in_the_way");
  WriteFile(dir.path() / "m.jsonl", R"({"task": ")" + kConfigs + R"(/pushing.yaml", "seed": 1, "out": "run"})" "\n");
  const CommandResult b = Dexplan("batch " + Quote(dir.path() / "m.jsonl"));
  ASSERT_EQ(b.status, 0) << b.output;
  const auto lines = JsonLines(b.output);
  ASSERT_EQ(lines.size(), 1u) << b.output;
  EXPECT_EQ(lines[0]["status"], "invalid_input") << b.output;
  EXPECT_FALSE(fs::exists(runs / "output.csv"));
  EXPECT_TRUE(fs::is_regular_file(runs / "result.json"));
}

}  // namespace
