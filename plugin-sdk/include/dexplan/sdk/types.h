#pragma once
/// @file
/// The shared value types of dexplan: poses, twists, wrenches, contact points, contact modes and robot contacts.
///
/// Conventions, used everywhere in dexplan and by every plugin:
/// - A pose is the object (or a body) frame expressed in the world frame; as a 7-vector it is
///   [x y z qx qy qz qw].
/// - Twists and wrenches put the linear part first: twist = (v, w), wrench = (f, tau). An object's body twist is
///   expressed in the object frame.
/// - A contact point is expressed in the object frame. Its normal is a unit vector pointing INTO the object: the
///   direction in which the finger or the environment can push the object. A contact point's velocity v_c
///   separates the contact when normal . v_c > 0.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dexplan/sdk/export.h"
#include "dexplan/sdk/version.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Vector7 = Eigen::Matrix<double, 7, 1>;
using Matrix3 = Eigen::Matrix3d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;

/// The environment-contact threshold (in the task's length unit) that dexplan's default length tolerances are tuned
/// for. A task's contact threshold is its length resolution: the search's and the verifier's length tolerances are
/// their defaults times threshold / kDefaultContactThreshold, so that a task scaled as a whole plans the same, scaled.
constexpr double kDefaultContactThreshold = 0.02;

/// A body twist (v, w), linear part first.
using Twist = Vector6;
/// A wrench (f, tau), linear part first.
using Wrench = Vector6;

/// A rigid transform: a frame's position and orientation in its parent frame (usually the world).
struct DEXPLAN_SDK_API Pose {
  Vector3 position = Vector3::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

  Pose() = default;
  Pose(const Vector3& p, const Eigen::Quaterniond& q) : position(p), orientation(q) {}

  /// From [x y z qx qy qz qw]; the quaternion is normalised.
  static Pose FromVector(const Vector7& v) {
    Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
    return Pose(v.head<3>(), q.normalized());
  }
  /// As [x y z qx qy qz qw].
  Vector7 ToVector() const {
    Vector7 v;
    v << position, orientation.x(), orientation.y(), orientation.z(), orientation.w();
    return v;
  }
  Matrix3 Rotation() const { return orientation.toRotationMatrix(); }
  Eigen::Isometry3d ToIsometry() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Rotation();
    t.translation() = position;
    return t;
  }
  Pose Inverse() const {
    const Eigen::Quaterniond qi = orientation.conjugate();
    return Pose(-(qi * position), qi);
  }
  Pose operator*(const Pose& other) const {
    return Pose(position + orientation * other.position, (orientation * other.orientation).normalized());
  }
  /// A point of this frame expressed in the parent frame.
  Vector3 TransformPoint(const Vector3& p) const { return position + orientation * p; }
  /// A direction of this frame expressed in the parent frame.
  Vector3 RotateVector(const Vector3& v) const { return orientation * v; }
  /// True when every number is finite and the quaternion has unit norm (within tol).
  bool IsValid(double tol = 1e-6) const {
    return position.allFinite() && orientation.coeffs().allFinite() && std::abs(orientation.norm() - 1.0) <= tol;
  }
};

/// A point contact on the object, in the object frame.
struct DEXPLAN_SDK_API ContactPoint {
  Vector3 position = Vector3::Zero();
  /// Unit normal pointing into the object (the direction in which the contact can push the object).
  Vector3 normal = Vector3::UnitZ();
  /// For environment contacts: the gap between object and environment at this point, positive when separated,
  /// negative when penetrating. Zero for robot contacts and surface points.
  double signed_distance = 0.0;

  ContactPoint() = default;
  ContactPoint(const Vector3& p, const Vector3& n, double d = 0.0) : position(p), normal(n), signed_distance(d) {}
  bool IsValid(double tol = 1e-6) const {
    return position.allFinite() && normal.allFinite() && std::isfinite(signed_distance) &&
           std::abs(normal.norm() - 1.0) <= tol;
  }
};

/// Whether an environment contact is kept (contacting) or breaks (separating) during a motion.
enum class ContactState : std::uint8_t { kContacting = 0, kSeparating = 1 };

/// The sliding direction of a contacting contact: the signs of its tangential velocity along the contact frame's x
/// and y axes, each -1, 0 or +1. (0, 0) means sticking.
struct DEXPLAN_SDK_API SlidingDirection {
  std::int8_t x = 0;
  std::int8_t y = 0;
  bool IsSticking() const { return x == 0 && y == 0; }
  bool operator==(const SlidingDirection& o) const { return x == o.x && y == o.y; }
  bool operator!=(const SlidingDirection& o) const { return !(*this == o); }
};

/// The contact mode of a set of environment contacts.
///
/// A contacting/separating ("CS") mode gives each contact's state and leaves tangential motion free. A full mode
/// adds each contacting contact's sliding direction; separating contacts have (0, 0) there.
struct DEXPLAN_SDK_API ContactMode {
  std::vector<ContactState> states;
  /// Empty for a CS mode; otherwise one entry per contact.
  std::vector<SlidingDirection> sliding;

  ContactMode() = default;
  explicit ContactMode(std::vector<ContactState> s, std::vector<SlidingDirection> sl = {})
      : states(std::move(s)), sliding(std::move(sl)) {}
  static ContactMode AllContacting(std::size_t n) { return ContactMode(std::vector<ContactState>(n)); }
  /// Every contact contacting and sticking.
  static ContactMode AllSticking(std::size_t n) {
    return ContactMode(std::vector<ContactState>(n), std::vector<SlidingDirection>(n));
  }
  std::size_t size() const { return states.size(); }
  bool IsCsOnly() const { return sliding.empty(); }
  bool IsContacting(std::size_t i) const { return states[i] == ContactState::kContacting; }
  bool operator==(const ContactMode& o) const { return states == o.states && sliding == o.sliding; }
  bool operator!=(const ContactMode& o) const { return !(*this == o); }
  /// "0110" for a CS mode; "0110|+0,00,..." with sliding signs for a full mode.
  std::string ToString() const;
};

/// Where each finger of a robot touches the object: one entry per finger, std::nullopt for a finger that is not in
/// contact. Points are in the object frame and normals point into the object.
struct DEXPLAN_SDK_API RobotContacts {
  std::vector<std::optional<ContactPoint>> fingers;

  RobotContacts() = default;
  explicit RobotContacts(std::size_t num_fingers) : fingers(num_fingers) {}
  std::size_t size() const { return fingers.size(); }
  std::size_t NumActive() const {
    std::size_t n = 0;
    for (const auto& f : fingers) n += f.has_value() ? 1 : 0;
    return n;
  }
  bool IsActive(std::size_t finger) const { return fingers[finger].has_value(); }
};

/// The object's mass properties, friction and the external wrench acting on it.
struct DEXPLAN_SDK_API ObjectProperties {
  double mass = 1.0;
  /// The 6x6 spatial inertia about the object frame, ordered like a twist (linear first).
  Matrix6 inertia = Matrix6::Identity();
  double robot_friction = 0.8;        ///< friction coefficient between fingers and object
  double environment_friction = 0.3;  ///< friction coefficient between environment and object
  /// The external wrench in the world frame, taken about the object origin (gravity, usually).
  Wrench external_wrench_world = (Wrench() << 0, 0, -1, 0, 0, 0).finished();
};

/// A collision shape, centred on its own frame: a sphere (radius), a box (full side lengths), a cylinder or capsule
/// (radius and length along z) or an ellipsoid (semi-axes).
struct DEXPLAN_SDK_API Shape {
  enum class Kind : std::uint8_t { kSphere, kBox, kCylinder, kCapsule, kEllipsoid };
  Kind kind = Kind::kSphere;
  Vector3 size = Vector3::Ones();

  static Shape Sphere(double radius) { return {Kind::kSphere, Vector3::Constant(radius)}; }
  static Shape Box(const Vector3& sides) { return {Kind::kBox, sides}; }
  static Shape Cylinder(double radius, double length) { return {Kind::kCylinder, Vector3(radius, radius, length)}; }
  static Shape Capsule(double radius, double length) { return {Kind::kCapsule, Vector3(radius, radius, length)}; }
  static Shape Ellipsoid(const Vector3& semi_axes) { return {Kind::kEllipsoid, semi_axes}; }
};


/// Joint values of a robot over a sequence of steps.
struct DEXPLAN_SDK_API JointTrajectory {
  std::vector<std::string> joint_names;
  /// One vector of joint values per step, each of size joint_names.size().
  std::vector<VectorX> positions;
};

/// One step of a manipulation plan: where the object is, how it touches the environment, where the fingers are.
struct DEXPLAN_SDK_API PlanStep {
  Pose object_pose;
  /// Environment contacts at object_pose (object frame).
  std::vector<ContactPoint> environment_contacts;
  /// The mode of those contacts during the motion from this step to the next.
  ContactMode environment_mode;
  RobotContacts robot_contacts;
  /// True when fingers are being relocated at this step (the object holds still).
  bool relocation = false;
  /// Contact forces found by the mechanics check, object frame (empty when not computed).
  std::vector<Vector3> environment_forces;
  std::vector<Vector3> robot_forces;
};

DEXPLAN_SDK_NAMESPACE_END
