#pragma once
/// @file
/// The file of `dexplan-plugin-check --config FILE`: a plugin's config as a YAML map, what goes under `config:` in
/// a task file, read into the Config the plugin's Configure receives, every value with its file, line and column.

#include <string>

#include "dexplan/sdk/config.h"

namespace dexplan::conformance {

/// Reads `path`. Scalars are read as task files read them (YAML 1.2 core schema: null, true/false, integers,
/// numbers with .inf and .nan, anything else or anything quoted a string). An empty file is null (every default).
/// @throws InputError when the file cannot be read or is too large; ConfigError (file:line:column) when it is not
///         YAML, not a map, has a key twice, nests too deeply or expands (through aliases) to too many values.
Config ReadConfigFile(const std::string& path);

}  // namespace dexplan::conformance
