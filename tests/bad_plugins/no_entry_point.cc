// A plugin class exported with DEXPLAN_EXPORT_PLUGIN, in a library built without dexplan_add_plugin, so it has no
// entry point. The host must say so and how to fix it.
#include "fixture_robot.h"

DEXPLAN_EXPORT_PLUGIN(no_entry, dexplan::Robot, fixture::MinimalRobot, "1.0.0")
