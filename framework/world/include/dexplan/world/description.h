#pragma once
/// @file
/// What the world of a task is made of, in the world's own terms: the object's shape, its surface points and mass
/// properties, the environment's bodies, friction and the external wrench. The config layer translates a task
/// file's `object:`, `environment:` and `physics:` sections into a WorldDescription; the world builds from it and
/// knows nothing of file formats.

#include <optional>
#include <string>
#include <vector>

#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/types.h"

namespace dexplan {

/// A geometric shape of the object or of an environment body.
struct Geometry {
  enum class Kind { kBox, kCylinder, kSphere, kEllipsoid, kMesh };
  Kind kind = Kind::kBox;
  /// Box: full side lengths; cylinder: (radius, radius, height); sphere: (r, r, r); ellipsoid: semi-axes;
  /// mesh: the scale on each axis.
  Vector3 size = Vector3::Ones();
  /// Mesh file (absolute path), for kMesh.
  std::string mesh_file;
  /// Where the shape was described (a task file position), for errors about it; unknown when built in code.
  SourceLocation where;
};
/// "box", "cylinder", ...
const char* GeometryKindName(Geometry::Kind kind);
/// "box 1 x 4 x 4", "mesh banana.stl (scale 0.75)", ...
std::string DescribeGeometry(const Geometry& g);

struct ObjectDescription {
  Geometry geometry;
  /// Number of surface points to sample, or the most to keep from surface_points_file.
  int surface_points = 100;
  /// CSV of surface points in the original planner's format (x, y, z, nx, ny, nz per line, for the unit shape);
  /// empty to sample the shape.
  std::string surface_points_file;
  bool negate_normals = false;
  /// Points of surface_points_file that lie off the object: an error (false), or dropped (true: for the original
  /// planner's task folders, whose importer notes each one, see SurfacePointsOffTheObject) when they are within
  /// the object's size (its bounding box diagonal) of its surface; further ones are errors either way.
  bool drop_surface_points_off_object = false;
  /// Surface points whose normal n has n . d > 0.9 for one of these d are dropped.
  std::vector<Vector3> disabled_normal_directions;
  /// When set: sample the surface points evenly along the object's outline in the plane through its origin with
  /// this normal (object frame), for planar hands such as the DDHand, instead of over its whole surface.
  std::optional<Vector3> surface_points_plane;
  double mass = 1.0;
  /// The 6x6 spatial inertia; empty to derive it from the shape with uniform density.
  std::optional<Matrix6> inertia;
};

struct EnvironmentBody {
  Geometry geometry;
  Pose pose;
};

struct PhysicsDescription {
  double robot_friction = 0.8;
  double environment_friction = 0.3;
  /// External wrench on the object in the world frame, about the object origin (gravity).
  Wrench weight = (Wrench() << 0, 0, -1, 0, 0, 0).finished();
  /// Environment contacts are the object surface samples whose gap is below this (object units, > 0): the task's
  /// length resolution. The search's and the verifier's length tolerances are multiples of it (see
  /// kDefaultContactThreshold).
  double contact_threshold = kDefaultContactThreshold;
};

struct WorldDescription {
  ObjectDescription object;
  std::vector<EnvironmentBody> environment;
  PhysicsDescription physics;
};

}  // namespace dexplan
