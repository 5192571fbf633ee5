#pragma once
/// @file
/// The task file: one YAML file describing one planning problem (architecture.md section 4), loaded into a checked
/// TaskSpec. Loading is strict and all-or-nothing: an unknown key, a wrong type or an out-of-range value is a
/// ConfigError with file:line:column, and no part of a task that failed to load is used.
///
///   plugin_paths: [../my_plugins/build]          # optional; relative to this file
///   object:      {box: {size: [1, 4, 4]}, surface_points: 80}
///   environment: [{box: {size: [10, 10, 1], at: [0, 0, -0.5]}}]
///   physics:     {friction: {robot: 0.9, environment: 0.1}, weight: [0, 0, -1, 0, 0, 0]}
///   robot:       {plugin: free_spheres, config: {fingers: 3, radius: 0.15}}
///   mechanics:   {plugin: quasistatic}
///   task:        {plugin: extrinsic_dexterity}
///   optimizer:   {plugin: ceres_trajectory}       # optional
///   start: [0, 0, 2, 0, 0, 0, 1]
///   goal:  [0, -4, 4, 0, 0, 0, 1]
///   search:      {seed: 1, time_budget_s: 5, rrt: {...}, mcts: {...}}
///
/// docs/task-files.md documents every key.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dexplan/sdk/config.h"
#include "dexplan/sdk/types.h"

namespace dexplan {

/// A geometric shape of the object or of an environment body.
struct GeometrySpec {
  enum class Kind { kBox, kCylinder, kSphere, kEllipsoid, kMesh };
  Kind kind = Kind::kBox;
  /// Box: full side lengths; cylinder: (radius, radius, height); sphere: (r, r, r); ellipsoid: semi-axes;
  /// mesh: the scale on each axis.
  Vector3 size = Vector3::Ones();
  /// Mesh file (absolute path), for kMesh.
  std::string mesh_file;
  SourceLocation where;
};
const char* GeometryKindName(GeometrySpec::Kind kind);
/// "box 1 x 4 x 4", "mesh banana.stl (scale 0.75)", ...
std::string DescribeGeometry(const GeometrySpec& g);

struct ObjectSpec {
  GeometrySpec geometry;
  /// Number of surface points to sample, or the most to keep from surface_points_file.
  int surface_points = 100;
  /// CSV of surface points in the original planner's format (x, y, z, nx, ny, nz per line, for the unit shape);
  /// empty to sample the shape.
  std::string surface_points_file;
  bool negate_normals = false;
  /// Surface points whose normal n has n . d > 0.9 for one of these d are dropped.
  std::vector<Vector3> disabled_normal_directions;
  /// When set: sample the surface points evenly along the object's outline in the plane through its origin with
  /// this normal (object frame), for planar hands such as the DDHand, instead of over its whole surface.
  std::optional<Vector3> surface_points_plane;
  double mass = 1.0;
  /// The 6x6 spatial inertia; empty to derive it from the shape with uniform density.
  std::optional<Matrix6> inertia;
};

struct EnvironmentBodySpec {
  GeometrySpec geometry;
  Pose pose;
};

struct PhysicsSpec {
  double robot_friction = 0.8;
  double environment_friction = 0.3;
  /// External wrench on the object in the world frame, about the object origin (gravity).
  Wrench weight = (Wrench() << 0, 0, -1, 0, 0, 0).finished();
  /// Environment contacts are the object surface samples whose gap is below this (object units, >= 0).
  double contact_threshold = 0.02;
};

/// A plugin chosen by id, with its (not yet schema-checked) config block.
struct PluginSpec {
  std::string id;
  Config config;
  /// Where the id was written.
  SourceLocation where;
};

struct RrtSpec {
  int max_samples = 50;
  double goal_bias = 0.7;
  double goal_threshold = 0.1;
  double extend_translation = 1.0;
  double extend_rotation_deg = 120.0;
  double translation_weight = 1.0;
  double rotation_weight = 1.0;
  Vector3 bounds_lower = Vector3::Constant(-1);
  Vector3 bounds_upper = Vector3::Constant(1);
  /// Sample rotations about this axis only; nullopt = uniformly on SO(3).
  std::optional<Vector3> rotation_axis;
  /// EXTEND-FEASIBILITY-CHECK option (appendix III): keep robot contacts on the tree and resample when they fail,
  /// or accept any feasible robot contacts.
  /// chain_contacts: any contacts, preferring the held ones and those a valid relocation reaches from them.
  enum class Feasibility { kKeepContacts, kAnyContacts, kChainContacts };
  Feasibility feasibility = Feasibility::kAnyContacts;
  /// Spacing of the object trajectory handed to Level 2 (0: the Level-1 states only).
  double refine_distance = 0.0;
};

struct MctsSpec {
  double eta1 = 0.1;
  double eta2 = 0.1;
  int level1_first_iterations = 10;
  int level1_iterations = 3;
  int level2_first_iterations = 20;
  int level2_iterations = 5;
  int final_level2_first_iterations = 50;
  int final_level2_iterations = 5;
};

struct SearchSpec {
  std::uint64_t seed = 0;
  double time_budget_s = 5.0;
  RrtSpec rrt;
  MctsSpec mcts;
};

struct TaskSpec {
  /// The task file, absolute.
  std::string file;
  std::vector<std::string> plugin_paths;
  ObjectSpec object;
  std::vector<EnvironmentBodySpec> environment;
  PhysicsSpec physics;
  PluginSpec robot;
  PluginSpec mechanics;
  PluginSpec task;
  std::optional<PluginSpec> optimizer;
  Pose start;
  Pose goal;
  SearchSpec search;
};

/// Loads and checks a task file. Relative paths in it are resolved against its folder; referenced files must exist.
/// @throws InputError (unreadable file), ConfigError (anything wrong in it, with file:line:column).
TaskSpec LoadTaskFile(const std::string& path);

/// Checks an already parsed task tree (the root map of a task file); `file` is the file it came from.
TaskSpec ReadTaskSpec(const Config& root, const std::string& file);

}  // namespace dexplan
