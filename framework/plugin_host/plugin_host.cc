#include "dexplan/plugin_host/plugin_host.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "dexplan/sdk/elf_check.h"

namespace dexplan {

namespace fs = std::filesystem;

namespace {

std::string Canonical(const std::string& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p : c.string();
}

// Where this library (libdexplan_framework) is, to find the install prefix and to tell whether it runs from its
// build tree.
std::string ThisLibraryDir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ThisLibraryDir), &info) == 0 || info.dli_fname == nullptr) return "";
  return fs::path(Canonical(info.dli_fname)).parent_path().string();
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}


}  // namespace

std::vector<PluginSearchPath> PluginHost::DefaultSearchPaths() {
  std::vector<PluginSearchPath> paths;
  if (const char* env = std::getenv("DEXPLAN_PLUGIN_PATH"); env != nullptr) {
    std::string all = env;
    std::size_t start = 0;
    while (start <= all.size()) {
      const std::size_t end = std::min(all.find(':', start), all.size());
      const std::string entry = all.substr(start, end - start);
      if (!entry.empty()) paths.push_back({entry, "DEXPLAN_PLUGIN_PATH"});
      start = end + 1;
    }
  }
  const std::string lib_dir = ThisLibraryDir();
#ifdef DEXPLAN_BUILD_PLUGIN_DIR
  // Only the build tree's own library: an install prefix inside the build folder is not the build tree.
  if (!lib_dir.empty() && lib_dir == Canonical(DEXPLAN_BUILD_LIBRARY_DIR)) {
    paths.push_back({DEXPLAN_BUILD_PLUGIN_DIR, "the build tree"});
  }
#endif
  if (!lib_dir.empty()) paths.push_back({(fs::path(lib_dir) / "dexplan" / "plugins").string(), "the install prefix"});
  return paths;
}

PluginHost::PluginHost(std::vector<PluginSearchPath> first_paths) {
  std::vector<PluginSearchPath> all = std::move(first_paths);
  for (auto& p : DefaultSearchPaths()) all.push_back(std::move(p));
  std::set<std::string> seen;
  for (const auto& p : all) {
    const std::string canonical = Canonical(p.path);
    if (!seen.insert(canonical).second) continue;  // the build tree and the install prefix may coincide
    search_paths_.push_back({canonical, p.origin});
    AddPath(search_paths_.back());
  }
}

void PluginHost::Skip(const std::string& file, const std::string& origin, const std::string& reason) {
  skipped_libraries_.push_back(file + " (" + origin + "): " + reason);
  warnings_.push_back("skipped " + skipped_libraries_.back());
}

void PluginHost::AddPath(const PluginSearchPath& path) {
  std::error_code ec;
  if (fs::is_regular_file(path.path, ec)) {
    // A library given directly: its manifest is the index. The file is checked before it is opened, so that text,
    // a truncated copy or an unrelated library gets one line saying what is wrong with it.
    const LibraryFileCheck file = CheckLibraryFile(path.path);
    if (!file.ok()) {
      Skip(path.path, path.origin, file.problem);
      return;
    }
    try {
      auto library = PluginLibrary::Load(path.path, DEXPLAN_THIS_BUILD_FINGERPRINT, &warnings_);
      for (const auto& info : library->plugins()) {
        index_.push_back({info.id, info.kind, library->path(), "", path.origin});
      }
    } catch (const Error& e) {
      Skip(path.path, path.origin, e.what());
    }
    return;
  }
  if (!fs::is_directory(path.path, ec)) return;
  std::vector<std::string> index_files, libraries;
  for (const auto& entry : fs::directory_iterator(path.path, ec)) {
    const std::string name = entry.path().filename().string();
    if (EndsWith(name, ".dexplan.json")) {
      index_files.push_back(entry.path().string());
    } else if (EndsWith(name, ".so") && fs::is_regular_file(entry.path(), ec)) {
      libraries.push_back(entry.path().string());
    }
  }
  // Directory order is not deterministic.
  std::sort(index_files.begin(), index_files.end());
  std::sort(libraries.begin(), libraries.end());
  std::set<std::string> indexed;
  for (const auto& f : index_files) {
    const std::string library = ReadIndexFile(f, path.origin);
    if (!library.empty()) indexed.insert(Canonical(library));
  }
  // A library no index file lists is not used; say so, and what it is, rather than pass over it in silence.
  for (const auto& library : libraries) {
    if (indexed.count(Canonical(library)) != 0) continue;
    const LibraryFileCheck file = CheckLibraryFile(library);
    Skip(library, path.origin,
         file.ok() ? "it is a dexplan plugin library, but no *.dexplan.json index file in its folder lists it; copy "
                     "the index file dexplan_add_plugin() wrote beside it too, or name the library itself in "
                     "plugin_paths"
                   : file.problem);
  }
}

std::string PluginHost::ReadIndexFile(const std::string& file, const std::string& origin) {
  std::ifstream in(file);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    index_problems_.push_back("index file " + file + " is not valid JSON (" + e.what() + "); rebuild the plugin");
    return "";
  }
  if (!j.is_object() || !j.contains("library") || !j["library"].is_string() || !j.contains("kind") ||
      !j["kind"].is_string() || !j.contains("plugins") || !j["plugins"].is_array()) {
    index_problems_.push_back("index file " + file + " lacks 'library', 'kind' or 'plugins'; rebuild the plugin");
    return "";
  }
  const std::string library = (fs::path(file).parent_path() / j["library"].get<std::string>()).string();
  for (const auto& id : j["plugins"]) {
    if (!id.is_string()) continue;
    index_.push_back({id.get<std::string>(), j["kind"].get<std::string>(), library, file, origin});
  }
  return library;
}

std::string PluginHost::SearchedText() const {
  std::string s;
  bool env_listed = false;
  for (const auto& p : search_paths_) {
    std::error_code ec;
    const bool exists = fs::exists(p.path, ec);
    s += "\n      " + p.path + " (" + p.origin + ")" + (exists ? "" : " [does not exist]");
    env_listed = env_listed || p.origin == "DEXPLAN_PLUGIN_PATH";
  }
  if (!env_listed) s += "\n      (DEXPLAN_PLUGIN_PATH is not set)";
  return s;
}

std::shared_ptr<const PluginLibrary> PluginHost::LibraryFor(const std::string& id, const std::string& kind,
                                                            const SourceLocation& where) {
  const std::string at = where.IsKnown() ? where.ToString() + ": " : "";
  std::vector<const PluginIndexEntry*> matches;
  for (const auto& e : index_) {
    if (e.id == id) matches.push_back(&e);
  }
  // The same library reached twice (a directory and the file itself) is one library.
  std::vector<const PluginIndexEntry*> distinct;
  for (const auto* m : matches) {
    const bool same = std::any_of(distinct.begin(), distinct.end(), [&](const PluginIndexEntry* d) {
      return Canonical(d->library_path) == Canonical(m->library_path);
    });
    if (!same) distinct.push_back(m);
  }
  if (distinct.size() > 1) {
    std::string list;
    for (const auto* d : distinct) list += "\n      " + d->library_path + " (" + d->origin + ")";
    throw PluginError(ErrorKind::kDuplicatePlugin,
                      at + "plugin id '" + id + "' is offered by " + std::to_string(distinct.size()) +
                          " libraries:" + list +
                          "\n  Fix: ids must be unique across all plugin paths; remove one of these libraries from "
                          "the search path or rename its plugin.");
  }
  if (distinct.empty()) {
    std::vector<std::string> same_kind, all_ids;
    for (const auto& e : index_) {
      all_ids.push_back(e.id);
      if (e.kind == kind) same_kind.push_back(e.id);
    }
    std::string message = at + "no " + kind + " plugin '" + id + "' was found.";
    const std::string near = SuggestNearest(id, same_kind.empty() ? all_ids : same_kind);
    if (!near.empty()) message += " Did you mean '" + near + "'?";
    std::string known;
    std::set<std::string> listed;
    for (const auto& e : index_) {
      if (e.kind == kind && listed.insert(e.id).second) known += "\n      " + e.id + "  (" + e.library_path + ")";
    }
    message += known.empty() ? "\n  No " + kind + " plugins were found at all." : "\n  Known " + kind + " plugins:" + known;
    message += "\n  Searched, in order:" + SearchedText();
    for (const auto& problem : index_problems_) message += "\n  Skipped: " + problem;
    for (const auto& skipped : skipped_libraries_) message += "\n  Skipped: " + skipped;
    message += "\n  Fix: correct the id, or add the folder that holds the plugin's library and its .dexplan.json "
               "index to `plugin_paths` in the task file or to DEXPLAN_PLUGIN_PATH.";
    throw PluginError(ErrorKind::kPluginNotFound, message);
  }
  const PluginIndexEntry& entry = *distinct.front();
  if (entry.kind != kind) {
    throw PluginError(ErrorKind::kPluginInterface,
                      at + "plugin '" + id + "' is a " + entry.kind + " plugin (" + InterfaceNameOfKind(entry.kind) +
                          ", in " + entry.library_path + "), but this slot needs a " + kind + " plugin (" +
                          InterfaceNameOfKind(kind) + ").\n  Fix: name a " + kind +
                          " plugin here; `dexplan plugins` lists them by kind.");
  }
  std::shared_ptr<const PluginLibrary> library;
  try {
    library = PluginLibrary::Load(entry.library_path, DEXPLAN_THIS_BUILD_FINGERPRINT, &warnings_);
  } catch (const PluginError& e) {
    throw PluginError(e.kind(), at + "plugin '" + id + "': " + e.what());
  }
  const PluginInfo* info = library->Find(id);
  if (info == nullptr) {
    throw PluginError(ErrorKind::kPluginInterface,
                      at + "the index file " + entry.index_path + " says " + entry.library_path +
                          " offers plugin '" + id + "', but the library does not.\n  Fix: the index is stale; "
                          "rebuild the plugin (dexplan_add_plugin writes both).");
  }
  if (info->kind != kind) {
    throw PluginError(ErrorKind::kPluginInterface,
                      at + "plugin '" + id + "' in " + entry.library_path + " implements " + info->interface_name +
                          ", but this slot needs a " + kind + " plugin (" + InterfaceNameOfKind(kind) + ").");
  }
  return library;
}

std::vector<PluginHost::LibraryStatus> PluginHost::LoadAll() {
  std::vector<LibraryStatus> out;
  std::set<std::string> done;
  for (const auto& e : index_) {
    const std::string path = Canonical(e.library_path);
    if (!done.insert(path).second) continue;
    LibraryStatus status;
    status.library_path = path;
    status.origin = e.origin;
    try {
      status.library = PluginLibrary::Load(path, DEXPLAN_THIS_BUILD_FINGERPRINT, &warnings_);
    } catch (const Error& err) {
      status.error = err.what();
    }
    out.push_back(std::move(status));
  }
  return out;
}

}  // namespace dexplan
