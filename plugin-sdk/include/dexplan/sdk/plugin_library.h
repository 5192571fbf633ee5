#pragma once
/// @file
/// Loading plugin libraries and creating plugin objects: the handshake every host (the dexplan framework, the
/// conformance checker) performs before it trusts anything from a library.
///
/// Load() first checks the file from its ELF headers (CheckLibraryFile in elf_check.h: complete, of this machine,
/// a shared library with the entry point), then opens it with RTLD_NOW | RTLD_LOCAL, finds the entry point, and
/// checks the library manifest and every plugin manifest (magic, SDK major, interface, build fingerprint, factory)
/// before any plugin object is created. Libraries stay loaded until the process exits. A plugin object is owned by a PluginPtr whose deleter
/// calls the plugin's destroy function and holds its library.

#include <memory>
#include <string>
#include <vector>

#include "dexplan/sdk/plugin.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

class PluginLibrary;

/// What a library's manifest says about one plugin, after the handshake.
struct DEXPLAN_SDK_API PluginInfo {
  std::string id;
  std::string kind;  ///< "robot", "mechanics", "task" or "optimizer"
  std::string interface_name;
  std::uint32_t interface_version = 0;
  std::string version;
  std::string class_name;
  std::string library_path;
  const DexplanPluginManifest* manifest = nullptr;
};

/// Deletes a plugin object through its library's destroy function; keeps the library alive meanwhile.
struct DEXPLAN_SDK_API PluginDeleter {
  std::shared_ptr<const PluginLibrary> library;
  void (*destroy)(Plugin*) = nullptr;
  void operator()(Plugin* plugin) const;
};
template <class Interface>
using PluginPtr = std::unique_ptr<Interface, PluginDeleter>;

class DEXPLAN_SDK_API PluginLibrary : public std::enable_shared_from_this<PluginLibrary> {
 public:
  /// Loads (once per file; later calls return the same library) and checks a plugin library.
  /// `host` is the caller's build fingerprint; keep the default. Mismatches that only warn (compiler or Boost
  /// version) are appended to `warnings` when given.
  /// @throws PluginError: kPluginLoad (not an ELF file, damaged or truncated, of another machine, not a shared
  ///         library, dlopen failed, no entry point), kAbiMismatch (another SDK major or build fingerprint, with a
  ///         plugin-versus-host table), kPluginInterface (a broken manifest).
  static std::shared_ptr<const PluginLibrary> Load(const std::string& path,
                                                   const DexplanBuildFingerprint& host = DEXPLAN_THIS_BUILD_FINGERPRINT,
                                                   std::vector<std::string>* warnings = nullptr);

  const std::string& path() const { return path_; }
  /// The library's kind as its manifest declares it.
  const std::string& kind() const { return kind_; }
  const std::vector<PluginInfo>& plugins() const { return plugins_; }
  /// The plugin with this id, or nullptr.
  const PluginInfo* Find(const std::string& id) const;

  /// Creates a plugin object. @throws PluginError (kPluginInterface) when the factory is null or returns null,
  /// or when the object does not implement its manifest's interface; (kPluginFailure) when the constructor throws.
  PluginPtr<Plugin> Create(const std::string& id) const;

  /// Creates a plugin object of the given interface. @throws PluginError (kPluginInterface) naming the plugin's
  /// actual kind when it is of another interface.
  template <class Interface>
  PluginPtr<Interface> CreateAs(const std::string& id) const {
    CheckInterface(id, Interface::kInterfaceName);
    PluginPtr<Plugin> base = Create(id);
    Interface* typed = dynamic_cast<Interface*>(base.get());
    if (typed == nullptr) ThrowNotImplementing(id, Interface::kInterfaceName);
    PluginDeleter deleter = base.get_deleter();
    base.release();
    return PluginPtr<Interface>(typed, std::move(deleter));
  }

  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;
  ~PluginLibrary();

 private:
  PluginLibrary() = default;
  void CheckInterface(const std::string& id, const char* interface_name) const;
  [[noreturn]] void ThrowNotImplementing(const std::string& id, const char* interface_name) const;

  std::string path_;
  std::string kind_;
  std::vector<PluginInfo> plugins_;
  struct Handle;
  std::unique_ptr<Handle> handle_;
};

/// Renders a fingerprint as "gcc 12.2.0, libstdc++ (C++11 ABI), Eigen 3.4.0 (static alignment 16), 64-bit".
DEXPLAN_SDK_API std::string DescribeFingerprint(const DexplanBuildFingerprint& fingerprint);

DEXPLAN_SDK_NAMESPACE_END
