#pragma once
/// @file
/// Internal to framework/world: exact signed distances of primitives in their own frame, the closest point on an
/// ellipsoid, support points, and mesh topology helpers. Not part of the module's public contract.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "dexplan/world/description.h"
#include "dexplan/sdk/types.h"
#include "dexplan/world/geometry.h"

namespace dexplan {
namespace world_internal {

constexpr double kPi = 3.14159265358979323846;

/// Signed distance from p to a box of half side lengths `half` centred on the origin; `outward` is the unit
/// normal of the box surface at the closest point (for inside points: of the nearest face).
inline double BoxSignedDistance(const Vector3& half, const Vector3& p, Vector3* outward) {
  const Vector3 q = p.cwiseAbs() - half;
  if (q.maxCoeff() > 0.0) {
    const Vector3 diff = p - p.cwiseMax(-half).cwiseMin(half);
    const double d = diff.norm();
    if (outward != nullptr) *outward = diff / d;
    return d;
  }
  int k = q[1] > q[0] ? 1 : 0;
  if (q[2] > q[k]) k = 2;
  if (outward != nullptr) {
    *outward = Vector3::Zero();
    (*outward)[k] = p[k] < 0.0 ? -1.0 : 1.0;
  }
  return q[k];
}

/// Sphere of radius r centred on the origin.
inline double SphereSignedDistance(double radius, const Vector3& p, Vector3* outward) {
  const double n = p.norm();
  if (outward != nullptr) *outward = n > 0.0 ? Vector3(p / n) : Vector3::UnitZ();
  return n - radius;
}

/// Capped cylinder of radius r and half height hh, axis z, centred on the origin.
double CylinderSignedDistance(double radius, double half_height, const Vector3& p, Vector3* outward);
/// Ellipsoid with semi-axes `axes` centred on the origin: exact (closest point by a safeguarded root search on the
/// Lagrange parameter), for points inside, outside and on the surface.
double EllipsoidSignedDistance(const Vector3& axes, const Vector3& p, Vector3* outward);
/// The closest point on the ellipsoid surface to p.
Vector3 EllipsoidClosestPoint(const Vector3& axes, const Vector3& p);

/// The signed distance of a point in the frame of a primitive (box, cylinder, sphere, ellipsoid).
double PrimitiveSignedDistance(const Geometry& g, const Vector3& p, Vector3* outward);

/// The point of a sphere or an ellipsoid (the given kinds only) farthest along `direction`.
Vector3 SmoothSupportPoint(const Geometry& g, const Vector3& direction);

/// True when the mesh is closed and consistently oriented: every directed edge a->b is used as often as b->a (so
/// the surface has no boundary and the divergence theorem applies). Edges shared by four triangles, where two
/// sheets touch, are allowed.
bool IsClosedMesh(const TriangleMesh& mesh);

/// Outward unit face normals (zero for degenerate triangles).
std::vector<Vector3> FaceNormals(const TriangleMesh& mesh);

/// Outward angle-weighted vertex normals (unit; zero for unused vertices).
std::vector<Vector3> VertexNormals(const TriangleMesh& mesh);

/// The indices of the mesh vertices that are extreme along at least one of `directions` quasi-uniform directions:
/// vertices of the convex hull (all of them but those with a tiny normal cone), sorted. The six axis directions
/// are always among them.
std::vector<int> SupportVertices(const TriangleMesh& mesh, int directions);

/// `count` quasi-uniform unit directions (a Fibonacci lattice on the sphere), deterministic.
std::vector<Vector3> FibonacciDirections(int count);

/// Exact signed distance to a triangle mesh through a bounding-volume hierarchy: the distance to the closest
/// triangle, signed with the angle-weighted pseudo-normal of the closest feature (face, edge or vertex), which is
/// correct for closed meshes; the outward normal is the direction from the closest point (the pseudo-normal on
/// the surface). Immutable after construction, so queries are thread-safe.
class MeshDistance {
 public:
  explicit MeshDistance(const TriangleMesh& mesh);
  double SignedDistance(const Vector3& p, Vector3* outward) const;
  const Vector3& min() const { return min_; }
  const Vector3& max() const { return max_; }

 private:
  struct Node {
    Vector3 lo, hi;
    std::int32_t left = -1, right = -1;  ///< children (inner nodes)
    std::int32_t first = 0, count = 0;   ///< triangle range in order_ (leaves: count > 0)
  };
  struct Tri {
    std::array<Vector3, 3> v;
    /// Pseudo-normals: [0] face, [1..3] vertices a, b, c, [4..6] edges ab, bc, ca.
    std::array<Vector3, 7> pseudo;
  };
  int Build(int first, int count, std::vector<Vector3>& centroids, int depth);

  std::vector<Tri> tris_;
  std::vector<std::int32_t> order_;
  std::vector<Node> nodes_;
  Vector3 min_ = Vector3::Zero(), max_ = Vector3::Zero();
};

}  // namespace world_internal
}  // namespace dexplan
