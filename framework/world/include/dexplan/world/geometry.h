#pragma once
/// @file
/// Triangle meshes: loading with assimp, tessellating primitives, and area-weighted surface sampling.

#include <cstddef>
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

/// The most triangles a mesh file may have.
constexpr std::size_t kMaxMeshTriangles = 2000000;
/// The largest coordinate (after scaling) of a mesh vertex.
constexpr double kMaxMeshCoordinate = 1e9;

/// Loads any mesh format assimp reads (STL, OBJ, PLY, DAE, glTF, ...), merging all sub-meshes, triangulated, with
/// identical vertices joined (STL normals dropped first so that the vertex set is watertight), scaled uniformly.
/// @throws InputError naming the file and the reason when it cannot be read, is damaged (faces referring to missing
///         vertices), has vertices that are not finite or beyond kMaxMeshCoordinate, has no triangles, no area or
///         more than kMaxMeshTriangles triangles, or when `scale` is not > 0.
TriangleMesh LoadMesh(const std::string& file, double scale);

/// A tessellation of a primitive (box, cylinder, sphere, ellipsoid), centred on its frame; `resolution` is the
/// number of segments around curved surfaces.
TriangleMesh TessellatePrimitive(const Geometry& geometry, int resolution = 32);

/// `count` points sampled uniformly by area on the surface of a shape (exactly, for primitives; on the triangles,
/// for meshes), with inward unit normals (pointing into the body).
std::vector<ContactPoint> SampleSurfaceByArea(const Geometry& geometry, const TriangleMesh& mesh, int count,
                                              Rng& rng);

}  // namespace dexplan
