#pragma once
/// @file
/// The plugin base class, the manifest every plugin library exports, and DEXPLAN_EXPORT_PLUGIN.
///
/// A plugin is a class derived from one of the four interfaces (dexplan::Robot, dexplan::Mechanics, dexplan::Task,
/// dexplan::Optimizer), exported with one line at global scope in one of its source files:
///
///     DEXPLAN_EXPORT_PLUGIN(my_hand, dexplan::Robot, MyHand, "0.1.0")
///
/// The id (`my_hand`, matching [a-z][a-z0-9_]*) is the name used in task files. The library is built with the CMake
/// helper dexplan_add_plugin(...), which lists the ids and generates the library's entry point: the function
/// `dexplan_plugin_library` returning a DexplanLibraryManifest. The host checks that manifest (magic, SDK version,
/// the layout of every type that crosses the boundary, build fingerprint) before it creates anything. No code runs
/// when the library is loaded.

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>

#include "dexplan/sdk/config.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/export.h"
#include "dexplan/sdk/types.h"
#include "dexplan/sdk/version.h"

#if defined(__has_include)
#if __has_include(<boost/version.hpp>)
#include <boost/version.hpp>
#endif
#endif

DEXPLAN_SDK_NAMESPACE_BEGIN
class Plugin;
DEXPLAN_SDK_NAMESPACE_END

extern "C" {

/// "DXPL" / "DXPM": the first field of the library and plugin manifests.
#define DEXPLAN_LIBRARY_MAGIC 0x4C505844u
#define DEXPLAN_PLUGIN_MAGIC 0x4D505844u
/// The symbol every plugin library exports.
#define DEXPLAN_ENTRY_POINT "dexplan_plugin_library"

/// What a library was compiled with. Standard-library ABI, Eigen version and static alignment and pointer size must
/// match the host's (objects with Eigen members cross the boundary); compiler and Boost versions only warn.
typedef struct DexplanBuildFingerprint {
  std::uint32_t struct_size;
  std::uint32_t pointer_size;
  std::uint32_t stdlib;           ///< 1 = libstdc++, 2 = libc++, 0 = other
  std::uint32_t stdlib_cxx11_abi; ///< libstdc++'s _GLIBCXX_USE_CXX11_ABI
  std::uint32_t eigen_version;    ///< world * 10000 + major * 100 + minor, e.g. 30400
  std::uint32_t eigen_max_static_align_bytes;
  /// EIGEN_MALLOC_ALREADY_ALIGNED: whether Eigen frees heap arrays with free() or its own aligned allocator (it
  /// switches under AddressSanitizer, so a sanitizer build and a plain build cannot share Eigen objects).
  std::uint32_t eigen_malloc_already_aligned;
  std::uint32_t compiler_version; ///< major * 10000 + minor * 100 + patch
  std::uint32_t boost_version;    ///< BOOST_VERSION, or 0 if Boost was not included
  const char* compiler;           ///< "gcc", "clang" or "other"
} DexplanBuildFingerprint;

typedef struct DexplanPluginManifest {
  // Frozen prefix: never changes across SDK versions.
  std::uint32_t magic;        ///< DEXPLAN_PLUGIN_MAGIC
  std::uint32_t struct_size;  ///< sizeof(DexplanPluginManifest) in the plugin's SDK
  std::uint32_t sdk_version_major;
  std::uint32_t sdk_version_minor;
  // Valid only when sdk_version_major matches the host's.
  const char* id;              ///< the name in task files, [a-z][a-z0-9_]*
  const char* interface_name;  ///< e.g. "dexplan::Robot"
  std::uint32_t interface_version;
  const char* plugin_version;  ///< the plugin's own version, e.g. "1.0.0"
  const char* class_name;
  DexplanBuildFingerprint fingerprint;
  ::dexplan::Plugin* (*create)(void);
  void (*destroy)(::dexplan::Plugin*);
} DexplanPluginManifest;

/// The layout of one type that crosses the plugin boundary, as the library's code was compiled (dexplan/sdk/layout.h):
/// its name and a hash of its size, alignment and member offsets.
typedef struct DexplanStructLayout {
  const char* name;  ///< e.g. "dexplan::RelocationPath"
  std::uint64_t hash;
} DexplanStructLayout;

typedef struct DexplanLibraryManifest {
  // Frozen prefix: never changes across SDK versions.
  std::uint32_t magic;  ///< DEXPLAN_LIBRARY_MAGIC
  std::uint32_t struct_size;
  std::uint32_t sdk_version_major;
  std::uint32_t sdk_version_minor;
  // Valid only when sdk_version_major matches the host's.
  std::uint32_t plugin_count;
  const DexplanPluginManifest* const* plugins;
  const char* kind;  ///< "robot", "mechanics", "task" or "optimizer"
  /// The layouts of the types that cross the boundary, as the library was compiled (the generated entry point
  /// fills them in from dexplan/sdk/layout.h); the host refuses a library whose layouts differ from its own.
  std::uint32_t layout_count;
  const DexplanStructLayout* layouts;
} DexplanLibraryManifest;

typedef const DexplanLibraryManifest* (*DexplanEntryPoint)(void);
}

#if defined(__clang__)
#define DEXPLAN_DETAIL_COMPILER "clang"
#define DEXPLAN_DETAIL_COMPILER_VERSION (__clang_major__ * 10000 + __clang_minor__ * 100 + __clang_patchlevel__)
#elif defined(__GNUC__)
#define DEXPLAN_DETAIL_COMPILER "gcc"
#define DEXPLAN_DETAIL_COMPILER_VERSION (__GNUC__ * 10000 + __GNUC_MINOR__ * 100 + __GNUC_PATCHLEVEL__)
#else
#define DEXPLAN_DETAIL_COMPILER "other"
#define DEXPLAN_DETAIL_COMPILER_VERSION 0
#endif
#if defined(_LIBCPP_VERSION)
#define DEXPLAN_DETAIL_STDLIB 2u
#define DEXPLAN_DETAIL_CXX11_ABI 0u
#elif defined(__GLIBCXX__)
#define DEXPLAN_DETAIL_STDLIB 1u
#define DEXPLAN_DETAIL_CXX11_ABI static_cast<std::uint32_t>(_GLIBCXX_USE_CXX11_ABI)
#else
#define DEXPLAN_DETAIL_STDLIB 0u
#define DEXPLAN_DETAIL_CXX11_ABI 0u
#endif
#if defined(BOOST_VERSION)
#define DEXPLAN_DETAIL_BOOST_VERSION static_cast<std::uint32_t>(BOOST_VERSION)
#else
#define DEXPLAN_DETAIL_BOOST_VERSION 0u
#endif

/// The fingerprint of the translation unit this expression is compiled in.
#define DEXPLAN_THIS_BUILD_FINGERPRINT                                                                      \
  DexplanBuildFingerprint {                                                                                 \
    static_cast<std::uint32_t>(sizeof(DexplanBuildFingerprint)), static_cast<std::uint32_t>(sizeof(void*)), \
        DEXPLAN_DETAIL_STDLIB, DEXPLAN_DETAIL_CXX11_ABI,                                                    \
        static_cast<std::uint32_t>(EIGEN_WORLD_VERSION * 10000 + EIGEN_MAJOR_VERSION * 100 +               \
                                   EIGEN_MINOR_VERSION),                                                    \
        static_cast<std::uint32_t>(EIGEN_MAX_STATIC_ALIGN_BYTES),                                           \
        static_cast<std::uint32_t>(EIGEN_MALLOC_ALREADY_ALIGNED),                                           \
        static_cast<std::uint32_t>(DEXPLAN_DETAIL_COMPILER_VERSION), DEXPLAN_DETAIL_BOOST_VERSION,          \
        DEXPLAN_DETAIL_COMPILER                                                                             \
  }

DEXPLAN_SDK_NAMESPACE_BEGIN

/// The four plugin kinds and the interface each implements.
DEXPLAN_SDK_API const std::vector<std::string>& PluginKinds();
/// "dexplan::Robot" for "robot", ...; "" for an unknown kind.
DEXPLAN_SDK_API std::string InterfaceNameOfKind(const std::string& kind);
/// "robot" for "dexplan::Robot", ...; "" for an unknown interface.
DEXPLAN_SDK_API std::string KindOfInterface(const std::string& interface_name);
/// True for [a-z][a-z0-9_]*.
DEXPLAN_SDK_API bool IsValidPluginId(const std::string& id);

class Plugin;
namespace internal {
DEXPLAN_SDK_API void SetPluginIdentity(Plugin& plugin, const char* id);
}  // namespace internal

/// The base of every plugin interface: identity, parameter schema and configuration.
///
/// Public methods are non-virtual: they check their inputs, call the protected virtual Do... method, and check
/// its output. A non-dexplan exception escaping a Do... method becomes a PluginError naming the plugin and method.
///
/// Threads (the contract every plugin keeps, and dexplan-plugin-check's threads tier checks):
/// - One instance is used by one thread at a time: the host never calls one instance from two threads at once, so
///   an instance needs no lock for its own members (it may be called from another thread later).
/// - Separate instances of the same plugin, from the same loaded library, may be used at the same time from
///   different threads. So a plugin keeps no unsynchronised mutable global or static state: a function-local
///   static that is only initialised (then read) is fine, and so is a thread_local scratch buffer that changes no
///   answer; a cache shared by instances must be synchronised.
/// - The WorldView the host passes may be queried from several threads at once (world.h).
class DEXPLAN_SDK_API Plugin {
 public:
  virtual ~Plugin();
  Plugin(const Plugin&) = delete;
  Plugin& operator=(const Plugin&) = delete;

  /// The id the plugin was created under ("" for an object not made through a manifest).
  const std::string& plugin_id() const { return id_; }
  /// The interface it implements, e.g. "dexplan::Robot".
  const std::string& interface_name() const { return interface_name_; }
  /// "robot 'free_spheres'", for messages.
  std::string Describe() const;

  /// The parameters this plugin accepts (declared by DoDeclareParameters, computed once).
  const ParameterSchema& Schema() const;

  /// Checks `config` (a map, or null for all defaults) against Schema(), fills in defaults and calls DoConfigure.
  /// Must be called once before any other method. Messages name the plugin's block, e.g. "robot 'free_spheres'
  /// config", and the value's position in the task file.
  /// @throws ConfigError for an unknown key, wrong type or value out of range (with the value's file:line:column).
  void Configure(const Config& config);
  bool IsConfigured() const { return configured_; }
  /// The complete config the plugin was configured with (defaults filled in).
  const Config& config() const { return config_; }

 protected:
  /// Called by the interface classes with their kInterfaceName.
  explicit Plugin(const char* interface_name);

  /// Declare every parameter with its type, default, unit, range and documentation.
  virtual void DoDeclareParameters(ParameterSchema& schema) const;
  /// Read the checked config (every declared parameter is present). Throw ConfigError, with the location of the
  /// offending value (`config.At("x").location()`), for combinations the schema cannot express.
  virtual void DoConfigure(const Config& config);

  /// Throws ContractError unless Configure has succeeded.
  void RequireConfigured(const char* method) const;
  /// Throws ContractError "<plugin>.<method>: <what>".
  [[noreturn]] void ContractViolation(const char* method, const std::string& what) const;
  /// Call from a catch (...) block: rethrows dexplan errors as they are and anything else as a PluginError.
  [[noreturn]] void RethrowAsPluginError(const char* method) const;

  /// Runs f(), turning non-dexplan exceptions into PluginErrors that name this plugin and `method`.
  template <class F>
  decltype(auto) Guarded(const char* method, F&& f) const {
    try {
      return f();
    } catch (...) {
      RethrowAsPluginError(method);
    }
  }

 private:
  friend void internal::SetPluginIdentity(Plugin&, const char*);
  std::string id_;
  std::string interface_name_;
  mutable std::unique_ptr<ParameterSchema> schema_;
  Config config_;
  bool configured_ = false;
};

DEXPLAN_SDK_NAMESPACE_END

/// Exports one plugin class from a plugin library. Use it once per plugin, at global scope, in a source file of
/// the library, and list the id in dexplan_add_plugin(... PLUGINS id).
///   id:        the plugin's name in task files, [a-z][a-z0-9_]*
///   Interface: dexplan::Robot, dexplan::Mechanics, dexplan::Task or dexplan::Optimizer
///   Class:     the plugin class (fully qualified), default-constructible
///   version:   the plugin's version string, e.g. "1.0.0"
#define DEXPLAN_EXPORT_PLUGIN(id, Interface, Class, version)                                                     \
  static_assert(std::is_base_of<::dexplan::Plugin, Interface>::value,                                          \
                #Interface " is not a dexplan plugin interface");                                             \
  static_assert(std::is_base_of<Interface, Class>::value, #Class " must derive from " #Interface);             \
  static_assert(!std::is_abstract<Class>::value, #Class " must implement every pure virtual Do... method");    \
  static_assert(std::is_default_constructible<Class>::value, #Class " must be default-constructible");         \
  namespace {                                                                                                  \
  ::dexplan::Plugin* dexplan_create_##id() {                                                                   \
    Class* object = new Class();                                                                               \
    ::dexplan::internal::SetPluginIdentity(*object, #id);                                                      \
    return object;                                                                                             \
  }                                                                                                            \
  void dexplan_destroy_##id(::dexplan::Plugin* object) { delete object; }                                     \
  }                                                                                                            \
  extern "C" const DexplanPluginManifest* dexplan_manifest_##id(void) {                                        \
    static const DexplanPluginManifest manifest = {DEXPLAN_PLUGIN_MAGIC,                                       \
                                                   static_cast<std::uint32_t>(sizeof(DexplanPluginManifest)), \
                                                   DEXPLAN_SDK_VERSION_MAJOR,                                  \
                                                   DEXPLAN_SDK_VERSION_MINOR,                                  \
                                                   #id,                                                        \
                                                   Interface::kInterfaceName,                                  \
                                                   Interface::kInterfaceVersion,                               \
                                                   version,                                                    \
                                                   #Class,                                                     \
                                                   DEXPLAN_THIS_BUILD_FINGERPRINT,                             \
                                                   &dexplan_create_##id,                                       \
                                                   &dexplan_destroy_##id};                                     \
    return &manifest;                                                                                          \
  }
