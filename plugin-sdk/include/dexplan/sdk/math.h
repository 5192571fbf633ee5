#pragma once
/// @file
/// SE(3) helpers. Twists are body twists (v, w), linear part first, expressed in the moving frame.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dexplan/sdk/export.h"
#include "dexplan/sdk/types.h"
#include "dexplan/sdk/version.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

/// The skew-symmetric matrix of v: Skew(a) * b = a x b.
DEXPLAN_SDK_API Matrix3 Skew(const Vector3& v);

/// The adjoint of a transform T = (R, p) acting on twists (v, w): [[R, p^ R], [0, R]].
DEXPLAN_SDK_API Matrix6 Adjoint(const Pose& t);

/// The SE(3) exponential of a twist (v, w): the transform reached by following the constant body twist for unit
/// time.
DEXPLAN_SDK_API Pose ExpTwist(const Twist& twist);

/// The SE(3) logarithm: the twist whose exponential is t (rotation angle in [0, pi]).
DEXPLAN_SDK_API Twist LogPose(const Pose& t);

/// x * exp(body_twist): the pose reached from x by following the body twist for unit time.
DEXPLAN_SDK_API Pose IntegrateBodyTwist(const Pose& x, const Twist& body_twist);

/// The body twist that points from `from` to `to` with translation and rotation decoupled: the relative position
/// expressed in `from`'s frame, and the axis-angle of the relative rotation. It is what "move towards the target"
/// means to the planner: zero exactly when the poses coincide.
DEXPLAN_SDK_API Twist BodyTwistTowards(const Pose& from, const Pose& to);

/// The rotation angle between two orientations, in [0, pi].
DEXPLAN_SDK_API double AngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

/// The planner's pose metric: translation_weight * |p_a - p_b| + rotation_weight * angle(a, b).
DEXPLAN_SDK_API double PoseDistance(const Pose& a, const Pose& b, double translation_weight, double rotation_weight);

/// Moves from `from` towards `to` by at most `max_translation` and `max_rotation` (radians), translation along the
/// straight line and rotation along the slerp; returns `to` when both are within reach.
DEXPLAN_SDK_API Pose SteerTowards(const Pose& from, const Pose& to, double max_translation, double max_rotation);

DEXPLAN_SDK_NAMESPACE_END
