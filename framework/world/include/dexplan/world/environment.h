#pragma once
/// @file
/// The fixed environment: boxes, cylinders, spheres, ellipsoids and meshes. Exact signed distances for contact
/// detection, and FCL for collision queries of robot shapes. All queries are const and thread-safe.

#include <limits>
#include <memory>
#include <vector>

#include "dexplan/world/description.h"
#include "dexplan/sdk/types.h"
#include "dexplan/world/geometry.h"

namespace dexplan {

class Environment {
 public:
  explicit Environment(const std::vector<EnvironmentBody>& bodies);
  ~Environment();
  Environment(Environment&&) noexcept;
  Environment& operator=(Environment&&) noexcept;

  std::size_t size() const;
  const EnvironmentBody& body(std::size_t i) const;

  /// The signed distance from a world point to body i (negative inside) and, in `outward_normal`, the unit normal
  /// of the body's surface at the closest point, pointing out of the body. Exact for boxes, spheres, cylinders and
  /// ellipsoids; for meshes, the distance to the closest triangle, signed by that triangle's side.
  double SignedDistance(std::size_t i, const Vector3& world_point, Vector3* outward_normal) const;

  /// SignedDistance of many points at once, faster: the points' positions are expressed in the frame `frame` (a
  /// pose in the world, e.g. the object's); distances[k] and outward_normals[k] (world frame) are written for
  /// points[k]. Both arrays must hold points.size() values. Points at `exact_below` or farther may get a lower bound
  /// of their distance (still at least `exact_below`) and no normal: contact detection needs only the near ones.
  void SignedDistances(std::size_t i, const Pose& frame, const std::vector<ContactPoint>& points, double* distances,
                       Vector3* outward_normals,
                       double exact_below = std::numeric_limits<double>::infinity()) const;

  /// Whether the surface of body i at the world point `surface_point`, whose outward normal is `outward_normal`, is
  /// covered by another body: the point `probe` out from it along the normal is more than probe / 2 inside another
  /// body. A face lying on another body (a block standing on the table: its bottom face, its bottom edges), the
  /// part of a body sunk into another, or the faces where two bodies are joined cannot be touched.
  bool SurfaceCovered(std::size_t i, const Vector3& surface_point, const Vector3& outward_normal, double probe) const;

  /// A lower bound on the distance from body i to a sphere (for culling): 0 when they may touch.
  double DistanceBound(std::size_t i, const Vector3& center, double radius) const;

  /// True when a shape at a world pose intersects any body.
  bool Collides(const Shape& shape, const Pose& shape_pose) const;
  /// The smallest distance from a shape at a world pose to any body (0 or negative when intersecting).
  /// Positive distances are FCL's. FCL's penetration depths are not used (unreliable): when a shape intersects a
  /// body the value is, for a sphere, the exact signed distance (that of its centre minus its radius), for a
  /// capsule the smallest signed distance along its axis minus its radius (exact for convex bodies), and -0.0 for
  /// other shapes. Infinity when there are no bodies.
  double Distance(const Shape& shape, const Pose& shape_pose) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dexplan
