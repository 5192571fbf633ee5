#include "dexplan/bench/suite.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "dexplan/config/config_reader.h"
#include "dexplan/config/task_source.h"
#include "dexplan/config/yaml_config.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/random.h"
#include "dexplan/plan/plan_io.h"

namespace dexplan::bench {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Every value of the tree now counts as written in `file` (at no known line), so relative paths in it resolve
// against that file's folder.
void Relocate(Config& c, const std::string& file) {
  c.set_location(SourceLocation{file, 0, 0});
  if (c.IsList()) {
    std::vector<Config> items = c.AsList();
    for (auto& item : items) Relocate(item, file);
    c = Config::List(std::move(items), c.location());
  } else if (c.IsMap()) {
    std::vector<Config::Entry> entries = c.Entries();
    for (auto& [key, value] : entries) Relocate(value, file);
    c = Config::Map(std::move(entries), c.location());
  }
}

std::string Relative(const std::string& path, const std::string& folder) {
  const fs::path p = fs::path(path).lexically_normal();
  const fs::path rel = p.lexically_relative(fs::path(folder).lexically_normal());
  if (!rel.empty() && *rel.begin() != "..") return rel.string();
  return p.string();
}

std::string Absolute(const std::string& path, const std::string& folder) {
  fs::path p(ExpandHome(path));
  if (p.is_relative()) p = fs::path(folder) / p;
  return p.lexically_normal().string();
}

Pose ReadPoseValue(const MapReader& r, const std::string& key) {
  return PoseFromVector(r.RequiredVector(key, 7), r.Required(key).location(), key);
}

constexpr std::size_t kMaxNameLength = 128;
constexpr std::size_t kMaxIdLength = 255;
constexpr const char* kNameRule =
    "letters, digits, '.', '_' and '-', not starting with '.', at most 128 characters";

// Why `name` cannot be one file name of a run's folder ("" when it can): names become folders under the output
// folder only when they are one path component of a safe character set, so that none reaches outside it.
std::string NameProblem(const std::string& name) {
  if (name.empty()) return "it is empty";
  if (name.size() > kMaxNameLength) return "it is " + std::to_string(name.size()) + " characters long";
  if (name.front() == '.') return "it starts with '.'";
  for (const char c : name) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                      c == '_' || c == '-';
    if (safe) continue;
    if (c == '/') return "it holds '/'";
    if (c >= ' ' && c < 127) return std::string("it holds '") + c + "'";
    char code[8];
    std::snprintf(code, sizeof(code), "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
    return std::string("it holds the byte ") + code;
  }
  return std::string();
}

// An id names the run's folder runs/<id> by default: names (as NameProblem) separated by '/'.
std::string IdProblem(const std::string& id) {
  if (id.size() > kMaxIdLength) return "it is " + std::to_string(id.size()) + " characters long, more than 255";
  std::size_t begin = 0;
  while (true) {
    const std::size_t slash = id.find('/', begin);
    const std::string part = id.substr(begin, slash == std::string::npos ? std::string::npos : slash - begin);
    const std::string problem = NameProblem(part);
    if (!problem.empty()) return id.find('/') == std::string::npos ? problem : "its part '" + part + "': " + problem;
    if (slash == std::string::npos) return std::string();
    begin = slash + 1;
  }
}

// Whether `path` is `folder` or inside it (both absolute and normal).
bool IsInside(const fs::path& path, const fs::path& folder) {
  const fs::path rel = path.lexically_relative(folder);
  return !rel.empty() && *rel.begin() != ".." && !rel.is_absolute();
}

json PoseJson(const Pose& p) {
  const auto v = p.ToVector();
  return json(std::vector<double>(v.data(), v.data() + v.size()));
}

// The overrides a suite entry and a manifest line share.
void ReadOverrides(const MapReader& r, Problem& p) {
  if (r.Has("time_budget_s")) p.time_budget_s = r.RequiredNumber("time_budget_s", 0.001, 1e6);
  if (r.Has("start")) p.start = ReadPoseValue(r, "start");
  if (r.Has("goal")) p.goal = ReadPoseValue(r, "goal");
  if (r.Has("goal_threshold")) p.goal_threshold = r.RequiredNumber("goal_threshold", 0.0, 1e6);
  if (r.Has("timeout_s")) p.timeout_s = r.RequiredNumber("timeout_s", 1.0, 1e7);
  if (const Config* set = r.Optional("set")) {
    if (!set->IsMap()) throw ConfigError(set->location(), "'set' must be a map in the task file's layout");
    p.set = *set;
  }
}

}  // namespace

double DefaultTimeout(double time_budget_s) { return std::max(60.0, 3.0 * time_budget_s + 30.0); }

json ProblemToJson(const Problem& p, const std::string& manifest_folder) {
  json j;
  j["id"] = p.id;
  j["group"] = p.group;
  j["task"] = Relative(p.task, manifest_folder);
  j["seed"] = p.seed;
  if (p.time_budget_s) j["time_budget_s"] = *p.time_budget_s;
  if (p.start) j["start"] = PoseJson(*p.start);
  if (p.goal) j["goal"] = PoseJson(*p.goal);
  if (p.goal_threshold) j["goal_threshold"] = *p.goal_threshold;
  if (p.threads) j["threads"] = *p.threads;
  if (p.default_threads) j["default_threads"] = *p.default_threads;
  if (!p.set.IsNull()) {
    j["set"] = ConfigToJson(p.set);
    if (!p.set_file.empty()) j["set_file"] = Relative(p.set_file, manifest_folder);
  }
  j["out"] = Relative(p.out, manifest_folder);
  if (p.timeout_s > 0) j["timeout_s"] = p.timeout_s;
  return j;
}

namespace {

// Opens a manifest for reading, with the messages of a folder or an unreadable file.
std::ifstream OpenManifest(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    const bool inside = fs::is_regular_file(fs::path(path) / "manifest.jsonl", ec);
    throw InputError(path + " is a folder, not a manifest; give the manifest file (JSONL, one problem per line)" +
                     (inside ? ", such as " + (fs::path(path) / "manifest.jsonl").string() : std::string()));
  }
  std::ifstream in(path);
  if (!in) {
    throw InputError("cannot read the manifest " + path + " (" + std::strerror(errno) +
                     "); give a JSONL file with one problem per line");
  }
  return in;
}

// Whether a manifest line holds a problem (not blank, not a # comment); throws when it is neither nor an object.
bool IsProblemLine(const std::string& line, const std::string& where) {
  const auto first = line.find_first_not_of(" \t\r");
  if (first == std::string::npos || line[first] == '#') return false;
  if (line[first] != '{') throw InputError(where + ": a manifest line is one JSON object, {\"task\": ..., \"seed\": ...}");
  return true;
}

// One problem line (line `number` of the manifest `path` in `folder`), checked on its own.
Problem ParseProblemLine(const std::string& line, int number, const std::string& path, const std::string& folder) {
  const fs::path runs = fs::path(folder) / "runs";
  const Config root = ParseYaml(line, path, number);
  const MapReader r(root, "the manifest line",
                    {"id", "group", "task", "seed", "time_budget_s", "start", "goal", "goal_threshold", "threads",
                     "default_threads", "set", "set_file", "out", "timeout_s"});
  Problem p;
  p.task = Absolute(r.RequiredString("task"), folder);
  p.seed = static_cast<std::uint64_t>(r.Integer("seed", 1, 0, 9.007e15));
  const std::string stem = fs::path(p.task).filename() == "setup.yaml" ? fs::path(p.task).parent_path().filename().string()
                                                                       : fs::path(p.task).stem().string();
  p.group = r.String("group", stem);
  p.id = r.String("id", p.group + "/" + std::to_string(p.seed));
  if (const std::string problem = IdProblem(p.id); !problem.empty()) {
    const bool written = r.Has("id");
    throw ConfigError(written ? r.Required("id").location() : root.location(),
                      std::string(written ? "the id '" : "the default id '") + p.id + "'" +
                          (written ? "" : " (<group>/<seed>)") + " cannot be a run's name (" + problem +
                          "); an id is names separated by '/', each of " + kNameRule +
                          (written ? "" : "; give the line an 'id'"));
  }
  ReadOverrides(r, p);
  // Written by bench (--threads, and the cores shared among its jobs), not by suites, which use set: {search: ...}.
  if (r.Has("threads")) p.threads = static_cast<int>(r.Integer("threads", 1, 1, 256));
  if (r.Has("default_threads")) p.default_threads = static_cast<int>(r.Integer("default_threads", 1, 1, 256));
  if (r.Has("set_file")) {
    p.set_file = Absolute(r.RequiredString("set_file"), folder);
    Relocate(p.set, p.set_file);
  }
  if (r.Has("out")) {
    // A folder the line chooses: inside the manifest's folder, or anywhere as an absolute path; its own.
    const std::string written = r.RequiredString("out");
    const SourceLocation at = r.Required("out").location();
    if (written.empty()) {
      throw ConfigError(at, "'out' is empty; give the folder for the run's files, or leave 'out' out for runs/<id>");
    }
    p.out = Absolute(written, folder);
    if (fs::path(ExpandHome(written)).is_relative() && !IsInside(fs::path(p.out), fs::path(folder))) {
      throw ConfigError(at, "'out' " + written + " leaves the manifest's folder (it is " + p.out +
                                "); give a folder inside it, or an absolute path");
    }
    if (IsInside(fs::path(folder), fs::path(p.out))) {
      throw ConfigError(at, "'out' " + written + " is the manifest's folder or holds it (" + p.out +
                                "); give every problem a folder of its own, e.g. runs/<id>");
    }
  } else {
    p.out = (runs / p.id).lexically_normal().string();
    if (!IsInside(fs::path(p.out), runs) || fs::path(p.out) == runs) {
      throw ConfigError(root.location(), "the run's folder " + p.out + " is not inside " + runs.string() +
                                             "; give the line an 'id' of " + kNameRule);
    }
  }
  return p;
}

}  // namespace

std::vector<Problem> ReadManifest(const std::string& path) {
  std::ifstream in = OpenManifest(path);
  const std::string folder = fs::absolute(fs::path(path)).lexically_normal().parent_path().string();
  std::vector<Problem> problems;
  std::set<std::string> ids;
  std::map<std::string, int> outs;  // each problem's folder, and the line that names it
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = path + ":" + std::to_string(number);
    if (!IsProblemLine(line, where)) continue;
    Problem p = ParseProblemLine(line, number, path, folder);
    if (!ids.insert(p.id).second) {
      throw InputError(where + ": the id '" + p.id + "' is used twice; every problem needs its own id (and out)");
    }
    if (const auto [it, fresh] = outs.emplace(p.out, number); !fresh) {
      throw InputError(where + ": the run's folder " + p.out + " is line " + std::to_string(it->second) +
                       "'s too; every problem needs a folder ('out') of its own");
    }
    problems.push_back(std::move(p));
  }
  if (in.bad()) throw InputError("cannot read the manifest " + path + " (" + std::strerror(errno) + ")");
  if (problems.empty()) {
    throw InputError("the manifest " + path + " holds no problems (only blank lines and # comments); give one "
                     "JSON problem per line, e.g. {\"task\": \"task.yaml\", \"seed\": 1}");
  }
  return problems;
}

Problem ReadManifestProblem(const std::string& path, std::size_t index) {
  std::ifstream in = OpenManifest(path);
  const std::string folder = fs::absolute(fs::path(path)).lexically_normal().parent_path().string();
  std::string line;
  int number = 0;
  std::size_t count = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!IsProblemLine(line, path + ":" + std::to_string(number))) continue;
    if (count++ == index) return ParseProblemLine(line, number, path, folder);
  }
  if (in.bad()) throw InputError("cannot read the manifest " + path + " (" + std::strerror(errno) + ")");
  throw InputError("--index " + std::to_string(index) + " is past the end of " + path + ", which has " +
                   std::to_string(count) + " problems" +
                   (count == 0 ? std::string() : " (indices 0 to " + std::to_string(count - 1) + ")"));
}

void WriteManifest(const std::string& path, const std::vector<Problem>& problems) {
  const std::string folder = fs::absolute(fs::path(path)).parent_path().string();
  std::string text;
  for (const auto& p : problems) text += ProblemToJson(p, folder).dump() + "\n";
  WriteFileAtomically(path, text);
}

TaskSpec LoadProblemTask(const Problem& problem) {
  TaskSpec task = LoadTaskSource(problem.task, problem.set);
  task.search.seed = problem.seed;
  if (problem.time_budget_s) task.search.time_budget_s = *problem.time_budget_s;
  if (problem.start) task.start = *problem.start;
  if (problem.goal) task.goal = *problem.goal;
  if (problem.goal_threshold) task.search.rrt.goal_threshold = *problem.goal_threshold;
  if (problem.threads) task.search.threads = *problem.threads;
  if (problem.default_threads && task.search.threads == 0) task.search.threads = *problem.default_threads;
  return task;
}

namespace {

struct Entry {
  Problem base;
  int seeds = 0;
  std::uint64_t first_seed = 1;
  bool random_orientations = false;
  std::optional<double> goal_threshold_deg;
};

void ReadSuite(const std::string& file, std::vector<Entry>& entries, std::vector<std::string>& stack) {
  const std::string absolute = fs::weakly_canonical(fs::absolute(file)).string();
  if (std::find(stack.begin(), stack.end(), absolute) != stack.end()) {
    throw InputError("the suite " + file + " includes itself (through " + stack.back() + ")");
  }
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError("suite file " + file + " does not exist");
  stack.push_back(absolute);
  const Config root = LoadYamlFile(file);
  const MapReader r(root, "the suite", {"name", "seeds", "first_seed", "time_budget_s", "include", "tasks", "set"});
  // A suite's own `set` applies to its tasks and to those of the suites it includes, over their own.
  const std::size_t first_entry = entries.size();
  const Config* suite_set = r.Optional("set");
  if (suite_set && !suite_set->IsMap()) {
    throw ConfigError(suite_set->location(), "'set' must be a map in the task file's layout");
  }
  const std::string folder = fs::path(absolute).parent_path().string();
  const int default_seeds = static_cast<int>(r.Integer("seeds", 20, 1, 1e6));
  const auto default_first = static_cast<std::uint64_t>(r.Integer("first_seed", 1, 0, 9.007e15));
  std::optional<double> default_budget;
  if (r.Has("time_budget_s")) default_budget = r.RequiredNumber("time_budget_s", 0.001, 1e6);
  const std::vector<std::string> includes = r.StringList("include");
  for (std::size_t k = 0; k < includes.size(); ++k) {
    const std::string included = Absolute(includes[k], folder);
    if (!fs::is_regular_file(included, ec)) {
      throw ConfigError(r.Required("include").AsList()[k].location(),
                        "the included suite '" + includes[k] + "' does not exist (relative to the suite, so " +
                            included + ")");
    }
    ReadSuite(included, entries, stack);
  }
  if (const Config* tasks = r.Optional("tasks")) {
    if (!tasks->IsList()) throw ConfigError(tasks->location(), "'tasks' must be a list of {task: file, ...}");
    for (const Config& item : tasks->AsList()) {
      const MapReader t(item, "a suite task",
                        {"task", "name", "seeds", "first_seed", "time_budget_s", "start", "goal", "goal_threshold",
                         "goal_threshold_deg", "random", "set", "timeout_s"});
      Entry e;
      const std::string written = t.RequiredString("task");
      e.base.task = Absolute(written, folder);
      if (!fs::exists(e.base.task, ec)) {
        throw ConfigError(t.Required("task").location(),
                          "task '" + written + "' does not exist (relative to the suite, so " + e.base.task + ")");
      }
      const fs::path tp(e.base.task);
      const std::string stem = fs::is_directory(tp, ec) ? tp.filename().string()
                               : tp.filename() == "setup.yaml" ? tp.parent_path().filename().string()
                                                               : tp.stem().string();
      e.base.group = t.String("name", stem);
      if (const std::string problem = NameProblem(e.base.group); !problem.empty()) {
        // The name is the folder of the task's runs, <out>/runs/<name>/<seed>.
        if (t.Has("name")) {
          throw ConfigError(t.Required("name").location(), "the name '" + e.base.group +
                                                               "' cannot name the folder of the task's runs (" +
                                                               problem + "); give a name of " + kNameRule);
        }
        throw ConfigError(t.Required("task").location(),
                          "the task's name '" + e.base.group + "' (from its file name) cannot name the folder of its "
                          "runs (" + problem + "); give the task a 'name' of " + kNameRule);
      }
      e.seeds = static_cast<int>(t.Integer("seeds", default_seeds, 1, 1e6));
      e.first_seed = static_cast<std::uint64_t>(t.Integer("first_seed", static_cast<double>(default_first), 0, 9.007e15));
      e.base.time_budget_s = default_budget;
      ReadOverrides(t, e.base);
      if (!e.base.set.IsNull()) e.base.set_file = absolute;
      if (t.Has("goal_threshold_deg")) e.goal_threshold_deg = t.RequiredNumber("goal_threshold_deg", 0.0, 180.0);
      if (const Config* random = t.Optional("random")) {
        const MapReader rr(*random, "'random'", {"orientations"});
        rr.RequiredString("orientations", {"so3"});
        e.random_orientations = true;
      }
      for (const Entry& other : entries) {
        if (other.base.group == e.base.group) {
          throw ConfigError(t.Required("task").location(),
                            "two suite tasks are named '" + e.base.group + "'; give one of them a 'name'");
        }
      }
      entries.push_back(std::move(e));
    }
  }
  if (suite_set) {
    for (std::size_t k = first_entry; k < entries.size(); ++k) {
      Problem& p = entries[k].base;
      if (p.set.IsNull()) {
        p.set = *suite_set;
        p.set_file = absolute;
      } else {
        MergeConfig(p.set, *suite_set);
      }
    }
  }
  stack.pop_back();
}

}  // namespace

std::vector<Problem> ExpandSuite(const std::string& suite_file, const std::string& out_folder,
                                 const ExpandOptions& options) {
  std::vector<Entry> entries;
  std::vector<std::string> stack;
  ReadSuite(suite_file, entries, stack);
  if (entries.empty()) throw InputError("the suite " + suite_file + " lists no tasks; add 'tasks: [{task: file}]'");
  if (out_folder.empty()) throw InputError("the bench's output folder is an empty path; give --out a folder");
  const std::string out = fs::absolute(out_folder).lexically_normal().string();
  const fs::path runs = fs::path(out) / "runs";
  std::vector<Problem> problems;
  for (const Entry& e : entries) {
    // The goal threshold as an angle needs the task's rotation weight, random orientations its start and goal.
    std::optional<TaskSpec> task;
    if (e.goal_threshold_deg || e.random_orientations) task = LoadTaskSource(e.base.task, e.base.set);
    const int seeds = options.seeds.value_or(e.seeds);
    for (int k = 0; k < seeds; ++k) {
      Problem p = e.base;
      p.seed = e.first_seed + static_cast<std::uint64_t>(k);
      p.id = p.group + "/" + std::to_string(p.seed);
      p.out = (runs / p.group / std::to_string(p.seed)).string();
      if (!IsInside(fs::path(p.out).lexically_normal(), runs)) {  // the name was checked: never, but checked again
        throw InputError("the run's folder " + p.out + " is not inside " + runs.string() + "; rename the task");
      }
      if (options.time_budget_s) p.time_budget_s = options.time_budget_s;
      if (options.timeout_s) p.timeout_s = *options.timeout_s;
      if (options.threads) p.threads = options.threads;
      if (options.default_threads) p.default_threads = options.default_threads;
      if (e.goal_threshold_deg) {
        p.goal_threshold = task->search.rrt.motion.rotation_weight * *e.goal_threshold_deg * M_PI / 180.0;
      }
      if (e.random_orientations) {
        // Drawn from the run's seed on a stream of their own, and written into the manifest, so that the
        // manifest alone reproduces the run.
        Rng rng(p.seed ^ 0x9e3779b97f4a7c15ULL);
        Pose start = p.start.value_or(task->start);
        Pose goal = p.goal.value_or(task->goal);
        start.orientation = rng.UniformRotation();
        goal.orientation = rng.UniformRotation();
        p.start = start;
        p.goal = goal;
      }
      problems.push_back(std::move(p));
    }
  }
  return problems;
}

}  // namespace dexplan::bench
