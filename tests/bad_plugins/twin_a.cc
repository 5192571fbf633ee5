// One of two libraries that both offer the id 'twin'.
#include "fixture_robot.h"

DEXPLAN_EXPORT_PLUGIN(twin, dexplan::Robot, fixture::MinimalRobot, "1.0.0")
