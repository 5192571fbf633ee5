#pragma once
/// @file
/// The error types of dexplan. Everything dexplan or a plugin throws on purpose is a dexplan::Error; the kind says
/// whose fault it is and which exit status the command line returns (2: invalid input, 3: a plugin problem).
/// Every message says what went wrong, where, and what to do about it.

#include <stdexcept>
#include <string>
#include <vector>

#include "dexplan/sdk/export.h"
#include "dexplan/sdk/version.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

/// A position in a task file (or any text input): file name, 1-based line and column. Line 0 means unknown.
struct DEXPLAN_SDK_API SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  bool IsKnown() const { return line > 0; }
  /// "file:line:column", "file" or "" depending on what is known.
  std::string ToString() const;
};

enum class ErrorKind {
  kInput,             ///< the user's input (a file, an argument, a value) is invalid
  kConfig,            ///< a task file or plugin config has a bad key, type or value
  kPluginNotFound,    ///< no library offers the plugin id asked for
  kPluginLoad,        ///< a plugin library could not be loaded (dlopen failed, no entry point)
  kAbiMismatch,       ///< a plugin library was built for another SDK or another ABI
  kDuplicatePlugin,   ///< two libraries offer the same plugin id
  kPluginInterface,   ///< a plugin of the wrong kind for its slot, or a broken manifest or factory
  kPluginFailure,     ///< a plugin threw something that is not a dexplan error
  kContract,          ///< a plugin method was called with, or returned, values that break its contract
};

/// The name of an error kind, e.g. "config error".
DEXPLAN_SDK_API const char* ErrorKindName(ErrorKind kind);

class DEXPLAN_SDK_API Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message);
  ~Error() override;
  ErrorKind kind() const { return kind_; }
  /// The command line's exit status for this error: 2 for invalid input, 3 for plugin problems.
  int exit_code() const;

 private:
  ErrorKind kind_;
};

/// Invalid input from the user: a missing file, a bad argument, an impossible task.
class DEXPLAN_SDK_API InputError : public Error {
 public:
  explicit InputError(const std::string& message) : Error(ErrorKind::kInput, message) {}
  ~InputError() override;

 protected:
  InputError(ErrorKind kind, const std::string& message) : Error(kind, message) {}
};

/// A bad key, type or value in a task file or a plugin's config. what() is the full message:
/// "file:line:column: <problem>", with the nearest valid key when a key is misspelled.
class DEXPLAN_SDK_API ConfigError : public InputError {
 public:
  ConfigError(SourceLocation location, const std::string& problem);
  ~ConfigError() override;
  const SourceLocation& location() const { return location_; }
  /// The problem without the location prefix.
  const std::string& problem() const { return problem_; }

 private:
  SourceLocation location_;
  std::string problem_;
};

/// A plugin could not be found, loaded, trusted or used. The message says what to do.
class DEXPLAN_SDK_API PluginError : public Error {
 public:
  PluginError(ErrorKind kind, const std::string& message) : Error(kind, message) {}
  ~PluginError() override;
};

/// A value passed to or returned from a plugin interface method breaks the interface's contract (a wrong size, a
/// non-unit normal, a call before Configure). The message names the plugin, the method and the value.
class DEXPLAN_SDK_API ContractError : public Error {
 public:
  explicit ContractError(const std::string& message) : Error(ErrorKind::kContract, message) {}
  ~ContractError() override;
};

/// The candidate closest to `wrong` by edit distance (case-insensitive, transpositions count as one edit), or ""
/// when none is close enough to be a plausible misspelling.
DEXPLAN_SDK_API std::string SuggestNearest(const std::string& wrong, const std::vector<std::string>& candidates);

/// The candidates sorted by edit distance to `wrong`, closest first, at most `count` of them.
DEXPLAN_SDK_API std::vector<std::string> NearestNames(const std::string& wrong, const std::vector<std::string>& candidates,
                                                      std::size_t count);

/// A number for a message, as a stream writes it by default: "0.05", "1e+06", "120".
DEXPLAN_SDK_API std::string NumberText(double value);

/// "a, b, c".
DEXPLAN_SDK_API std::string JoinNames(const std::vector<std::string>& names, const std::string& separator = ", ");

DEXPLAN_SDK_NAMESPACE_END
