// A library whose factory returns null instead of an object.
#include <dexplan/sdk/layout.h>
#include <dexplan/sdk/robot.h>

namespace {
dexplan::Plugin* CreateNothing() { return nullptr; }
void DestroyNothing(dexplan::Plugin*) {}
}  // namespace

extern "C" {
static const DexplanPluginManifest kManifest = {DEXPLAN_PLUGIN_MAGIC, sizeof(DexplanPluginManifest),
                                                DEXPLAN_SDK_VERSION_MAJOR, DEXPLAN_SDK_VERSION_MINOR, "returns_null",
                                                dexplan::Robot::kInterfaceName, dexplan::Robot::kInterfaceVersion,
                                                "1.0.0", "ReturnsNull", DEXPLAN_THIS_BUILD_FINGERPRINT, &CreateNothing,
                                                &DestroyNothing};
static const DexplanPluginManifest* const kPlugins[] = {&kManifest};
DEXPLAN_SDK_API const DexplanLibraryManifest* dexplan_plugin_library(void) {
  static const DexplanLibraryManifest library = {DEXPLAN_LIBRARY_MAGIC, sizeof(DexplanLibraryManifest),
                                                 DEXPLAN_SDK_VERSION_MAJOR, DEXPLAN_SDK_VERSION_MINOR, 1, kPlugins,
                                                 "robot",
                                                 ::dexplan::kBoundaryLayoutCount, ::dexplan::kBoundaryLayouts};
  return &library;
}
}
