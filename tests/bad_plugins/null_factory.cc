// A library whose plugin manifest has no create function.
#include <dexplan/sdk/layout.h>
#include <dexplan/sdk/robot.h>

extern "C" {
static const DexplanPluginManifest kManifest = {DEXPLAN_PLUGIN_MAGIC, sizeof(DexplanPluginManifest),
                                                DEXPLAN_SDK_VERSION_MAJOR, DEXPLAN_SDK_VERSION_MINOR, "null_factory",
                                                dexplan::Robot::kInterfaceName, dexplan::Robot::kInterfaceVersion,
                                                "1.0.0", "NullFactory", DEXPLAN_THIS_BUILD_FINGERPRINT, nullptr,
                                                nullptr};
static const DexplanPluginManifest* const kPlugins[] = {&kManifest};
DEXPLAN_SDK_API const DexplanLibraryManifest* dexplan_plugin_library(void) {
  static const DexplanLibraryManifest library = {DEXPLAN_LIBRARY_MAGIC, sizeof(DexplanLibraryManifest),
                                                 DEXPLAN_SDK_VERSION_MAJOR, DEXPLAN_SDK_VERSION_MINOR, 1, kPlugins,
                                                 "robot",
                                                 ::dexplan::kBoundaryLayoutCount, ::dexplan::kBoundaryLayouts};
  return &library;
}
}
