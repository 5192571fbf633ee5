#pragma once
/// @file
/// Reading YAML into a Config tree, keeping the file, line and column of every key and value.
///
/// The reader is built for files from anyone: it accepts one document, LF, CRLF or CR line endings, and stops with a
/// ConfigError naming the line for anything that would make it slow or large (the limits below), for an alias used
/// inside its own anchor, and for malformed YAML (in dexplan's words, not the YAML library's).

#include <cstddef>
#include <string>

#include "dexplan/sdk/config.h"

namespace dexplan {

/// The limits on one YAML text (a task file, a setup.yaml, a suite). Far above any real task file; they keep a
/// hostile or broken file from taking the machine's memory or time.
struct YamlLimits {
  /// Bytes of the whole text.
  static constexpr std::size_t kMaxBytes = 16u << 20;
  /// Bytes of one scalar (a string or number).
  static constexpr std::size_t kMaxScalarBytes = 1u << 20;
  /// Entries of one list.
  static constexpr std::size_t kMaxItems = 100000;
  /// Entries of one map.
  static constexpr std::size_t kMaxMapEntries = 10000;
  /// Nodes (scalars, lists, maps) of the whole tree, counting what aliases expand to.
  static constexpr std::size_t kMaxNodes = 500000;
  /// Nodes copied through aliases (*name), in all.
  static constexpr std::size_t kMaxAliasNodes = 100000;
  /// Levels of lists and maps inside each other, counting what aliases expand to.
  static constexpr int kMaxDepth = 64;
};

/// Parses a YAML file. Plain scalars become bools (true/false), integers, numbers (including .inf and .nan),
/// nulls (~, null, empty) or strings; quoted scalars are always strings.
/// @throws InputError when the file cannot be read (or is a folder); ConfigError (file:line:column) when the YAML
///         is malformed, holds a second document, exceeds a YamlLimits limit, uses an alias inside its own anchor,
///         or a map has a key twice.
Config LoadYamlFile(const std::string& path);

/// Parses YAML text; `file` names it in messages, where the text's first line is line `first_line` (a line of a
/// file read line by line, as a manifest is).
Config ParseYaml(const std::string& text, const std::string& file, int first_line = 1);

}  // namespace dexplan
