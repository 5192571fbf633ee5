#pragma once
/// @file
/// The search's options, and the one table that declares each of them as a task-file key of `search:` (in the
/// spirit of OMPL's ParamSet): its section, name, type, unit, range, default and one line of documentation, and
/// how it sets and reads its field of SearchOptions. The task-file reader, `dexplan plan --dry-run`, `dexplan
/// search-options` and docs/task-files.md all go through this table, so an option is declared in one place.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dexplan/sdk/config.h"
#include "dexplan/search/checks.h"
#include "dexplan/search/level1.h"
#include "dexplan/search/rrt.h"

namespace dexplan {

/// Everything a task file's `search:` map sets (and the contact sampling, which it does not).
struct SearchOptions {
  std::uint64_t seed = 0;
  double time_budget_s = 5.0;
  /// Parallel workers (root parallelism, docs/parallel.md); 0: one per core of the machine.
  int threads = 0;
  /// With several workers: the first plan any of them finishes, rather than the deterministic choice.
  bool anytime = false;
  /// Restarts: a search with no plan that has stalled (Level1Search::StopWhenStalled) for at least this many
  /// checks starts again from a fresh tree and a new seed, the least doubling each time; 0: never.
  std::uint64_t restart_checks = 10000;
  RrtOptions rrt;
  Level1Options level1;
  ContactSampling sampling;
};

/// One key of `search:` (section ""), of `search.rrt:` ("rrt") or of `search.mcts:` ("mcts").
struct SearchOption {
  std::string section;
  /// Name, type, unit, range and doc. The default is the value a default SearchOptions holds, or null where the
  /// default depends on the task (then `default_doc` says what it is).
  Parameter parameter;
  std::string default_doc;
  /// For an option whose value is a map (rrt.bounds): its keys; empty otherwise.
  ParameterSchema fields;
  /// Sets the option from a value already checked against `parameter` (or `fields`). May throw ConfigError (at
  /// the value's location) for what the type and range cannot say, e.g. a zero rotation axis.
  std::function<void(const Config& value, SearchOptions& options)> set;
  /// The option's value in `options`, as a task file would write it; null when unset (rrt.rotation_axis).
  std::function<Config(const SearchOptions& options)> get;

  /// "rrt.max_samples", "seed".
  std::string Key() const;
  /// "integer in [1, 1e+07]": the type, unit and range (for a map, its keys).
  std::string TypeText() const;
  /// "50", or default_doc where the default depends on the task.
  std::string DefaultText() const;
  /// "integer in [1, 1e+07], default 50".
  std::string Describe() const;
};

/// Every option, in the order the documentation lists them: search:, then rrt:, then mcts:.
const std::vector<SearchOption>& SearchOptionTable();

/// The table as the Markdown table of docs/task-files.md (`| key | type | default | meaning |`), which
/// `dexplan search-options --markdown` prints.
std::string SearchOptionsMarkdown();

/// The sampling box of the RRT when a task gives none: the box spanned by start and goal, grown on every side by
/// max(length_unit, half the distance between them); the length unit is the task's contact threshold over
/// kDefaultContactThreshold (1 for most tasks).
void SetDefaultBounds(RrtOptions& rrt, const Pose& start, const Pose& goal, double length_unit = 1.0);

/// The options as a `search:` map, as a task file would write them: {seed, time_budget_s, rrt: {...}, mcts: {...}}.
Config SearchOptionsToConfig(const SearchOptions& options);

}  // namespace dexplan
