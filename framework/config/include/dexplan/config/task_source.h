#pragma once
/// @file
/// Where a task comes from: a dexplan task file, or one of the original planner's task folders (or its
/// setup.yaml), optionally with settings merged into a task file before it is checked (bench suites, manifests).

#include <string>
#include <vector>

#include "dexplan/config/task_file.h"
#include "dexplan/sdk/config.h"

namespace dexplan {

/// Merges `over` into `base`: maps key by key, recursively; a null value removes the key; anything else (a value,
/// a list) replaces what `base` has. Each value keeps the location it was written at.
void MergeConfig(Config& base, const Config& over);

/// Loads the task at `path`. `set` (null, or a map in the task file's layout, e.g. {object: {mesh: {file: x.stl}}})
/// is merged into a task file's tree first; relative paths in it are relative to the file it was written in.
/// `notes` receives the importer's notes on an original folder's keys.
/// @throws InputError (no such file, or `set` given for an original folder), ConfigError (file:line:column).
TaskSpec LoadTaskSource(const std::string& path, const Config& set = Config(), std::vector<std::string>* notes = nullptr);

}  // namespace dexplan
