#include "dexplan/config/task_source.h"

#include <filesystem>

#include "dexplan/config/hidex_import.h"
#include "dexplan/config/yaml_config.h"
#include "dexplan/sdk/errors.h"

namespace dexplan {

namespace fs = std::filesystem;

void MergeConfig(Config& base, const Config& over) {
  if (!base.IsMap() || !over.IsMap()) {
    base = over;
    return;
  }
  for (const auto& [key, value] : over.Entries()) {
    const Config* mine = base.Find(key);
    if (value.IsNull()) {
      // null removes the key (to replace one shape by another, say).
      if (mine == nullptr) continue;
      std::vector<Config::Entry> kept;
      for (const auto& entry : base.Entries()) {
        if (entry.first != key) kept.push_back(entry);
      }
      const SourceLocation where = base.location();
      base = Config::Map(std::move(kept), where);
      continue;
    }
    if (mine != nullptr && mine->IsMap() && value.IsMap()) {
      Config merged = *mine;
      MergeConfig(merged, value);
      base.Set(key, std::move(merged), base.KeyLocation(key));
    } else {
      base.Set(key, value, over.KeyLocation(key));
    }
  }
}

TaskSpec LoadTaskSource(const std::string& path, const Config& set, std::vector<std::string>* notes) {
  std::error_code ec;
  const bool is_setup_yaml = fs::path(path).filename() == "setup.yaml" && fs::is_regular_file(path, ec);
  if (IsOriginalTaskFolder(path) || is_setup_yaml) {
    if (!set.IsNull()) {
      const std::string where = set.location().ToString();
      throw InputError(where + (where.empty() ? "" : ": ") +
                       "settings ('set') can only be merged into dexplan task files, not into the original planner's "
                       "task folder " + path + "; use the overrides seed, time_budget_s, start, goal and "
                       "goal_threshold, or write a task file");
    }
    ImportedTask imported = ImportOriginalTaskFolder(is_setup_yaml ? fs::path(path).parent_path().string() : path);
    if (notes != nullptr) *notes = std::move(imported.notes);
    return std::move(imported.task);
  }
  if (fs::is_directory(path, ec)) {
    throw InputError(path + " is a folder without a setup.yaml; give a task file (.yaml) or one of the original "
                            "planner's task folders");
  }
  if (set.IsNull()) return LoadTaskFile(path);
  if (!set.IsMap()) {
    throw ConfigError(set.location(), "'set' must be a map in the task file's layout, e.g. {object: {surface_points: 50}}");
  }
  if (!fs::is_regular_file(path, ec)) throw InputError("task file " + path + " does not exist");
  Config root = LoadYamlFile(path);
  MergeConfig(root, set);
  TaskSpec t = ReadTaskSpec(root, path);
  t.file = fs::weakly_canonical(path, ec).string();
  return t;
}

}  // namespace dexplan
