// A robot library whose manifest says it implements dexplan::Robot interface version 6, the version before
// JointVelocityLimits: the host, which loads only its own interface version, must refuse it and say
// to rebuild it.
#include <dexplan/sdk/layout.h>
#include <dexplan/sdk/robot.h>

static_assert(dexplan::Robot::kInterfaceVersion == 7, "this fixture stands for the version before this one");

extern "C" {
static const DexplanPluginManifest kManifest = {DEXPLAN_PLUGIN_MAGIC, sizeof(DexplanPluginManifest),
                                                DEXPLAN_SDK_VERSION_MAJOR, DEXPLAN_SDK_VERSION_MINOR, "old_robot",
                                                dexplan::Robot::kInterfaceName, 6, "1.0.0", "OldRobot",
                                                DEXPLAN_THIS_BUILD_FINGERPRINT, nullptr, nullptr};
static const DexplanPluginManifest* const kPlugins[] = {&kManifest};
DEXPLAN_SDK_API const DexplanLibraryManifest* dexplan_plugin_library(void) {
  static const DexplanLibraryManifest library = {DEXPLAN_LIBRARY_MAGIC, sizeof(DexplanLibraryManifest),
                                                 DEXPLAN_SDK_VERSION_MAJOR, DEXPLAN_SDK_VERSION_MINOR, 1, kPlugins,
                                                 "robot",
                                                 ::dexplan::kBoundaryLayoutCount, ::dexplan::kBoundaryLayouts};
  return &library;
}
}
