#include "dexplan/bench/results.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "dexplan/plan/plan_json.h"
#include "dexplan/sdk/errors.h"

namespace dexplan::bench {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kStatusNames = "found, no_plan, invalid_input, plugin_error, crash, timeout";
constexpr const char* kRequired = "id, group, task, seed and status";

// A double as JSON: NaN and infinities have no JSON form, so they are written as null (and read back as the default).
json Number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string Prefix(const std::string& where) { return where.empty() ? std::string() : where + ": "; }

[[noreturn]] void Fail(const std::string& where, const char* key, const std::string& problem) {
  throw InputError(Prefix(where) + "field '" + key + "' " + problem);
}

// An integral number, also when written as 3.0 (as some other planners' tools do).
bool IntegralValue(const json& j, long double& out) {
  if (j.is_number_unsigned()) {
    out = static_cast<long double>(j.get<std::uint64_t>());
    return true;
  }
  if (j.is_number_integer()) {
    out = static_cast<long double>(j.get<std::int64_t>());
    return true;
  }
  if (j.is_number_float()) {
    const double d = j.get<double>();
    if (!std::isfinite(d) || std::trunc(d) != d) return false;
    out = static_cast<long double>(d);
    return true;
  }
  return false;
}

std::string RequiredString(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) Fail(where, key, std::string("is missing; a run record needs ") + kRequired);
  const json& v = j.at(key);
  if (!v.is_string()) Fail(where, key, "must be a string");
  return v.get<std::string>();
}

std::string OptionalString(const json& j, const char* key, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return std::string();
  if (!it->is_string()) Fail(where, key, "must be a string");
  return it->get<std::string>();
}

int OptionalInt(const json& j, const char* key, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return 0;
  long double v = 0;
  if (!IntegralValue(*it, v) || v < static_cast<long double>(std::numeric_limits<int>::min()) ||
      v > static_cast<long double>(std::numeric_limits<int>::max())) {
    Fail(where, key, "must be an integer");
  }
  return static_cast<int>(v);
}

std::optional<double> OptionalDouble(const json& j, const char* key, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return std::nullopt;
  if (!it->is_number()) Fail(where, key, "must be a number or null");
  const double v = it->get<double>();
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

std::uint64_t RequiredSeed(const json& j, const std::string& where) {
  if (!j.contains("seed")) Fail(where, "seed", std::string("is missing; a run record needs ") + kRequired);
  const json& v = j.at("seed");
  if (v.is_number_unsigned()) return v.get<std::uint64_t>();
  long double x = 0;
  // 2^64 is exact as a long double; anything at or above it does not fit.
  if (!IntegralValue(v, x) || x < 0 || x >= 18446744073709551616.0L) {
    Fail(where, "seed", "must be a non-negative integer");
  }
  return static_cast<std::uint64_t>(x);
}

std::string ReadText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot read " + file.string() + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError("cannot read " + file.string());
  return text.str();
}

bool IsBlank(const std::string& line) {
  return std::all_of(line.begin(), line.end(), [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; });
}

void ReadJsonLines(const std::string& path, std::vector<RunRecord>& records) {
  std::istringstream in(ReadText(path));
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (IsBlank(line)) continue;
    const std::string where = path + ":" + std::to_string(number);
    const json j = ParseJsonText(line, path, "expected one run record (a JSON object) per line", number);
    records.push_back(RunRecordFromJson(j, where));
  }
}

RunRecord ReadResultFile(const fs::path& file) {
  const std::string text = ReadText(file);
  const json j = ParseJsonText(text, file.string(), "expected one run record as a JSON object");
  // A result.json is one record, so its fields are not on lines of their own: the file names it.
  return RunRecordFromJson(j, file.string());
}

}  // namespace

const char* RunStatusName(RunStatus status) {
  switch (status) {
    case RunStatus::kFound: return "found";
    case RunStatus::kNoPlan: return "no_plan";
    case RunStatus::kInvalidInput: return "invalid_input";
    case RunStatus::kPluginError: return "plugin_error";
    case RunStatus::kCrash: return "crash";
    case RunStatus::kTimeout: return "timeout";
  }
  return "unknown";
}

RunStatus RunStatusFromName(const std::string& name) {
  for (RunStatus s : {RunStatus::kFound, RunStatus::kNoPlan, RunStatus::kInvalidInput, RunStatus::kPluginError,
                      RunStatus::kCrash, RunStatus::kTimeout}) {
    if (name == RunStatusName(s)) return s;
  }
  throw InputError("unknown run status '" + name + "'; expected one of " + kStatusNames);
}

json RunRecordToJson(const RunRecord& r) {
  json j = json::object();
  j["id"] = r.id;
  j["group"] = r.group;
  j["task"] = r.task;
  j["seed"] = r.seed;
  j["status"] = RunStatusName(r.status);
  j["exit_code"] = r.exit_code;
  j["signal"] = r.signal;
  j["time_to_first_plan_s"] = r.time_to_first_plan_s ? Number(*r.time_to_first_plan_s) : json(nullptr);
  j["total_time_s"] = Number(r.total_time_s);
  j["wall_time_s"] = Number(r.wall_time_s);
  j["time_budget_s"] = Number(r.time_budget_s);
  j["steps"] = r.steps;
  j["relocations"] = r.relocations;
  j["environment_contact_changes"] = r.environment_contact_changes;
  j["reward"] = Number(r.reward);
  j["peak_memory_mib"] = Number(r.peak_memory_mib);
  j["dexplan_version"] = r.dexplan_version;
  j["sdk_version"] = r.sdk_version;
  j["plugins"] = r.plugins;
  j["out"] = r.out;
  j["message"] = r.message;
  if (r.level3) {
    auto metrics = [](const TrajectoryRecord& m) {
      json o = {{"execution_s", Number(m.execution_s)},
                {"linear_acceleration", Number(m.linear_acceleration)},
                {"angular_acceleration", Number(m.angular_acceleration)}};
      o["joint_acceleration"] = m.joint_acceleration ? Number(*m.joint_acceleration) : json(nullptr);
      o["min_cone_margin_rad"] = m.min_cone_margin_rad ? Number(*m.min_cone_margin_rad) : json(nullptr);
      return o;
    };
    json l3 = {{"kept", r.level3->kept}, {"seconds", Number(r.level3->seconds)}, {"before", metrics(r.level3->before)},
               {"message", r.level3->message}};
    l3["after"] = r.level3->after ? metrics(*r.level3->after) : json(nullptr);
    j["level3"] = l3;
  }
  return j;
}

std::string RunRecordLine(const RunRecord& record) {
  // A crash message may hold bytes that are not UTF-8; replacing them keeps the line (and the file) readable.
  return RunRecordToJson(record).dump(-1, ' ', false, json::error_handler_t::replace);
}

RunRecord RunRecordFromJson(const json& j, const std::string& where) {
  if (!j.is_object()) {
    throw InputError(Prefix(where) + "a run record must be a JSON object with at least " + kRequired + ", not " +
                     j.type_name());
  }
  RunRecord r;
  r.id = RequiredString(j, "id", where);
  r.group = RequiredString(j, "group", where);
  r.task = RequiredString(j, "task", where);
  r.seed = RequiredSeed(j, where);
  const std::string status = RequiredString(j, "status", where);
  try {
    r.status = RunStatusFromName(status);
  } catch (const InputError&) {
    Fail(where, "status", "is '" + status + "'; expected one of " + kStatusNames);
  }
  r.exit_code = OptionalInt(j, "exit_code", where);
  r.signal = OptionalInt(j, "signal", where);
  r.time_to_first_plan_s = OptionalDouble(j, "time_to_first_plan_s", where);
  r.total_time_s = OptionalDouble(j, "total_time_s", where).value_or(0.0);
  r.wall_time_s = OptionalDouble(j, "wall_time_s", where).value_or(0.0);
  r.time_budget_s = OptionalDouble(j, "time_budget_s", where).value_or(0.0);
  r.steps = OptionalInt(j, "steps", where);
  r.relocations = OptionalInt(j, "relocations", where);
  r.environment_contact_changes = OptionalInt(j, "environment_contact_changes", where);
  r.reward = OptionalDouble(j, "reward", where).value_or(0.0);
  r.peak_memory_mib = OptionalDouble(j, "peak_memory_mib", where).value_or(0.0);
  r.dexplan_version = OptionalString(j, "dexplan_version", where);
  r.sdk_version = OptionalString(j, "sdk_version", where);
  r.plugins = OptionalString(j, "plugins", where);
  r.out = OptionalString(j, "out", where);
  if (const auto it = j.find("level3"); it != j.end() && !it->is_null()) {
    if (!it->is_object()) Fail(where, "level3", "must be an object or null");
    const std::string inner = where + " level3";
    auto metrics = [&inner](const json& m) {
      if (!m.is_object()) Fail(inner, "before/after", "must be an object");
      TrajectoryRecord t;
      t.execution_s = OptionalDouble(m, "execution_s", inner).value_or(0.0);
      t.linear_acceleration = OptionalDouble(m, "linear_acceleration", inner).value_or(0.0);
      t.angular_acceleration = OptionalDouble(m, "angular_acceleration", inner).value_or(0.0);
      t.joint_acceleration = OptionalDouble(m, "joint_acceleration", inner);
      t.min_cone_margin_rad = OptionalDouble(m, "min_cone_margin_rad", inner);
      return t;
    };
    Level3Record l3;
    const auto kept = it->find("kept");
    l3.kept = kept != it->end() && kept->is_boolean() && kept->get<bool>();
    l3.seconds = OptionalDouble(*it, "seconds", inner).value_or(0.0);
    l3.message = OptionalString(*it, "message", inner);
    if (const auto b = it->find("before"); b != it->end()) l3.before = metrics(*b);
    if (const auto a = it->find("after"); a != it->end() && !a->is_null()) l3.after = metrics(*a);
    r.level3 = l3;
  }
  r.message = OptionalString(j, "message", where);
  return r;
}

std::vector<RunRecord> ReadRunRecords(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) {
    throw InputError(path + " does not exist; expected a results JSONL file or a folder holding result.json files");
  }
  if (ec) throw InputError("cannot read " + path + ": " + ec.message());
  std::vector<RunRecord> records;
  if (!fs::is_directory(status)) {
    ReadJsonLines(path, records);
    return records;
  }
  std::vector<fs::path> files;
  fs::recursive_directory_iterator it(path, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    // A dangling link named result.json is not a result; its own error must not stop the listing.
    std::error_code entry_ec;
    if (it->path().filename() == "result.json" && it->is_regular_file(entry_ec)) files.push_back(it->path());
  }
  if (ec) throw InputError("cannot list " + path + ": " + ec.message());
  std::sort(files.begin(), files.end());
  for (const auto& file : files) records.push_back(ReadResultFile(file));
  return records;
}

}  // namespace dexplan::bench
