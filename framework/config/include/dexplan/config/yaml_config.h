#pragma once
/// @file
/// Reading YAML into a Config tree, keeping the file, line and column of every key and value.

#include <string>

#include "dexplan/sdk/config.h"

namespace dexplan {

/// Parses a YAML file. Plain scalars become bools (true/false), integers, numbers (including .inf and .nan),
/// nulls (~, null, empty) or strings; quoted scalars are always strings.
/// @throws InputError when the file cannot be read; ConfigError (file:line:column) when the YAML is malformed or a
///         map has a key twice.
Config LoadYamlFile(const std::string& path);

/// Parses YAML text; `file` names it in messages.
Config ParseYaml(const std::string& text, const std::string& file);

}  // namespace dexplan
