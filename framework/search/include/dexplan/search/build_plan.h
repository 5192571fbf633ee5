#pragma once
/// @file
/// Plan extraction: the dense plan of a search outcome, as plan.json records it.

#include "dexplan/plan/plan.h"
#include "dexplan/search/checks.h"
#include "dexplan/search/level1.h"

namespace dexplan {

/// Builds the dense plan of a search outcome: the motion steps along every edge of the object trajectory with the
/// placement holding them, a relocation step wherever Level 2 changes placement, the contact forces of each step
/// from the mechanics, the robot's joints by inverse kinematics, and (for robots that have them) the relocation
/// paths and the execution trajectory.
Plan BuildPlan(const FeasibilityChecker& checker, const SearchOutcome& outcome, const Pose& goal,
               double goal_threshold, double translation_weight, double rotation_weight);

}  // namespace dexplan
