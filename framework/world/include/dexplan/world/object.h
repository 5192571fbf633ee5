#pragma once
/// @file
/// The manipulated object: its shape, candidate robot contacts (surface points), the samples used to detect its
/// environment contacts, and its mass properties and friction.

#include <string>
#include <vector>

#include "dexplan/world/description.h"
#include "dexplan/sdk/random.h"
#include "dexplan/sdk/types.h"
#include "dexplan/world/geometry.h"

namespace dexplan {

/// Reads surface points in the original planner's CSV format: one `x, y, z, nx, ny, nz` per line in the object
/// frame of the unit shape (the unit cube with coordinates in [-0.5, 0.5], unit semi-axes, a cylinder of radius 1
/// and height 1, or the mesh's own frame), no header; lines without exactly 6 numbers are skipped. Each position is
/// multiplied by `scale` per axis; normals are normalised after `negate` flips them (the file's normals point into
/// the object unless negate is needed); points with n . d > 0.9 for a disabled direction d are dropped.
/// @throws InputError when the file cannot be read or yields no point.
std::vector<ContactPoint> ReadSurfacePointCsv(const std::string& file, const Vector3& scale, bool negate,
                                              const std::vector<Vector3>& disabled_normal_directions);

/// The per-axis scale that maps a shape's unit CSV onto it: box sides, ellipsoid semi-axes, (r, r, h) for a
/// cylinder, the mesh scale for a mesh.
Vector3 UnitCsvScale(const Geometry& geometry);

class ObjectModel {
 public:
  /// Builds the object of a task: loads the mesh, reads or samples the surface points (at most
  /// spec.surface_points, subsampled with `rng` when the file has more), builds the contact-detection samples and
  /// the mass properties (the given inertia, or that of the shape with uniform density and spec.mass).
  /// @throws InputError / ConfigError (with the task file position) for files that cannot be used.
  static ObjectModel Build(const ObjectDescription& spec, const PhysicsDescription& physics, Rng& rng);

  const Geometry& geometry() const { return geometry_; }
  /// The mesh (meshes) or a tessellation (primitives), object frame.
  const TriangleMesh& mesh() const { return mesh_; }
  /// Candidate robot contacts, object frame, normals into the object.
  const std::vector<ContactPoint>& surface_points() const { return surface_points_; }
  /// Denser samples used to detect environment contacts; for a box they include its 8 corners and points along
  /// its edges, so that a face resting on a plane yields its corners.
  const std::vector<ContactPoint>& contact_samples() const { return contact_samples_; }
  const ObjectProperties& properties() const { return properties_; }
  /// The geometric centre in the object frame (the origin for primitives; the centre of the bounds for meshes).
  const Vector3& center() const { return center_; }
  /// The radius of a sphere about the object-frame origin that contains the object.
  double bounding_radius() const { return bounding_radius_; }

 private:
  Geometry geometry_;
  TriangleMesh mesh_;
  std::vector<ContactPoint> surface_points_;
  std::vector<ContactPoint> contact_samples_;
  ObjectProperties properties_;
  Vector3 center_ = Vector3::Zero();
  double bounding_radius_ = 0.0;
};

}  // namespace dexplan
