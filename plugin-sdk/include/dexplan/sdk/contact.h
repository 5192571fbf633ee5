#pragma once
/// @file
/// Contact frames and friction-cone wrench generators (appendix I-B, algorithm.md section 2).
///
/// A contact frame has its origin at the contact point and its z axis along the contact normal (into the object).
/// A force f in that frame, applied at the contact, exerts the object-frame wrench (R f, p x R f).

#include <Eigen/Core>

#include "dexplan/sdk/export.h"
#include "dexplan/sdk/types.h"
#include "dexplan/sdk/version.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

/// The rotation from the contact frame to the object frame: its third column is the (unit) normal. Deterministic
/// and continuous away from normal = -z.
DEXPLAN_SDK_API Matrix3 ContactFrameRotation(const Vector3& normal);

/// The edges of a polyhedral friction cone inscribed in the Coulomb cone of coefficient mu, in the contact frame:
/// column k is (mu cos(2 pi k / edges + offset), mu sin(...), 1) with the first edge along the contact frame's x
/// axis. @pre edges >= 3, mu >= 0.
DEXPLAN_SDK_API Eigen::Matrix3Xd FrictionConeEdges(double mu, int edges = 4);

/// The object-frame wrenches of unit forces along the friction-cone edges of a contact: a 6 x edges matrix whose
/// non-negative combinations are the wrenches the contact can apply. With mu = 0, one column (the normal force).
DEXPLAN_SDK_API Eigen::Matrix<double, 6, Eigen::Dynamic> ContactWrenchGenerators(const ContactPoint& contact, double mu,
                                                                                 int edges = 4);

/// The world wrench rotated into the object frame at `object_pose` (the torque stays about the object origin).
DEXPLAN_SDK_API Wrench WorldWrenchInObjectFrame(const Wrench& world, const Pose& object_pose);

DEXPLAN_SDK_NAMESPACE_END
