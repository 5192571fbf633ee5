#pragma once
/// @file
/// The manipulated object: its shape, candidate robot contacts (surface points), the samples used to detect its
/// environment contacts, and its mass properties and friction.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dexplan/world/description.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/random.h"
#include "dexplan/sdk/types.h"
#include "dexplan/world/geometry.h"

namespace dexplan {

/// The most points (non-blank lines) a surface points file may hold, and its largest size.
constexpr std::size_t kMaxSurfacePointRows = 1000000;
constexpr std::uintmax_t kMaxSurfacePointFileBytes = 256u << 20;
/// How far from length 1 a surface point file's normal may be.
constexpr double kSurfaceNormalTolerance = 1e-3;

/// A check of each surface point against the object it is for.
struct SurfacePointCheck {
  /// The signed distance of a (scaled) point to the object's surface, in the object frame.
  std::function<double(const Vector3&)> signed_distance;
  /// The largest distance allowed, and how it was chosen (for the message).
  double tolerance = 0.0;
  std::string tolerance_doc;
  /// Null: a point off the object is a ConfigError. Otherwise each such point no further than drop_limit from the
  /// surface is dropped and its error added here; one further is still a ConfigError (the file is not for this
  /// object, or its numbers are broken).
  std::vector<ConfigError>* off_object = nullptr;
  double drop_limit = 0.0;
  /// > 0: each normal is also checked to point into the object (the signed distance this far along it is below
  /// the point's own); when most point out, the file needs negate (or does not), a ConfigError.
  double normal_probe = 0.0;
};

/// Reads surface points in the original planner's CSV format: one `x, y, z, nx, ny, nz` per line in the object
/// frame of the unit shape (the unit cube with coordinates in [-0.5, 0.5], unit semi-axes, a cylinder of radius 1
/// and height 1, or the mesh's own frame), no header; blank lines are skipped. Each position is multiplied by
/// `scale` per axis; normals are normalised after `negate` flips them (the file's normals point into the object
/// unless negate is needed); points with n . d > 0.9 for a disabled direction d are dropped.
/// Every other line must be 6 finite numbers with a unit normal (within kSurfaceNormalTolerance), and, with
/// `on_surface`, a position on the object's surface within its tolerance, and most normals pointing into it.
/// @throws ConfigError (the file, line and column) for a line that breaks these rules; InputError when the file
///         cannot be read or yields no point.
std::vector<ContactPoint> ReadSurfacePointCsv(const std::string& file, const Vector3& scale, bool negate,
                                              const std::vector<Vector3>& disabled_normal_directions,
                                              const SurfacePointCheck* on_surface = nullptr);

/// The tolerance of ObjectModel::Build's check that surface points lie on the object: the larger of 2.5 contact
/// thresholds (the search's penetration limit) and 5% of the object's bounding-box diagonal (for points taken
/// from a finer or coarser mesh than the one loaded).
double SurfacePointTolerance(const Vector3& bounding_box_size, double contact_threshold);

/// The per-axis scale that maps a shape's unit CSV onto it: box sides, ellipsoid semi-axes, (r, r, h) for a
/// cylinder, the mesh scale for a mesh.
Vector3 UnitCsvScale(const Geometry& geometry);

/// The points of spec.surface_points_file that ObjectModel::Build finds off the object (with the contact threshold
/// of the task), each as the error it would be, in file order. Loads the mesh of a mesh object.
/// @throws what ObjectModel::Build throws for the mesh and for lines that are not points.
std::vector<ConfigError> SurfacePointsOffTheObject(const ObjectDescription& spec, double contact_threshold);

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
