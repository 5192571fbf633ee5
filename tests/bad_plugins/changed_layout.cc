// A robot compiled against dexplan SDK headers in which RelocationPath has one more member than this dexplan's (the
// CMake file patches a copy of the headers), as a plugin is when a struct that crosses the boundary changed
// without a version bump. Its manifest claims this SDK's version; the host must refuse it from the layout table,
// naming the struct.
#include "fixture_robot.h"

DEXPLAN_EXPORT_PLUGIN(changed_layout, dexplan::Robot, fixture::MinimalRobot, "1.0.0")
