#pragma once
// The urdf_hand robot's visual geometry, for the viewer: the URDF's visual elements (a link without any: its
// collision elements) in the world frame, primitives as shapes and meshes as their files, scaled; the same
// elements in the same order for any joints.
#include <vector>

#include <dexplan/sdk/robot.h>

#include "collision.h"
#include "kinematics.h"

namespace urdf_hand {

std::vector<dexplan::VisualElement> VisualElements(const Kinematics& kinematics, const HandCollision& collision,
                                                   const dexplan::Pose& base, double scale, const VectorX& joints);

}  // namespace urdf_hand
