// The entry point of the unresolved-symbol fixture, written out as dexplan_add_plugin would generate it.
#include <dexplan/sdk/layout.h>
#include <dexplan/sdk/plugin.h>

extern "C" {
const DexplanPluginManifest* dexplan_manifest_unresolved(void);
DEXPLAN_SDK_API const DexplanLibraryManifest* dexplan_plugin_library(void) {
  static const DexplanPluginManifest* const plugins[] = {dexplan_manifest_unresolved()};
  static const DexplanLibraryManifest library = {DEXPLAN_LIBRARY_MAGIC, sizeof(DexplanLibraryManifest),
                                                 DEXPLAN_SDK_VERSION_MAJOR, DEXPLAN_SDK_VERSION_MINOR, 1u, plugins,
                                                 "robot",
                                                 ::dexplan::kBoundaryLayoutCount, ::dexplan::kBoundaryLayouts};
  return &library;
}
}
