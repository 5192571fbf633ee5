#pragma once
/// @file
/// Triangle meshes: loading with assimp, tessellating primitives, and area-weighted surface sampling.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "dexplan/world/description.h"
#include "dexplan/sdk/random.h"
#include "dexplan/sdk/types.h"

namespace dexplan {

/// A triangle mesh in its own frame. Triangles are counter-clockwise seen from outside (outward normals).
struct TriangleMesh {
  std::vector<Vector3> vertices;
  std::vector<Eigen::Vector3i> triangles;

  bool empty() const { return triangles.empty(); }
  /// Total surface area.
  double Area() const;
  /// Enclosed volume (divergence theorem; meaningful for closed meshes).
  double Volume() const;
  /// Axis-aligned bounds.
  Vector3 Min() const;
  Vector3 Max() const;
};

/// Loads any mesh format assimp reads (STL, OBJ, PLY, DAE, glTF, ...), merging all sub-meshes, triangulated, with
/// identical vertices joined (STL normals dropped first so that the vertex set is watertight), scaled uniformly.
/// @throws InputError naming the file and assimp's reason when it cannot be read or has no triangles.
TriangleMesh LoadMesh(const std::string& file, double scale);

/// A tessellation of a primitive (box, cylinder, sphere, ellipsoid), centred on its frame; `resolution` is the
/// number of segments around curved surfaces.
TriangleMesh TessellatePrimitive(const Geometry& geometry, int resolution = 32);

/// `count` points sampled uniformly by area on the surface of a shape (exactly, for primitives; on the triangles,
/// for meshes), with inward unit normals (pointing into the body).
std::vector<ContactPoint> SampleSurfaceByArea(const Geometry& geometry, const TriangleMesh& mesh, int count,
                                              Rng& rng);

}  // namespace dexplan
