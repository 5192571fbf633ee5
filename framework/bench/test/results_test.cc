#include "dexplan/bench/results.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dexplan/sdk/errors.h"

namespace dexplan::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

RunRecord FullRecord() {
  RunRecord r;
  r.id = "box/7";
  r.group = "box";
  r.task = "/tasks/box.yaml";
  r.seed = 18446744073709551615ull;  // the largest seed must survive the trip
  r.status = RunStatus::kCrash;
  r.exit_code = -11;
  r.signal = 11;
  r.time_to_first_plan_s = 0.125;
  r.total_time_s = 2.5;
  r.wall_time_s = 3.25;
  r.time_budget_s = 10.0;
  r.steps = 42;
  r.relocations = 3;
  r.environment_contact_changes = 5;
  r.reward = -1.5;
  r.peak_memory_mib = 123.4;
  r.dexplan_version = "0.1.0";
  r.sdk_version = "1.0.0";
  r.plugins = "robot free_spheres 1.0.0, mechanics quasistatic 0.1.0";
  r.out = "/out/box/7";
  r.message = "killed by signal 11 \"SIGSEGV\"\n";
  return r;
}

void ExpectSame(const RunRecord& a, const RunRecord& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.group, b.group);
  EXPECT_EQ(a.task, b.task);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.exit_code, b.exit_code);
  EXPECT_EQ(a.signal, b.signal);
  EXPECT_EQ(a.time_to_first_plan_s, b.time_to_first_plan_s);
  EXPECT_EQ(a.total_time_s, b.total_time_s);
  EXPECT_EQ(a.wall_time_s, b.wall_time_s);
  EXPECT_EQ(a.time_budget_s, b.time_budget_s);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.relocations, b.relocations);
  EXPECT_EQ(a.environment_contact_changes, b.environment_contact_changes);
  EXPECT_EQ(a.reward, b.reward);
  EXPECT_EQ(a.peak_memory_mib, b.peak_memory_mib);
  EXPECT_EQ(a.dexplan_version, b.dexplan_version);
  EXPECT_EQ(a.sdk_version, b.sdk_version);
  EXPECT_EQ(a.plugins, b.plugins);
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(a.message, b.message);
}

std::string ErrorOf(const json& j, const std::string& where = "results.jsonl:3") {
  try {
    RunRecordFromJson(j, where);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

json Minimal() {
  return {{"id", "a/1"}, {"group", "a"}, {"task", "/t/a.yaml"}, {"seed", 1}, {"status", "no_plan"}};
}

// A folder under the temporary directory, unique to the process and test, removed afterwards.
class ResultFiles : public testing::Test {
 protected:
  ResultFiles() {
    dir_ = fs::temp_directory_path() / ("dexplan_results_test_" + std::to_string(getpid()) + "_" +
                                        testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~ResultFiles() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string Write(const fs::path& relative, const std::string& text) {
    const fs::path file = dir_ / relative;
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file.string();
  }
  std::string ReadError(const std::string& path) {
    try {
      ReadRunRecords(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST(RunStatus, NamesRoundTrip) {
  for (RunStatus s : {RunStatus::kFound, RunStatus::kNoPlan, RunStatus::kInvalidInput, RunStatus::kPluginError,
                      RunStatus::kCrash, RunStatus::kTimeout}) {
    EXPECT_EQ(RunStatusFromName(RunStatusName(s)), s) << RunStatusName(s);
  }
  EXPECT_STREQ(RunStatusName(RunStatus::kNoPlan), "no_plan");
  EXPECT_STREQ(RunStatusName(RunStatus::kPluginError), "plugin_error");
  try {
    RunStatusFromName("solved");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'solved'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no_plan"), std::string::npos) << e.what();
  }
}

TEST(RunRecord, JsonHasEveryFieldByItsKey) {
  const json j = RunRecordToJson(FullRecord());
  const std::vector<std::string> keys = {"id", "group", "task", "seed", "status", "exit_code", "signal",
                                         "time_to_first_plan_s", "total_time_s", "wall_time_s", "time_budget_s",
                                         "steps", "relocations", "environment_contact_changes", "reward",
                                         "peak_memory_mib", "dexplan_version", "sdk_version", "plugins", "out",
                                         "message"};
  EXPECT_EQ(j.size(), keys.size());
  for (const auto& k : keys) EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["status"], "crash");
  EXPECT_EQ(j["seed"].get<std::uint64_t>(), 18446744073709551615ull);
  EXPECT_EQ(j["time_to_first_plan_s"].get<double>(), 0.125);
  EXPECT_EQ(j["signal"], 11);
}

TEST(RunRecord, FullRecordRoundTrips) {
  const RunRecord r = FullRecord();
  ExpectSame(RunRecordFromJson(RunRecordToJson(r), "x"), r);
  const std::string line = RunRecordLine(r);
  EXPECT_EQ(line.find('\n'), std::string::npos) << line;  // the message's newline is escaped
  ExpectSame(RunRecordFromJson(json::parse(line), "x"), r);
}

TEST(RunRecord, MinimalRecordGetsTheDefaults) {
  const RunRecord r = RunRecordFromJson(Minimal(), "other.jsonl:1");
  RunRecord expected;
  expected.id = "a/1";
  expected.group = "a";
  expected.task = "/t/a.yaml";
  expected.seed = 1;
  expected.status = RunStatus::kNoPlan;
  ExpectSame(r, expected);
  EXPECT_FALSE(r.time_to_first_plan_s.has_value());
  // And written back, the absent time is null.
  EXPECT_TRUE(RunRecordToJson(r)["time_to_first_plan_s"].is_null());
}

TEST(RunRecord, NonFiniteNumbersBecomeNullAndReadBackAsDefaults) {
  RunRecord r = FullRecord();
  r.reward = std::numeric_limits<double>::quiet_NaN();
  r.total_time_s = std::numeric_limits<double>::infinity();
  r.time_to_first_plan_s = std::numeric_limits<double>::quiet_NaN();
  const std::string line = RunRecordLine(r);
  EXPECT_EQ(line.find("nan"), std::string::npos) << line;
  EXPECT_EQ(line.find("inf"), std::string::npos) << line;
  const json j = json::parse(line);  // valid JSON
  EXPECT_TRUE(j["reward"].is_null());
  EXPECT_TRUE(j["total_time_s"].is_null());
  EXPECT_TRUE(j["time_to_first_plan_s"].is_null());
  const RunRecord back = RunRecordFromJson(j, "x");
  EXPECT_EQ(back.reward, 0.0);
  EXPECT_EQ(back.total_time_s, 0.0);
  EXPECT_FALSE(back.time_to_first_plan_s.has_value());
  EXPECT_EQ(back.peak_memory_mib, 123.4);
}

TEST(RunRecord, IntegersWrittenAsWholeFloatsAreAccepted) {
  json j = Minimal();
  j["steps"] = 12.0;
  j["seed"] = 3.0;
  const RunRecord r = RunRecordFromJson(j, "x");
  EXPECT_EQ(r.steps, 12);
  EXPECT_EQ(r.seed, 3u);
}

TEST(RunRecord, ErrorsNameTheFileLineAndField) {
  json j = Minimal();
  j["seed"] = -1;
  EXPECT_EQ(ErrorOf(j), "results.jsonl:3: field 'seed' must be a non-negative integer");
  j["seed"] = "7";
  EXPECT_EQ(ErrorOf(j), "results.jsonl:3: field 'seed' must be a non-negative integer");
  j["seed"] = 1.5;
  EXPECT_EQ(ErrorOf(j), "results.jsonl:3: field 'seed' must be a non-negative integer");

  j = Minimal();
  j.erase("group");
  EXPECT_EQ(ErrorOf(j).rfind("results.jsonl:3: field 'group' is missing", 0), 0u) << ErrorOf(j);

  j = Minimal();
  j["status"] = "solved";
  EXPECT_EQ(ErrorOf(j).rfind("results.jsonl:3: field 'status' is 'solved'; expected one of found", 0), 0u)
      << ErrorOf(j);

  j = Minimal();
  j["steps"] = "many";
  EXPECT_EQ(ErrorOf(j), "results.jsonl:3: field 'steps' must be an integer");
  j["steps"] = 2.5;
  EXPECT_EQ(ErrorOf(j), "results.jsonl:3: field 'steps' must be an integer");
  j["steps"] = 1e12;
  EXPECT_EQ(ErrorOf(j), "results.jsonl:3: field 'steps' must be an integer");

  j = Minimal();
  j["reward"] = "high";
  EXPECT_EQ(ErrorOf(j), "results.jsonl:3: field 'reward' must be a number or null");
  j = Minimal();
  j["id"] = 5;
  EXPECT_EQ(ErrorOf(j), "results.jsonl:3: field 'id' must be a string");
  j = Minimal();
  j["message"] = json::array();
  EXPECT_EQ(ErrorOf(j), "results.jsonl:3: field 'message' must be a string");

  EXPECT_EQ(ErrorOf(json::array({1, 2})).rfind("results.jsonl:3: a run record must be a JSON object", 0), 0u);
}

TEST(RunRecord, UnknownFieldsAreIgnored) {
  json j = Minimal();
  j["planner"] = "someone else's";
  EXPECT_EQ(RunRecordFromJson(j, "x").id, "a/1");
}

TEST_F(ResultFiles, ReadsJsonLinesSkippingBlankOnes) {
  RunRecord a = FullRecord(), b = FullRecord();
  b.id = "box/8";
  b.seed = 8;
  b.status = RunStatus::kFound;
  const std::string file = Write("results.jsonl", RunRecordLine(a) + "\n\n   \r\n" + RunRecordLine(b) + "\r\n");
  const std::vector<RunRecord> records = ReadRunRecords(file);
  ASSERT_EQ(records.size(), 2u);
  ExpectSame(records[0], a);
  ExpectSame(records[1], b);
  EXPECT_TRUE(ReadRunRecords(Write("empty.jsonl", "")).empty());
}

TEST_F(ResultFiles, MalformedLinesGiveFileAndLine) {
  const std::string good = RunRecordLine(FullRecord());
  const std::string bad_json = Write("bad.jsonl", good + "\n\n{\"id\": \"x\",\n" + good + "\n");
  const std::string error = ReadError(bad_json);
  EXPECT_EQ(error.rfind(bad_json + ":3:12: not valid JSON: syntax error", 0), 0u) << error;
  EXPECT_EQ(error.find("json.exception"), std::string::npos) << error;

  json j = Minimal();
  j["seed"] = -4;
  const std::string bad_field = Write("results.jsonl", good + "\n" + good + "\n" + j.dump() + "\n");
  EXPECT_EQ(ReadError(bad_field), bad_field + ":3: field 'seed' must be a non-negative integer");

  // Two records on one line are not one record.
  const std::string two = Write("two.jsonl", good + " " + good + "\n");
  EXPECT_EQ(ReadError(two).rfind(two + ":1:" + std::to_string(good.size() + 2) + ": not valid JSON", 0), 0u)
      << ReadError(two);
}

TEST_F(ResultFiles, ReadsEveryResultJsonBelowAFolderInPathOrder) {
  RunRecord r = FullRecord();
  auto record = [&](const std::string& id) {
    r.id = id;
    return r;
  };
  Write("b/result.json", RunRecordLine(record("b")) + "\n");
  Write("a/2/result.json", RunRecordToJson(record("a/2")).dump(2));  // pretty, no newline
  Write("a/1/result.json", RunRecordLine(record("a/1")));
  Write("a/1/plan.json", "{not a result}");
  Write("c/results.json", "{not a result either}");
  Write("result.json.tmp", "{}");
  const std::vector<RunRecord> records = ReadRunRecords(dir_.string());
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0].id, "a/1");
  EXPECT_EQ(records[1].id, "a/2");
  EXPECT_EQ(records[2].id, "b");
  ExpectSame(records[1], record("a/2"));
}

TEST_F(ResultFiles, BadResultJsonIsNamed) {
  Write("a/result.json", RunRecordLine(FullRecord()) + "\n");
  const std::string bad = Write("b/result.json", "{\n  \"id\": \"b\",\n  \"group\": oops\n}\n");
  const std::string error = ReadError(dir_.string());
  EXPECT_EQ(error.rfind(bad + ":3:12: not valid JSON: syntax error", 0), 0u) << error;

  json j = Minimal();
  j.erase("task");
  Write("b/result.json", j.dump(2) + "\n");
  EXPECT_EQ(ReadError(dir_.string()).rfind(bad + ": field 'task' is missing", 0), 0u) << ReadError(dir_.string());
}

TEST_F(ResultFiles, MissingPathIsAnInputError) {
  const std::string missing = (dir_ / "nowhere.jsonl").string();
  const std::string error = ReadError(missing);
  EXPECT_EQ(error.rfind(missing + " does not exist", 0), 0u) << error;
  EXPECT_TRUE(ReadRunRecords((dir_ / "").string()).empty());  // an empty folder has no records
}

}  // namespace
}  // namespace dexplan::bench
