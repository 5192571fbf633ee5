#pragma once
// The urdf_hand robot's config: its parameters, with their units, ranges and docs (what `dexplan plugins -v`
// lists and the task file is checked against).
#include <dexplan/sdk/config.h>

namespace urdf_hand {

/// urdf, base_pose, scale, fingertips (link, point, radius, touch, model, rest), joint_values,
/// allowed_collisions, the joint export's contact force and stiffness, the relocation planner's lift, resolution
/// and iterations, and the reach grid's samples.
void DeclareParameters(dexplan::ParameterSchema& schema);

}  // namespace urdf_hand
