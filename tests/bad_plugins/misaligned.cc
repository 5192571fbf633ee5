// A plugin built with a different Eigen static alignment than the host (the CMake file defines
// EIGEN_MAX_STATIC_ALIGN_BYTES=0 for this library): Pose and every fixed-size Eigen member would have another
// layout. The host must refuse it with the fingerprint table.
#include "fixture_robot.h"

DEXPLAN_EXPORT_PLUGIN(misaligned, dexplan::Robot, fixture::MinimalRobot, "1.0.0")
