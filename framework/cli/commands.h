#pragma once
/// @file
/// The subcommands of `dexplan`. Each returns the process exit status: 0 success (a plan was found, or verified),
/// 1 no plan within the budget (or a plan that fails verification), 2 invalid input, 3 a plugin error.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace dexplan::cli {

struct PluginsOptions {
  bool verbose = false;
  std::vector<std::string> paths;  ///< searched before the default paths
};
int RunPlugins(const PluginsOptions& options);

struct PlanOptions {
  std::string task;  ///< a task file, or one of the original planner's task folders (with setup.yaml)
  bool dry_run = false;
  std::optional<std::uint64_t> seed;     ///< overrides search.seed
  std::optional<double> time_budget_s;   ///< overrides search.time_budget_s
  std::optional<int> threads;            ///< overrides search.threads
  bool anytime = false;                  ///< sets search.anytime
  std::string out;                       ///< output folder; default: <task folder>/<task name>.plan
  bool quiet = false;                    ///< no progress line
  bool explain = false;                  ///< a line per second of the search's diagnosis counts
};
int RunPlan(const PlanOptions& options);

struct VerifyOptions {
  std::string plan;
  std::string task;  ///< the task file the plan was made for; default: the one plan.json names
};
int RunVerify(const VerifyOptions& options);

struct NewPluginOptions {
  std::string kind;
  std::string name;
  std::string destination;
  std::string urdf;  ///< robot only: write a task file for the urdf_hand plugin on this URDF, not a C++ plugin
};
/// A plugin folder from the template of `kind`; with `urdf`, a hand's task file instead (urdf_hand_task.h).
int RunNewPlugin(const NewPluginOptions& options);

struct ViewOptions {
  std::string plan;
  std::string task;  ///< the task the plan was made for; default: the one plan.json names
  std::string out;   ///< default: plan.html beside plan.json
  bool open = false; ///< open it with xdg-open
};
int RunView(const ViewOptions& options);

struct BenchOptions {
  std::string suite;                    ///< the suite file (empty with --report)
  std::vector<std::string> report;      ///< --report: results JSONL files or folders to report on instead
  std::optional<int> seeds;
  int jobs = 0;                         ///< 0: the number of cores
  std::optional<int> threads;           ///< each run's search workers; default: the cores shared among the jobs
  std::optional<double> time_budget_s;
  std::optional<double> timeout_s;
  std::string out;                      ///< default: <suite name>.bench in the current folder
  std::string compare;                  ///< another results JSONL (or folder) to compare with
  std::string write_manifest;           ///< only write the suite's problems as a manifest here
};
int RunBench(const BenchOptions& options);

struct BatchOptions {
  std::string manifest;
  std::string shard;                    ///< "i/n"
  std::optional<std::size_t> index;
  int jobs = 1;
  bool in_process = false;              ///< internal: run the one problem in this process (a worker)
  bool rerun = false;                   ///< run problems again even when their result.json exists
};
int RunBatch(const BatchOptions& options);

/// Every search option (section, key, type, default, doc), from the search's option table; `markdown`: as the
/// table of docs/task-files.md.
int RunSearchOptions(bool markdown);

}  // namespace dexplan::cli
