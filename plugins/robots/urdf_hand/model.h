#pragma once
// The URDF hand's own kinematic tree, read from a URDF file with urdfdom: links with their collision and visual
// geometry, joints (revolute, continuous, prismatic, fixed) with their origins, axes, limits and mimic relations.
// Lengths are in URDF metres; nothing here knows the task's units or the hand's world pose.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <dexplan/sdk/errors.h>

namespace urdf_hand {

using Vector3 = Eigen::Vector3d;
using Transform = Eigen::Isometry3d;

struct Geometry {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind = Kind::kBox;
  /// Box: the sides; cylinder: (radius, radius, length along z); sphere: (r, r, r); mesh: the sides of its
  /// bounding box (scaled), whose centre is `origin` * mesh_center.
  Vector3 size = Vector3::Zero();
  /// The element's origin in its link's frame; for a mesh, its bounding box's centre is at origin * mesh_center.
  Transform origin = Transform::Identity();
  std::string mesh_file;  ///< the mesh's path as resolved (meshes only)
  Vector3 mesh_scale = Vector3::Ones();
  Vector3 mesh_center = Vector3::Zero();
  /// Where the element sits in its link frame, as a box: centre pose and sides (meshes as their bounding box).
  Transform BoxPose() const;
};

struct Link {
  std::string name;
  int parent_joint = -1;  ///< -1 for the root
  std::vector<int> child_joints;
  std::vector<Geometry> collisions;
  std::vector<Geometry> visuals;
};

struct Joint {
  enum class Type { kRevolute, kContinuous, kPrismatic, kFixed };
  std::string name;
  Type type = Type::kFixed;
  int parent_link = -1;
  int child_link = -1;
  Transform origin = Transform::Identity();  ///< child frame at zero, in the parent link's frame
  Vector3 axis = Vector3::UnitX();           ///< unit, in the joint (child) frame
  double lower = 0.0, upper = 0.0;           ///< continuous: -inf, inf; fixed: 0, 0
  double velocity = 0.0;                     ///< the <limit velocity=...> (rad/s or m/s); 0 where it gives none
  int mimic = -1;                            ///< the joint it follows, or -1
  double multiplier = 1.0, offset = 0.0;     ///< value = multiplier * master + offset

  bool Moves() const { return type != Type::kFixed; }
  /// The child frame in the parent's for joint value q.
  Transform Motion(double q) const;
};

struct Model {
  std::string file;  ///< the URDF file, as named in messages
  std::string name;  ///< the robot's name
  std::vector<Link> links;
  std::vector<Joint> joints;
  int root = 0;

  int FindLink(const std::string& link_name) const;
  int FindJoint(const std::string& joint_name) const;
  std::vector<std::string> LinkNames() const;
  std::vector<std::string> JointNames() const;
  /// True when link `ancestor` is `link` or above it.
  bool IsAncestor(int ancestor, int link) const;
  /// The joints from the root down to `link`, root first.
  std::vector<int> PathTo(int link) const;
};

/// Reads the URDF file at `path`. Every problem is an error naming the file and the element, at `where` (the
/// config value that named the file): a ConfigError (an InputError, exit 2) when the file cannot be read (or is a
/// folder) or is not a valid URDF (malformed XML, a revolute or prismatic joint without limits or with lower >
/// upper, a mimic joint of an unknown joint, a link with two parent joints or apart from the root's tree, a mesh
/// that is missing, not a file or unreadable, a package:// URI, any element urdfdom logs an error about and drops).
/// The message gives the URDF's line ("URDF hand.urdf:12: joint 'j': ...") where the element's opening tag can be
/// found in the text, and the line of malformed XML.
Model LoadModel(const std::string& path, const dexplan::SourceLocation& where);
/// The same from the URDF text; `file` names it in messages and meshes are resolved relative to its folder.
Model ParseModel(const std::string& xml, const std::string& file, const dexplan::SourceLocation& where);

}  // namespace urdf_hand
