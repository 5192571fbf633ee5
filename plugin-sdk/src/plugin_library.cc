#include "dexplan/sdk/plugin_library.h"

#include <dlfcn.h>

#include <cstring>
#include <map>
#include <mutex>
#include <sstream>

#include <boost/dll/shared_library.hpp>
#include <boost/filesystem.hpp>

#include "dexplan/sdk/elf_check.h"
#include "dexplan/sdk/layout.h"
#include "dexplan/sdk/mechanics.h"
#include "dexplan/sdk/optimizer.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/task.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

struct PluginLibrary::Handle {
  boost::dll::shared_library library;
};

namespace {

// Every library ever opened stays open until the process exits: unloading code while an object, a vtable or a
// static from it may still be in use is the classic plugin-host crash. The registry is intentionally never freed.
struct Registry {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const PluginLibrary>> loaded;
  std::vector<std::unique_ptr<boost::dll::shared_library>> kept_open;
};
Registry& GetRegistry() {
  static Registry* registry = new Registry();
  return *registry;
}

std::string VersionText(std::uint32_t v) {
  return std::to_string(v / 10000) + "." + std::to_string((v / 100) % 100) + "." + std::to_string(v % 100);
}

// BOOST_VERSION is major * 100000 + minor * 100 + patch.
std::string BoostVersionText(std::uint32_t v) {
  if (v == 0) return "not used";
  return std::to_string(v / 100000) + "." + std::to_string((v / 100) % 1000) + "." + std::to_string(v % 100);
}

std::string StdlibText(std::uint32_t stdlib, std::uint32_t abi) {
  switch (stdlib) {
    case 1: return abi ? "libstdc++ (C++11 ABI)" : "libstdc++ (old ABI)";
    case 2: return "libc++";
    default: return "unknown";
  }
}

std::uint32_t HostInterfaceVersion(const std::string& interface_name) {
  if (interface_name == Robot::kInterfaceName) return Robot::kInterfaceVersion;
  if (interface_name == Mechanics::kInterfaceName) return Mechanics::kInterfaceVersion;
  if (interface_name == Task::kInterfaceName) return Task::kInterfaceVersion;
  if (interface_name == Optimizer::kInterfaceName) return Optimizer::kInterfaceVersion;
  return 0;
}

// A table row: field, plugin value, host value; "*" marks a mismatch that prevents loading.
struct Row {
  std::string field, plugin, host;
  bool must_match;
};

std::string Table(const std::vector<Row>& rows) {
  std::size_t w0 = 5, w1 = 6;
  for (const auto& r : rows) {
    w0 = std::max(w0, r.field.size());
    w1 = std::max(w1, r.plugin.size());
  }
  auto pad = [](const std::string& s, std::size_t w) { return s + std::string(w > s.size() ? w - s.size() : 0, ' '); };
  std::ostringstream out;
  out << "      " << pad("field", w0) << "  " << pad("plugin", w1) << "  dexplan\n";
  for (const auto& r : rows) {
    const bool differs = r.plugin != r.host;
    out << "    " << (differs ? (r.must_match ? "! " : "~ ") : "  ") << pad(r.field, w0) << "  " << pad(r.plugin, w1)
        << "  " << r.host << "\n";
  }
  out << "    (! must match: the plugin cannot be used; ~ differs: only a warning)";
  return out.str();
}

std::vector<Row> FingerprintRows(const DexplanBuildFingerprint& p, const DexplanBuildFingerprint& h) {
  return {
      {"pointer size (bits)", std::to_string(8 * p.pointer_size), std::to_string(8 * h.pointer_size), true},
      {"C++ standard library", StdlibText(p.stdlib, p.stdlib_cxx11_abi), StdlibText(h.stdlib, h.stdlib_cxx11_abi),
       true},
      {"Eigen version", VersionText(p.eigen_version), VersionText(h.eigen_version), true},
      {"Eigen static alignment (bytes)", std::to_string(p.eigen_max_static_align_bytes),
       std::to_string(h.eigen_max_static_align_bytes), true},
      {"Eigen heap allocator", p.eigen_malloc_already_aligned ? "malloc" : "Eigen aligned (sanitizer build?)",
       h.eigen_malloc_already_aligned ? "malloc" : "Eigen aligned (sanitizer build?)", true},
      {"compiler", std::string(p.compiler ? p.compiler : "?") + " " + VersionText(p.compiler_version),
       std::string(h.compiler ? h.compiler : "?") + " " + VersionText(h.compiler_version), false},
      {"Boost version", BoostVersionText(p.boost_version), BoostVersionText(h.boost_version), false},
  };
}

const char* kNoEntryPointFix =
    "Fix: build it with dexplan_add_plugin(<target> KIND <kind> SOURCES ... PLUGINS <id> ...), which generates the "
    "entry point from the PLUGINS list.";

// What to do about a file that CheckLibraryFile refused.
std::string LibraryFileFix(LibraryFileStatus status) {
  switch (status) {
    case LibraryFileStatus::kDamaged:
      return "Fix: the file is incomplete or corrupt (an interrupted copy or download, a full disk?); build or copy "
             "the library again.";
    case LibraryFileStatus::kOtherMachine:
      return "Fix: rebuild the plugin on this machine, against this dexplan SDK.";
    case LibraryFileStatus::kNoEntryPoint: return kNoEntryPointFix;
    case LibraryFileStatus::kNotElf:
    case LibraryFileStatus::kNotSharedLibrary:
      return "Fix: plugin libraries are the shared libraries that dexplan_add_plugin() builds; point at one of them.";
    case LibraryFileStatus::kUnreadable:
    case LibraryFileStatus::kPluginLibrary: break;
  }
  return "";
}

const char* kRebuildFix =
    "Fix: rebuild the plugin against this dexplan SDK (" DEXPLAN_SDK_VERSION_STRING
    ") with find_package(dexplan_sdk) and dexplan_add_plugin(), using the same compiler and without flags that "
    "change the ABI (EIGEN_MAX_STATIC_ALIGN_BYTES, EIGEN_DONT_ALIGN, a different -march, _GLIBCXX_USE_CXX11_ABI, "
    "-fsanitize=address on one side only).";

[[noreturn]] void ThrowLoad(const std::string& path, const std::string& problem, const std::string& fix) {
  throw PluginError(ErrorKind::kPluginLoad,
                    "cannot load plugin library " + path + ": " + problem + (fix.empty() ? "" : "\n  " + fix));
}

[[noreturn]] void ThrowBroken(const std::string& path, const std::string& problem) {
  throw PluginError(ErrorKind::kPluginInterface,
                    "plugin library " + path + " has a broken manifest: " + problem +
                        "\n  Fix: export plugins only with DEXPLAN_EXPORT_PLUGIN and build the library with "
                        "dexplan_add_plugin(), which generate the manifests.");
}

// The layouts of the types that cross the boundary, as the library was compiled, against the host's: a type that
// changed (a member added, removed, reordered or of another type) without an SDK version bump is refused here,
// named, before any of the library's code runs.
void CheckLayouts(const std::string& path, const DexplanLibraryManifest& manifest) {
  if (manifest.layouts == nullptr || manifest.layout_count == 0) {
    ThrowBroken(path, "its manifest lists no layouts of the types it shares with dexplan");
  }
  std::vector<std::string> differ;
  for (const DexplanStructLayout& mine : kBoundaryLayouts) {
    const DexplanStructLayout* theirs = nullptr;
    for (std::uint32_t i = 0; i < manifest.layout_count; ++i) {
      const DexplanStructLayout& l = manifest.layouts[i];
      if (l.name != nullptr && std::strcmp(l.name, mine.name) == 0) theirs = &l;
    }
    if (theirs == nullptr) {
      differ.push_back(std::string(mine.name) + " (not in the library's table)");
    } else if (theirs->hash != mine.hash) {
      differ.push_back(mine.name);
    }
  }
  if (differ.empty()) return;
  throw PluginError(ErrorKind::kAbiMismatch,
                    "cannot use plugin library " + path + ": it was compiled with another layout of " +
                        JoinNames(differ) + " than this dexplan (a type passed between dexplan and its plugins; "
                        "its members, their types or their order differ). The library was built against other "
                        "dexplan SDK headers than this dexplan's, though it claims SDK API " +
                        std::to_string(manifest.sdk_version_major) + "." +
                        std::to_string(manifest.sdk_version_minor) + ".\n  " + kRebuildFix);
}

std::string DlopenHint(const std::string& message) {
  if (message.find("undefined symbol") != std::string::npos) {
    const auto pos = message.find("_ZN7dexplan2v");
    if (pos != std::string::npos) {
      return "The plugin was built against another major version of the dexplan SDK (its symbols are in another "
             "dexplan::vN namespace). Rebuild it against this SDK (" DEXPLAN_SDK_VERSION_STRING ").";
    }
    return "The library needs a symbol that neither it nor the libraries it links provide. Build it with "
           "dexplan_add_plugin(), which links with --no-undefined so that this shows at build time, and link "
           "every library it uses (target_link_libraries).";
  }
  if (message.find("cannot open shared object file") != std::string::npos) {
    return "A library it depends on is not on the loader's path; check with `ldd` and install it or set "
           "LD_LIBRARY_PATH.";
  }
  if (message.find("wrong ELF class") != std::string::npos || message.find("invalid ELF header") != std::string::npos) {
    return "The file is not a shared library for this machine; rebuild it here.";
  }
  return "";
}

}  // namespace

std::string DescribeFingerprint(const DexplanBuildFingerprint& f) {
  return std::string(f.compiler ? f.compiler : "?") + " " + VersionText(f.compiler_version) + ", " +
         StdlibText(f.stdlib, f.stdlib_cxx11_abi) + ", Eigen " + VersionText(f.eigen_version) +
         " (static alignment " + std::to_string(f.eigen_max_static_align_bytes) + "), " +
         std::to_string(8 * f.pointer_size) + "-bit";
}

void PluginDeleter::operator()(Plugin* plugin) const {
  if (plugin == nullptr) return;
  if (destroy != nullptr) {
    destroy(plugin);
  } else {
    delete plugin;
  }
}

PluginLibrary::~PluginLibrary() = default;

std::shared_ptr<const PluginLibrary> PluginLibrary::Load(const std::string& path_in, const DexplanBuildFingerprint& host,
                                                         std::vector<std::string>* warnings) {
  boost::system::error_code fs_error;
  if (!boost::filesystem::exists(path_in, fs_error)) {
    ThrowLoad(path_in, "no such file", "");
  }
  const std::string path = boost::filesystem::canonical(path_in, fs_error).string();

  Registry& registry = GetRegistry();
  std::lock_guard<std::mutex> lock(registry.mutex);
  if (auto it = registry.loaded.find(path); it != registry.loaded.end()) return it->second;

  // 1. The file itself, from its ELF headers: dlopen maps a truncated library past its end (SIGBUS when the
  //    loader touches the missing pages) and runs the constructors of any library, so only a complete shared
  //    library of this machine that defines the entry point gets that far.
  const LibraryFileCheck file = CheckLibraryFile(path);
  if (!file.ok()) ThrowLoad(path, file.problem, LibraryFileFix(file.status));

  // 2. Open the library. Boost's exception text appends errno words that mean nothing here ("Bad file
  //    descriptor"), so take the loader's own message from dlerror() right after the failure.
  auto library = std::make_unique<boost::dll::shared_library>();
  boost::dll::fs::error_code ec;
  ::dlerror();
  library->load(path, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local, ec);
  if (ec || !library->is_loaded()) {
    const char* dl = ::dlerror();
    std::string message = dl != nullptr ? dl : ec.message();
    // dlerror repeats the path; keep the part after it.
    const std::string prefix = path + ": ";
    if (message.compare(0, prefix.size(), prefix) == 0) message = message.substr(prefix.size());
    ThrowLoad(path, message, DlopenHint(message));
  }
  boost::dll::shared_library* opened = library.get();
  registry.kept_open.push_back(std::move(library));

  // 3. The entry point and the library manifest's frozen prefix.
  if (!opened->has(DEXPLAN_ENTRY_POINT)) {
    ThrowLoad(path, "it is not a dexplan plugin library: it has no entry point '" DEXPLAN_ENTRY_POINT "'",
              kNoEntryPointFix);
  }
  const auto entry = opened->get<const DexplanLibraryManifest*()>(DEXPLAN_ENTRY_POINT);
  const DexplanLibraryManifest* lib_manifest = entry();
  if (lib_manifest == nullptr) ThrowBroken(path, "its entry point returned null");
  if (lib_manifest->magic != DEXPLAN_LIBRARY_MAGIC) {
    ThrowBroken(path, "its entry point did not return a dexplan library manifest (wrong magic number)");
  }
  if (lib_manifest->sdk_version_major != DEXPLAN_SDK_VERSION_MAJOR) {
    const std::vector<Row> rows = {
        {"dexplan SDK API version",
         std::to_string(lib_manifest->sdk_version_major) + "." + std::to_string(lib_manifest->sdk_version_minor),
         std::to_string(DEXPLAN_SDK_VERSION_MAJOR) + "." + std::to_string(DEXPLAN_SDK_VERSION_MINOR), true}};
    throw PluginError(ErrorKind::kAbiMismatch,
                      "cannot use plugin library " + path + ": it was built for dexplan SDK API " +
                          std::to_string(lib_manifest->sdk_version_major) + ".x, and this dexplan provides API " +
                          std::to_string(DEXPLAN_SDK_VERSION_MAJOR) + ".x.\n" + Table(rows) + "\n  " + kRebuildFix);
  }
  if (lib_manifest->struct_size < sizeof(DexplanLibraryManifest)) {
    ThrowBroken(path, "its library manifest is smaller than this SDK's (" + std::to_string(lib_manifest->struct_size) +
                          " < " + std::to_string(sizeof(DexplanLibraryManifest)) + " bytes)");
  }
  if (lib_manifest->sdk_version_minor > DEXPLAN_SDK_VERSION_MINOR && warnings != nullptr) {
    warnings->push_back(path + " was built against dexplan SDK " + std::to_string(lib_manifest->sdk_version_major) +
                        "." + std::to_string(lib_manifest->sdk_version_minor) + ", newer than this dexplan's " +
                        DEXPLAN_SDK_VERSION_STRING);
  }
  const std::string kind = lib_manifest->kind != nullptr ? lib_manifest->kind : "";
  if (InterfaceNameOfKind(kind).empty()) {
    ThrowBroken(path, "its kind '" + kind + "' is not one of " + JoinNames(PluginKinds()));
  }
  if (lib_manifest->plugin_count == 0 || lib_manifest->plugins == nullptr) {
    ThrowBroken(path, "it lists no plugins");
  }

  // 4. Every plugin manifest, before anything is created.
  std::shared_ptr<PluginLibrary> result(new PluginLibrary());
  result->path_ = path;
  result->kind_ = kind;
  for (std::uint32_t i = 0; i < lib_manifest->plugin_count; ++i) {
    const DexplanPluginManifest* m = lib_manifest->plugins[i];
    const std::string which = "plugin #" + std::to_string(i + 1);
    if (m == nullptr) ThrowBroken(path, which + " has a null manifest");
    if (m->magic != DEXPLAN_PLUGIN_MAGIC) ThrowBroken(path, which + " has a manifest with a wrong magic number");
    if (m->sdk_version_major != DEXPLAN_SDK_VERSION_MAJOR) {
      throw PluginError(ErrorKind::kAbiMismatch,
                        "cannot use " + which + " of " + path + ": it was built for dexplan SDK API " +
                            std::to_string(m->sdk_version_major) + ".x, this dexplan provides " +
                            std::to_string(DEXPLAN_SDK_VERSION_MAJOR) + ".x.\n  " + kRebuildFix);
    }
    if (m->struct_size < sizeof(DexplanPluginManifest)) {
      ThrowBroken(path, which + " has a manifest smaller than this SDK's");
    }
    const std::string id = m->id != nullptr ? m->id : "";
    if (!IsValidPluginId(id)) ThrowBroken(path, which + " has the id '" + id + "', which is not [a-z][a-z0-9_]*");
    if (result->Find(id) != nullptr) ThrowBroken(path, "the id '" + id + "' appears twice in the library");
    const std::string interface_name = m->interface_name != nullptr ? m->interface_name : "";
    const std::string plugin_kind = KindOfInterface(interface_name);
    if (plugin_kind.empty()) {
      ThrowBroken(path, "plugin '" + id + "' implements the unknown interface '" + interface_name + "'");
    }
    if (plugin_kind != kind) {
      ThrowBroken(path, "plugin '" + id + "' implements " + interface_name + " (a " + plugin_kind +
                            " plugin), but the library was built with KIND " + kind);
    }
    const std::uint32_t host_version = HostInterfaceVersion(interface_name);
    if (m->interface_version != host_version) {
      throw PluginError(ErrorKind::kAbiMismatch,
                        "cannot use plugin '" + id + "' from " + path + ": it implements " + interface_name +
                            " version " + std::to_string(m->interface_version) + ", this dexplan provides version " +
                            std::to_string(host_version) + ".\n  " + kRebuildFix);
    }
    const DexplanBuildFingerprint& f = m->fingerprint;
    if (f.struct_size != sizeof(DexplanBuildFingerprint)) ThrowBroken(path, "plugin '" + id + "' has a bad fingerprint");
    const std::vector<Row> rows = FingerprintRows(f, host);
    bool fatal = false;
    for (const auto& r : rows) fatal = fatal || (r.must_match && r.plugin != r.host);
    if (fatal) {
      throw PluginError(ErrorKind::kAbiMismatch, "cannot use plugin '" + id + "' from " + path +
                                                     ": it was built with a different ABI than this dexplan.\n" +
                                                     Table(rows) + "\n  " + kRebuildFix);
    }
    if (warnings != nullptr) {
      for (const auto& r : rows) {
        if (r.plugin != r.host) {
          warnings->push_back("plugin '" + id + "' from " + path + " was built with " + r.field + " " + r.plugin +
                              ", dexplan with " + r.host + " (allowed, but rebuild it if it misbehaves)");
        }
      }
    }
    if (m->create == nullptr || m->destroy == nullptr) {
      throw PluginError(ErrorKind::kPluginInterface,
                        "plugin '" + id + "' from " + path + " has a null " + (m->create == nullptr ? "create" : "destroy") +
                            " function in its manifest, so it cannot be created.\n  Fix: export it with "
                            "DEXPLAN_EXPORT_PLUGIN, which fills in the factory.");
    }
    PluginInfo info;
    info.id = id;
    info.kind = plugin_kind;
    info.interface_name = interface_name;
    info.interface_version = m->interface_version;
    info.version = m->plugin_version != nullptr ? m->plugin_version : "";
    info.class_name = m->class_name != nullptr ? m->class_name : "";
    info.library_path = path;
    info.manifest = m;
    result->plugins_.push_back(std::move(info));
  }
  // 5. The layouts of the shared types (after the fingerprints, which name the compiler flag where one differs).
  CheckLayouts(path, *lib_manifest);
  result->handle_ = std::make_unique<Handle>();
  registry.loaded.emplace(path, result);
  return result;
}

const PluginInfo* PluginLibrary::Find(const std::string& id) const {
  for (const auto& p : plugins_) {
    if (p.id == id) return &p;
  }
  return nullptr;
}

PluginPtr<Plugin> PluginLibrary::Create(const std::string& id) const {
  const PluginInfo* info = Find(id);
  if (info == nullptr) {
    throw PluginError(ErrorKind::kPluginNotFound, "library " + path_ + " has no plugin '" + id + "' (it has: " +
                                                      [this] {
                                                        std::vector<std::string> ids;
                                                        for (const auto& p : plugins_) ids.push_back(p.id);
                                                        return JoinNames(ids);
                                                      }() +
                                                      ")");
  }
  Plugin* raw = nullptr;
  try {
    raw = info->manifest->create();
  } catch (const std::exception& e) {
    throw PluginError(ErrorKind::kPluginFailure, "creating " + info->kind + " '" + id + "' (" + info->class_name +
                                                     " in " + path_ + ") failed: its constructor threw: " + e.what() +
                                                     "\n  Fix: constructors must not fail; check parameters in "
                                                     "DoConfigure and throw dexplan::ConfigError there.");
  } catch (...) {
    throw PluginError(ErrorKind::kPluginFailure, "creating " + info->kind + " '" + id + "' (" + info->class_name +
                                                     " in " + path_ + ") failed: its constructor threw a "
                                                     "non-standard exception.");
  }
  if (raw == nullptr) {
    throw PluginError(ErrorKind::kPluginInterface, "creating " + info->kind + " '" + id + "' (" + info->class_name +
                                                       " in " + path_ + ") failed: its factory returned null.");
  }
  PluginPtr<Plugin> object(raw, PluginDeleter{shared_from_this(), info->manifest->destroy});
  if (object->interface_name() != info->interface_name || object->plugin_id() != id) {
    throw PluginError(ErrorKind::kPluginInterface,
                      "plugin '" + id + "' from " + path_ + " created an object that does not identify as " +
                          info->interface_name + " '" + id + "'. Export it with DEXPLAN_EXPORT_PLUGIN.");
  }
  return object;
}

void PluginLibrary::CheckInterface(const std::string& id, const char* interface_name) const {
  const PluginInfo* info = Find(id);
  if (info != nullptr && info->interface_name != interface_name) {
    throw PluginError(ErrorKind::kPluginInterface,
                      "plugin '" + id + "' from " + path_ + " is a " + info->kind + " plugin (" + info->interface_name +
                          "), not a " + KindOfInterface(interface_name) + " plugin (" + interface_name + ").");
  }
}

void PluginLibrary::ThrowNotImplementing(const std::string& id, const char* interface_name) const {
  throw PluginError(ErrorKind::kPluginInterface, "plugin '" + id + "' from " + path_ +
                                                     " created an object that does not implement " + interface_name +
                                                     "; rebuild it against this SDK.");
}

DEXPLAN_SDK_NAMESPACE_END
