#pragma once
/// @file
/// WorldView: what a plugin may ask about the world (the fixed environment and the object), read-only.
/// The framework implements it; plugins never see the collision library behind it. All methods are const and
/// safe to call from several threads at once: instances running on several threads may share one WorldView
/// (the threads contract, plugin.h).

#include <vector>

#include "dexplan/sdk/export.h"
#include "dexplan/sdk/types.h"
#include "dexplan/sdk/version.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

class DEXPLAN_SDK_API WorldView {
 public:
  virtual ~WorldView();

  /// True when a shape at `shape_pose` (world frame) intersects any environment body.
  virtual bool ShapeCollidesWithEnvironment(const Shape& shape, const Pose& shape_pose) const = 0;
  /// True when a shape at `shape_pose` (world frame) intersects the object at `object_pose`.
  virtual bool ShapeCollidesWithObject(const Shape& shape, const Pose& shape_pose, const Pose& object_pose) const = 0;
  /// The distance from a shape to the nearest environment body (negative when penetrating, to the extent the
  /// collision library reports it).
  virtual double DistanceToEnvironment(const Shape& shape, const Pose& shape_pose) const = 0;
  /// The environment contacts of the object at `object_pose` (object frame; normals into the object;
  /// signed_distance is the gap), a few representatives per touching patch.
  virtual std::vector<ContactPoint> EnvironmentContacts(const Pose& object_pose) const = 0;
  /// The candidate robot contacts: the object's surface points (object frame, normals into the object).
  virtual const std::vector<ContactPoint>& ObjectSurfacePoints() const = 0;
  /// The object's geometric centre in the object frame.
  virtual Vector3 ObjectCenter() const = 0;

  /// Convenience: a sphere at a world point against the environment.
  bool SphereCollidesWithEnvironment(const Vector3& center, double radius) const {
    return ShapeCollidesWithEnvironment(Shape::Sphere(radius), Pose(center, Eigen::Quaterniond::Identity()));
  }
};

DEXPLAN_SDK_NAMESPACE_END
