#pragma once
/// @file
/// Reading the original planner's task folders (a folder with setup.yaml and its assets; appendix I-D and I-E)
/// into the same TaskSpec as a dexplan task file, mapped onto dexplan's plugins. Keys dexplan does not use are
/// listed, each with the reason, so that nothing is silently ignored.

#include <string>
#include <vector>

#include "dexplan/config/task_file.h"

namespace dexplan {

struct ImportedTask {
  TaskSpec task;
  /// One line per setup.yaml key that dexplan reads differently or not at all, e.g.
  /// "setup.yaml:61:1: 'transition_pruning' is not used: dexplan checks every relocation in Level 2".
  std::vector<std::string> notes;
};

/// True when `path` is a folder holding a setup.yaml.
bool IsOriginalTaskFolder(const std::string& path);

/// Reads folder/setup.yaml. @throws ConfigError (with setup.yaml positions) for missing required keys, wrong types,
/// and robots this version does not support; InputError when the folder has no setup.yaml.
ImportedTask ImportOriginalTaskFolder(const std::string& folder);

}  // namespace dexplan
