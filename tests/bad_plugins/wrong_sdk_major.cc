// A library that claims to be built for the next major version of the SDK. Its manifests are written by hand, as
// a library built against that future SDK would have them; the host must refuse it from the frozen prefix alone.
#include <dexplan/sdk/plugin.h>

extern "C" {
static const DexplanPluginManifest* const kNoPlugins[] = {nullptr};
DEXPLAN_SDK_API const DexplanLibraryManifest* dexplan_plugin_library(void) {
  static const DexplanLibraryManifest library = {DEXPLAN_LIBRARY_MAGIC, sizeof(DexplanLibraryManifest),
                                                 DEXPLAN_SDK_VERSION_MAJOR + 1, 0, 1, kNoPlugins, "robot"};
  return &library;
}
}
