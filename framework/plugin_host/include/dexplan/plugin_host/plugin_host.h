#pragma once
/// @file
/// The plugin host: where plugins are looked for, the index of what is there, and creating plugins by id.
///
/// Search order (architecture.md section 3):
///   1. the paths in the task file's `plugin_paths` (relative to the task file),
///   2. the directories in DEXPLAN_PLUGIN_PATH (colon-separated),
///   3. the build tree's plugin folder (only when this dexplan runs from its build tree),
///   4. the install prefix's lib/dexplan/plugins.
/// A directory contributes the plugin libraries described by its *.dexplan.json index files (written by
/// dexplan_add_plugin); a path to a .so file contributes that library directly. A .so file in a directory that no
/// index file lists, and a library given directly that is not a usable plugin library (text, a damaged or
/// truncated copy, a library of another machine, one without the dexplan entry point), is skipped with a warning
/// naming the file and why; the search goes on. Two libraries offering one id is an
/// error naming both. Libraries are loaded only when one of their plugins is asked for, and stay loaded.

#include <memory>
#include <string>
#include <vector>

#include "dexplan/sdk/config.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/plugin_library.h"

namespace dexplan {

/// One place to look for plugins, and why it is searched ("plugin_paths in task.yaml", "DEXPLAN_PLUGIN_PATH", ...).
struct PluginSearchPath {
  std::string path;
  std::string origin;
};

/// A plugin id found in an index file or a library given directly.
struct PluginIndexEntry {
  std::string id;
  std::string kind;
  std::string library_path;
  /// The index file it came from ("" for a library given directly).
  std::string index_path;
  std::string origin;
};

class PluginHost {
 public:
  /// Searches `first_paths` (e.g. the task file's plugin_paths), then the default paths.
  explicit PluginHost(std::vector<PluginSearchPath> first_paths = {});

  /// DEXPLAN_PLUGIN_PATH, the build tree (when running from it), the install prefix; existing or not.
  static std::vector<PluginSearchPath> DefaultSearchPaths();

  const std::vector<PluginSearchPath>& search_paths() const { return search_paths_; }
  /// Every plugin id found, in search order (an id offered twice appears twice).
  const std::vector<PluginIndexEntry>& index() const { return index_; }
  /// Index files that could not be read, with the reason; they are skipped.
  const std::vector<std::string>& index_problems() const { return index_problems_; }
  /// Warnings, one line each where they can be: libraries skipped while searching ("skipped FILE (ORIGIN):
  /// why"), and from loading libraries (compiler or Boost version differences).
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// The library offering `id` as a plugin of `kind`, loaded and checked.
  /// @param where the task file position that asked for it, for messages.
  /// @throws PluginError: kPluginNotFound (with the nearest ids and the paths searched), kDuplicatePlugin,
  ///         kPluginInterface (an id of another kind), and the load errors of PluginLibrary::Load.
  std::shared_ptr<const PluginLibrary> LibraryFor(const std::string& id, const std::string& kind,
                                                  const SourceLocation& where = {});

  /// Creates plugin `id` of the interface's kind and configures it with `config`.
  /// @throws PluginError as LibraryFor; ConfigError when the config does not fit the plugin's schema.
  template <class Interface>
  PluginPtr<Interface> Create(const std::string& id, const Config& config, const SourceLocation& where = {}) {
    const std::string kind = KindOfInterface(Interface::kInterfaceName);
    auto library = LibraryFor(id, kind, where);
    PluginPtr<Interface> plugin = library->CreateAs<Interface>(id);
    plugin->Configure(config);
    return plugin;
  }

  /// Loads every indexed library (for `dexplan plugins`). Failures are returned per library, not thrown.
  struct LibraryStatus {
    std::string library_path;
    std::string origin;
    std::shared_ptr<const PluginLibrary> library;  // null when it failed
    std::string error;
  };
  std::vector<LibraryStatus> LoadAll();

 private:
  void AddPath(const PluginSearchPath& path);
  /// Adds the plugins an index file lists; returns the library it names ("" when the file is unusable).
  std::string ReadIndexFile(const std::string& file, const std::string& origin);
  /// Records a library skipped while searching, with the reason, as a warning.
  void Skip(const std::string& file, const std::string& origin, const std::string& reason);
  std::string SearchedText() const;

  std::vector<PluginSearchPath> search_paths_;
  std::vector<PluginIndexEntry> index_;
  std::vector<std::string> index_problems_;
  std::vector<std::string> skipped_libraries_;
  std::vector<std::string> warnings_;
};

}  // namespace dexplan
