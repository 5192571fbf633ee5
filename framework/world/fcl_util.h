#pragma once
/// @file
/// Internal to framework/world: FCL geometries for shapes, primitives and meshes, and boolean / distance queries
/// with per-call request and result objects (so concurrent queries share nothing mutable).
///
/// FCL is used only for what it is reliable at (dependencies.md): boolean collision and positive distances.

#include <memory>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/ellipsoid.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "dexplan/world/description.h"
#include "dexplan/sdk/types.h"
#include "dexplan/world/geometry.h"

namespace dexplan {
namespace world_internal {

using FclGeometry = std::shared_ptr<const fcl::CollisionGeometryd>;

inline fcl::Transform3d ToFcl(const Pose& pose) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = pose.Rotation();
  t.translation() = pose.position;
  return t;
}

/// The FCL geometry of a query shape. A capsule's size.z() is the length of its axis segment (between the centres
/// of its end spheres), as in FCL and URDF.
FclGeometry MakeFclShape(const Shape& shape);

/// The FCL geometry of a task shape; meshes become an OBBRSS BVH of `mesh` (used for kMesh only).
FclGeometry MakeFclGeometry(const Geometry& geometry, const TriangleMesh& mesh);

/// The radius of a sphere about the shape's origin that contains it.
double ShapeBoundingRadius(const Shape& shape);

/// Boolean collision of two placed geometries.
bool FclCollide(const fcl::CollisionGeometryd& a, const fcl::Transform3d& ta, const fcl::CollisionGeometryd& b,
                const fcl::Transform3d& tb);

/// The distance between two separated geometries (FCL; 0 if FCL reports no positive distance).
double FclDistance(const fcl::CollisionGeometryd& a, const fcl::Transform3d& ta, const fcl::CollisionGeometryd& b,
                   const fcl::Transform3d& tb);

}  // namespace world_internal
}  // namespace dexplan
