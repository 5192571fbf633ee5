#pragma once
/// @file
/// Problems, manifests and suites. A problem is one run: a task (a task file or an original task folder), a
/// seed, and overrides. A manifest is a JSONL file of problems (one per line) that `dexplan batch` runs a slice
/// of; a suite is a YAML file listing tasks with seed counts and overrides that `dexplan bench` expands into a
/// manifest. docs/benchmarks.md documents both formats.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "dexplan/config/task_file.h"
#include "dexplan/sdk/config.h"
#include "dexplan/sdk/types.h"

namespace dexplan::bench {

struct Problem {
  std::string id;     ///< unique within its manifest, e.g. "pushing/3"
  std::string group;  ///< what reports group runs by
  std::string task;   ///< the task file or original task folder (absolute)
  std::uint64_t seed = 1;
  std::optional<double> time_budget_s;
  std::optional<Pose> start;
  std::optional<Pose> goal;
  std::optional<double> goal_threshold;
  /// The parallel search's workers: `threads` for every run (bench --threads); else `default_threads` where the
  /// task leaves search.threads at 0 (one per core), so that `jobs` runs at once share the cores.
  std::optional<int> threads;
  std::optional<int> default_threads;
  /// Merged into a task file's tree before it is checked (null for none); see LoadTaskSource.
  Config set;
  /// The file relative paths in `set` are relative to (its folder); empty: the manifest.
  std::string set_file;
  /// Where the run writes plan.json, output.csv, result.json and log.txt (absolute).
  std::string out;
  /// Seconds after which the run's process is killed (0: the default, see DefaultTimeout).
  double timeout_s = 0.0;
};

/// The process time limit of a run with this budget: three times the budget plus 30 s, at least 60 s.
double DefaultTimeout(double time_budget_s);

/// One manifest line. Paths are written relative to `manifest_folder` when they lie below it, else absolute.
nlohmann::json ProblemToJson(const Problem& problem, const std::string& manifest_folder);
/// Reads a manifest (JSONL; blank lines and lines starting with # are skipped); relative paths are relative to the
/// manifest's folder. @throws InputError / ConfigError with manifest:line for bad lines or duplicate ids.
std::vector<Problem> ReadManifest(const std::string& path);
/// Reads only problem `index` (0-based, counting problem lines) of a manifest, parsing no other line: what a worker
/// of a pool does, whose manifest the pool has read whole (reading it whole in every worker made a run of a large
/// manifest quadratic). The line's own checks apply; those across lines (ids or folders used twice) do not.
/// @throws InputError when the manifest has no such problem; as ReadManifest for a bad line.
Problem ReadManifestProblem(const std::string& path, std::size_t index);
/// Writes a manifest atomically.
void WriteManifest(const std::string& path, const std::vector<Problem>& problems);

/// The task of a problem, with its overrides and seed applied, checked.
/// @throws InputError / ConfigError as LoadTaskSource, and for out-of-range overrides.
TaskSpec LoadProblemTask(const Problem& problem);

/// Options of a suite expansion that override the suite file.
struct ExpandOptions {
  std::optional<int> seeds;             ///< seeds per task (--seeds)
  std::optional<double> time_budget_s;  ///< every run's budget (--time-budget)
  std::optional<int> threads;           ///< every run's parallel search workers (--threads)
  std::optional<int> default_threads;   ///< the workers of a run whose task leaves search.threads at 0
  std::optional<double> timeout_s;      ///< every run's process time limit (--timeout)
};

/// Reads a suite file and expands it into problems whose outputs go to `<out_folder>/runs/<group>/<seed>`.
/// @throws InputError / ConfigError (suite file:line:column) for bad keys, values or missing tasks.
std::vector<Problem> ExpandSuite(const std::string& suite_file, const std::string& out_folder,
                                 const ExpandOptions& options = {});

}  // namespace dexplan::bench
