#pragma once
/// @file
/// The plan's CSV files: output.csv (the original planner's object-centric layout, the file its visualisation
/// reads) and execution.csv (the joints of robots with a joint export).

#include <string>

#include "dexplan/plan/plan.h"

namespace dexplan {

/// output.csv: per row, for each finger its contact position and normal in the object frame (nan nan nan 0 0 0
/// when not in contact), then the object pose [x y z qx qy qz qw]; a relocation adds 5 rows at the pose (none at
/// the very start). Values below 1e-6 in magnitude are written as 0.
std::string OutputCsv(const Plan& plan);

/// execution.csv (robots with a joint export): a header `step,travelling,<joint names>`, then one row per row of
/// the execution trajectory: the plan step, 1 for a relocation waypoint (0 for a step on the contacts), the joints.
std::string ExecutionCsv(const Plan& plan);

}  // namespace dexplan
