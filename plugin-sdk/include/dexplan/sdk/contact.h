#pragma once
/// @file
/// Contact frames and friction-cone wrench generators (appendix I-B.1).
///
/// A contact frame has its origin at the contact point and its z axis along the contact normal (into the object).
/// A force f in that frame, applied at the contact, exerts the object-frame wrench (R f, p x R f).

#include <vector>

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

/// The contact Jacobian: the 3 x 6 matrix J with J * (v, w) = R^T (v + w x p), the velocity of the object's material
/// point at the contact expressed in the contact frame (row 2 is the normal velocity n . (v + w x p); rows 0 and 1
/// are the tangential velocities along the contact frame's x and y axes). Its transpose is the contact's grasp
/// map: a contact-frame force f exerts the object wrench J^T f = (R f, p x R f).
DEXPLAN_SDK_API Eigen::Matrix<double, 3, 6> ContactJacobian(const ContactPoint& contact);

/// The normal-velocity row of the contact Jacobian: (n, p x n), so that row . twist = n . (v + w x p).
DEXPLAN_SDK_API Eigen::Matrix<double, 1, 6> ContactNormalRow(const ContactPoint& contact);

/// The patch contact model (appendix I-B.1): the fingertip approximated by a sphere of radius `radius` centred at
/// the contact point; the patch by 3 point contacts at the vertices of an equilateral triangle of circumradius
/// `radius` on that sphere, in the plane through the contact perpendicular to the normal (the first vertex along
/// the contact frame's x axis). Each keeps the contact's normal.
DEXPLAN_SDK_API std::vector<ContactPoint> PatchContactPoints(const ContactPoint& contact, double radius);

/// The line contact model (appendix I-B.1): 2 point contacts at the ends of a segment of `length` centred on the
/// contact along `axis` (object frame; projected onto the tangent plane), keeping the contact's normal.
DEXPLAN_SDK_API std::vector<ContactPoint> LineContactPoints(const ContactPoint& contact, const Vector3& axis,
                                                            double length);

/// The full mode of a body twist (one step's motion): each contact separating where the normal velocity of its point
/// under `twist` exceeds `tolerance`, else contacting, sliding in the direction of the signs of its tangential
/// velocity components (each with the same dead band) when its tangential speed exceeds it, sticking otherwise. The
/// verifier classifies plan steps with it, so a Level-3 optimiser can too.
DEXPLAN_SDK_API ContactMode ModeOfVelocity(const std::vector<ContactPoint>& contacts, const Twist& twist,
                                           double tolerance = 1e-3);

/// How far a contact force is from slipping: atan(mu) - atan2(|f_t|, f_n), radians, with f_n = f . normal and f_t
/// the rest (normal into the object). Positive inside the Coulomb cone, zero on it, negative outside (or pulling).
DEXPLAN_SDK_API double FrictionConeMargin(const Vector3& force, const Vector3& normal, double mu);

/// The world wrench rotated into the object frame at `object_pose` (the torque stays about the object origin).
DEXPLAN_SDK_API Wrench WorldWrenchInObjectFrame(const Wrench& world, const Pose& object_pose);

DEXPLAN_SDK_NAMESPACE_END
