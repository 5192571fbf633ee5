#pragma once
/// @file
/// The task file: one YAML file describing one planning problem (architecture.md section 4), loaded into a checked
/// TaskSpec. Loading is strict and all-or-nothing: an unknown key, a wrong type or an out-of-range value is a
/// ConfigError with file:line:column, and no part of a task that failed to load is used.
///
///   plugin_paths: [../my_plugins/build]          # optional; relative to this file
///   object:      {box: {size: [1, 4, 4]}, surface_points: 80}
///   environment: [{box: {size: [10, 10, 1], at: [0, 0, -0.5]}}]
///   physics:     {friction: {robot: 0.9, environment: 0.1}, weight: [0, 0, -1, 0, 0, 0]}
///   robot:       {plugin: free_spheres, config: {fingers: 3, radius: 0.15}}
///   mechanics:   {plugin: quasistatic}
///   task:        {plugin: extrinsic_dexterity}
///   optimizer:   {plugin: my_optimizer}           # optional (a Level-3 optimiser plugin)
///   start: [0, 0, 2, 0, 0, 0, 1]
///   goal:  [0, -4, 4, 0, 0, 0, 1]
///   search:      {seed: 1, time_budget_s: 5, rrt: {...}, mcts: {...}}
///
/// docs/task-files.md documents every key.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dexplan/sdk/config.h"
#include "dexplan/sdk/types.h"
#include "dexplan/search/options.h"
#include "dexplan/world/description.h"

namespace dexplan {

/// A plugin chosen by id, with its (not yet schema-checked) config block.
struct PluginSpec {
  std::string id;
  Config config;
  /// Where the id was written.
  SourceLocation where;
};

struct TaskSpec {
  /// The task file, absolute.
  std::string file;
  std::vector<std::string> plugin_paths;
  /// The object:, environment: and physics: sections.
  WorldDescription world;
  PluginSpec robot;
  PluginSpec mechanics;
  PluginSpec task;
  std::optional<PluginSpec> optimizer;
  Pose start;
  Pose goal;
  /// Where start and goal were written (for the checks of the poses against the world).
  SourceLocation start_where;
  SourceLocation goal_where;
  /// The search: section, read through the search's option table (defaults where the file gives none).
  SearchOptions search;
};

/// Scales the search's length tolerances (search.rrt.motion) to the task's contact threshold, its length
/// resolution: every length tolerance is its default times threshold / kDefaultContactThreshold (the world's
/// contact detection and the verifier scale theirs the same way from the same threshold). The task-file reader and
/// the original-folder importer call it; call it again after changing world.physics.contact_threshold.
void ApplyContactThreshold(TaskSpec& task);

/// Loads and checks a task file. Relative paths in it are resolved against its folder; referenced files must exist.
/// @throws InputError (unreadable file), ConfigError (anything wrong in it, with file:line:column).
TaskSpec LoadTaskFile(const std::string& path);

/// Checks an already parsed task tree (the root map of a task file); `file` is the file it came from.
TaskSpec ReadTaskSpec(const Config& root, const std::string& file);

}  // namespace dexplan
