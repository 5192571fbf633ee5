#pragma once
/// @file
/// The robot interface (appendix I-B): fingertips, their contact force model, kinematics, collision, and the
/// optional relocation planner, contact sampler, joint-trajectory export and visual geometry.
///
/// A robot manipulates the object only with its fingertips. Where the fingertips are is given as RobotContacts:
/// for each finger, a point on the object surface (object frame) or nothing. The robot decides whether it can reach
/// those contacts (inverse kinematics or a workspace test), whether it collides with the world there, and which
/// point contacts model the force each fingertip can apply (point, patch or line).

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dexplan/sdk/plugin.h"
#include "dexplan/sdk/random.h"
#include "dexplan/sdk/termination.h"
#include "dexplan/sdk/types.h"
#include "dexplan/sdk/world.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

/// How a fingertip's contact force is modelled (appendix I-B.1).
enum class ContactModel : std::uint8_t {
  kPoint,  ///< the fingertip point itself, with friction
  kPatch,  ///< 3 points on an equilateral triangle of the patch radius, perpendicular to the normal
  kLine,   ///< 2 points at the ends of a line segment (a rod fingertip)
};
DEXPLAN_SDK_API const char* ContactModelName(ContactModel model);

/// A request to move fingers from one set of contacts to another while the object holds still.
struct DEXPLAN_SDK_API RelocationRequest {
  Pose object_pose;
  RobotContacts from;
  RobotContacts to;
};

/// What a relocation planner decided.
enum class RelocationStatus : std::uint8_t {
  kNoPath,    ///< there is no path; RelocationPath::failure says why
  kFound,     ///< the path is in the RelocationPath
  kDeadline,  ///< the deadline passed before the planner decided
};
/// "no path", "found", "deadline".
DEXPLAN_SDK_API const char* RelocationStatusName(RelocationStatus status);

/// A relocation path: for each finger, its fingertip positions (world frame) from the old contact to the new one
/// (empty for fingers that do not move), and the joint values along it where the robot has joints. The fingers
/// move one after another in `order` (joint_waypoints follow it): each finger's waypoints, with the fingers before
/// it on their new contacts and those after it on their old ones.
struct DEXPLAN_SDK_API RelocationPath {
  RelocationStatus status = RelocationStatus::kNoPath;
  std::string failure;  ///< why there is no path (kNoPath); empty otherwise
  std::vector<std::vector<Vector3>> fingertip_waypoints;
  std::vector<VectorX> joint_waypoints;
  /// The order the fingers move in, every finger index once; empty for RelocationOrder(request). A planner may
  /// lift fingers before placing new ones (RelocationOrder(request, false)) where placing first has no path; the
  /// search then checks that the fingers that stay hold the object alone.
  std::vector<int> order;

  bool found() const { return status == RelocationStatus::kFound; }
  /// No path, because of `why` (what blocks which finger).
  static RelocationPath NoPath(std::string why);
  /// The deadline passed before the planner decided.
  static RelocationPath DeadlinePassed();
};

/// Positions and normals that differ by at most this are the same contact (object frame; positions relative to
/// their distance from the origin, where that exceeds 1).
constexpr double kSameContactTolerance = 1e-9;

/// Whether a finger's contact changes from `before` to `after`: it is placed or lifted, or its point moves or its
/// normal turns by more than kSameContactTolerance. The one test of "does this finger move" for relocation
/// planners, the relocation order and the verifier.
DEXPLAN_SDK_API bool ContactChanged(const std::optional<ContactPoint>& before, const std::optional<ContactPoint>& after);

/// One step of a plan, as the joint-trajectory export sees it: the object's pose, the fingers in contact, and
/// the fingers travelling between contacts (relocation waypoints), which touch nothing.
struct DEXPLAN_SDK_API ExecutionStep {
  Pose object_pose;
  RobotContacts contacts;
  /// Empty, or one entry per finger: the world position of a finger that is moving through free space at this
  /// step (its contact, if any, is ignored). The export puts such a fingertip there, with no contact-force offset.
  std::vector<std::optional<Vector3>> free_fingertips;
};

/// The order in which a relocation moves its fingers, every finger index once: first the fingers placed from rest
/// (no old contact, a new one), so that nothing is lifted before they hold (the mechanics check a relocation with
/// them present), then all the others; each group in finger order. With `placed_first` false, the placed fingers
/// come last instead. Fingers that do not move are listed too; they have no waypoints.
DEXPLAN_SDK_API std::vector<int> RelocationOrder(const RelocationRequest& request, bool placed_first = true);

/// True when `order` lifts or moves a finger that had a contact before placing one that had none: the fingers
/// that stay must then hold the object without the placed ones.
DEXPLAN_SDK_API bool LiftsBeforePlacing(const RelocationRequest& request, const std::vector<int>& order);

/// Where position control should command one finger at one step of a joint export (appendix equation 7).
struct DEXPLAN_SDK_API FingertipTarget {
  enum class Kind : std::uint8_t {
    kRest,     ///< the finger touches nothing and travels nowhere: its rest posture
    kFree,     ///< a relocation waypoint: `aim` is the fingertip's world position, with no force offset
    kContact,  ///< on a contact: `aim` is pushed into the object, `surface` is the contact point itself
  };
  Kind kind = Kind::kRest;
  /// World frame. For a contact, the contact point moved `contact_offset` (desired force / contact stiffness)
  /// along its normal into the object, so that position control presses with the desired force.
  Vector3 aim = Vector3::Zero();
  /// World frame, kContact only: the contact point, which a finger that cannot reach `aim` is commanded to.
  Vector3 surface = Vector3::Zero();
};

/// The target of `finger` at `step` (equation 7 with this offset), for a finger whose reference point sits
/// `standoff` outside its contact along the outward normal (Robot::FingertipStandoff): a contact's `aim` and
/// `surface` are both moved out by it. @pre finger < step.contacts.size().
DEXPLAN_SDK_API FingertipTarget ExecutionTarget(const ExecutionStep& step, std::size_t finger, double contact_offset,
                                                double standoff = 0.0);

/// The joint export of a robot whose fingers each have their own joints: for every step, each finger's joint values
/// at its ExecutionTarget, one finger after another in the row. `solve(finger, world_point)` gives a finger's joint
/// values with its fingertip at a world point, or nothing where it cannot reach; a contact is tried at its aim, then
/// at the contact point itself. `rest(finger)` gives the values of a finger at rest; `standoff(finger)`, when
/// given, each finger's Robot::FingertipStandoff (default 0).
/// @throws ContractError naming the robot, the step, the finger and the point when a target is out of reach even at
///         the contact point: the steps of a plan that the robot's own reachability checks accepted never have one.
DEXPLAN_SDK_API JointTrajectory ExportFingerJoints(
    const Plugin& robot, const std::vector<ExecutionStep>& steps, std::vector<std::string> joint_names,
    double contact_offset, const std::function<std::optional<VectorX>(int finger, const Vector3& world_point)>& solve,
    const std::function<VectorX(int finger)>& rest, const std::function<double(int finger)>& standoff = nullptr);

/// One piece of a robot's visual geometry (Robot::VisualGeometry), for viewers: a primitive or a triangle mesh,
/// placed in the world, with a colour and opacity hint and the name of the link it draws. Nothing is checked
/// against it: it is what the plan viewer draws.
struct DEXPLAN_SDK_API VisualElement {
  enum class Kind : std::uint8_t {
    kShape,     ///< `shape`, centred on `pose` (a cylinder or capsule along the pose's z axis)
    kMesh,      ///< `vertices` and `triangles`, in the frame of `pose`
    kMeshFile,  ///< the triangle mesh in `mesh_file` (an absolute path; the formats of a task's meshes), scaled
                ///< by `mesh_scale` per axis, in the frame of `pose`: the page that draws it embeds the file
  };
  Kind kind = Kind::kShape;
  std::string link;  ///< what it draws, e.g. "finger0_distal"; not empty
  int finger = -1;   ///< the finger it belongs to, or -1 for a part of no one finger (a palm, a frame)
  Pose pose;         ///< world frame
  Shape shape;       ///< kShape (a capsule's length is that of its cylindrical part, as for collision)
  std::vector<Vector3> vertices;              ///< kMesh
  std::vector<std::array<int, 3>> triangles;  ///< kMesh: indices into `vertices`
  std::string mesh_file;                      ///< kMeshFile
  Vector3 mesh_scale = Vector3::Ones();        ///< kMeshFile
  std::uint32_t color = 0x8c96a0;             ///< hint, 0xRRGGBB
  double opacity = 1.0;  ///< hint, in (0, 1]: 1 for solid links, low for context such as a workspace

  /// A primitive at a world pose.
  static VisualElement Primitive(std::string link, int finger, const Shape& shape, const Pose& pose,
                                 std::uint32_t color, double opacity = 1.0);
  /// A cylinder (or capsule) of `radius` whose axis runs from `from` to `to` (world frame); the cylindrical part
  /// of a capsule spans the segment, its caps stand out by the radius.
  static VisualElement Segment(std::string link, int finger, const Vector3& from, const Vector3& to, double radius,
                               std::uint32_t color, double opacity = 1.0, bool capsule = false);
};

class DEXPLAN_SDK_API Robot : public Plugin {
 public:
  static constexpr const char* kInterfaceName = "dexplan::Robot";
  /// 2: ExecutionStep::free_fingertips; 3: RelocationPath::order and RelocationPath::status; 4: the optional
  /// visual geometry (Capabilities::visual_geometry, VisualGeometry, VisualElement); 5: FingertipStandoff; 6:
  /// InverseKinematics with the world; 7: JointVelocityLimits. The host loads only plugins of its own interface
  /// version: a robot built against version 6 is refused, naming both versions, until it is rebuilt (the vtable
  /// changed).
  static constexpr std::uint32_t kInterfaceVersion = 7;

  /// Which optional parts a robot provides.
  struct Capabilities {
    bool relocation_planner = false;  ///< PlanRelocation
    bool contact_sampler = false;     ///< SampleContacts (for hands whose fingers are not independent)
    bool joint_export = false;        ///< ExportJointTrajectory
    bool visual_geometry = false;     ///< VisualGeometry
  };

  ~Robot() override;

  /// Number of fingertips.
  int NumFingers() const;
  /// Number of joints (the size of InverseKinematics' result and ForwardKinematics' input).
  int NumJoints() const;
  std::vector<std::string> JointNames() const;
  /// The largest speed of each joint (rad/s for a revolute joint, length units per second for a prismatic one), in
  /// JointNames' order, +infinity where the robot does not say (a Level-3 optimiser then uses its own limit).
  /// @throws ContractError when the robot returns another number of limits, or one that is not positive.
  VectorX JointVelocityLimits() const;
  Capabilities GetCapabilities() const;
  /// The contact force model of one finger.
  ContactModel FingerContactModel(int finger) const;
  /// How far outside a contact, along its outward normal (minus the normal, which points into the object), one
  /// finger's reference point sits when it holds the contact: 0 (the default) when the reference point is the
  /// touching point itself; the tip radius for a finger whose reference point is the centre of a tip sphere that
  /// may touch anywhere on its surface. InverseKinematics places, and ForwardKinematics returns, that point.
  /// Finite and >= 0.
  double FingertipStandoff(int finger) const;

  /// The point contacts (object frame, normals into the object) that model the forces of the active fingers at
  /// these contacts, in finger order. Inactive fingers contribute nothing.
  /// @pre contacts.size() == NumFingers(), every active contact has a unit normal, object_pose is valid.
  std::vector<ContactPoint> PointContacts(const RobotContacts& contacts, const Pose& object_pose) const;

  /// Joint values that put every active fingertip on its contact with the object at object_pose (its reference
  /// point FingertipStandoff outside the contact along the normal), or nothing when
  /// the contacts cannot be reached. Inactive fingers take a rest posture.
  std::optional<VectorX> InverseKinematics(const RobotContacts& contacts, const Pose& object_pose) const;
  /// The same in a world: the joints InCollision and PlanRelocation judge these contacts by, for a robot that
  /// picks, among several solutions, one whose links are clear of the object and the environment (the default is
  /// InverseKinematics without the world). A plan's joints come from this one.
  std::optional<VectorX> InverseKinematics(const RobotContacts& contacts, const Pose& object_pose,
                                           const WorldView& world) const;
  /// World positions of every fingertip for these joint values. @pre joints.size() == NumJoints().
  std::vector<Vector3> ForwardKinematics(const VectorX& joints) const;
  /// True when the robot can hold these contacts at object_pose (IK exists, or the fingertips are inside their
  /// workspaces, including any constraint between fingers).
  bool IsReachable(const RobotContacts& contacts, const Pose& object_pose) const;
  /// True when the robot, holding these contacts, intersects the environment (or the object, for robots whose
  /// links can hit it).
  bool InCollision(const RobotContacts& contacts, const Pose& object_pose, const WorldView& world) const;
  /// The indices of the surface points that `finger` alone can reach at object_pose.
  std::vector<int> ReachableSurfacePoints(int finger, const Pose& object_pose,
                                          const std::vector<ContactPoint>& surface_points) const;

  /// Optional (Capabilities::relocation_planner): a collision-free path for the fingers that change contact.
  /// @throws ContractError when the robot has no relocation planner.
  RelocationPath PlanRelocation(const RelocationRequest& request, const WorldView& world,
                                const Deadline& deadline) const;
  /// Optional (Capabilities::contact_sampler): a random set of reachable contacts drawn from surface_points,
  /// keeping some of `current` where it can, or nothing after a bounded number of attempts.
  std::optional<RobotContacts> SampleContacts(const Pose& object_pose, const std::vector<ContactPoint>& surface_points,
                                              const RobotContacts& current, Rng& rng) const;
  /// Optional (Capabilities::joint_export): the joint trajectory that executes these steps, including the
  /// contact-force offset of appendix equation 7 (desired force / stiffness along the contact normal). A step whose
  /// fingertip target the robot cannot reach is a ContractError naming the step and the finger (ExportFingerJoints
  /// does this for robots whose fingers have their own joints), never a silently held or made-up posture.
  JointTrajectory ExportJointTrajectory(const std::vector<ExecutionStep>& steps) const;
  /// Optional (Capabilities::visual_geometry): what the robot looks like at these joint values (those of
  /// ForwardKinematics, NumJoints() of them), world frame: its links as primitives or meshes, for the plan viewer.
  /// The fingertips need not be included (the viewer draws a sphere at each contact). A robot should give the same
  /// elements, in the same order, for any joints (only their poses change), so that a viewer can move them.
  /// @throws ContractError when the robot has no visual geometry, for joints of the wrong size or not finite, and
  ///         when an element is malformed (no link name, a finger that does not exist, an invalid pose, a shape
  ///         or scale that is not positive and finite, a mesh with a triangle outside its vertices, an opacity
  ///         outside (0, 1], a colour above 0xFFFFFF).
  std::vector<VisualElement> VisualGeometry(const VectorX& joints) const;

 protected:
  Robot();

  virtual int DoNumFingers() const = 0;
  virtual int DoNumJoints() const = 0;
  /// Default: "joint_0", "joint_1", ...
  virtual std::vector<std::string> DoJointNames() const;
  /// Default: +infinity for every joint (not known).
  virtual VectorX DoJointVelocityLimits() const;
  /// Default: nothing optional.
  virtual Capabilities DoGetCapabilities() const;
  virtual ContactModel DoFingerContactModel(int finger) const = 0;
  /// Default: 0 (the reference point is the touching point).
  virtual double DoFingertipStandoff(int finger) const;
  virtual std::vector<ContactPoint> DoPointContacts(const RobotContacts& contacts, const Pose& object_pose) const = 0;
  virtual std::optional<VectorX> DoInverseKinematics(const RobotContacts& contacts, const Pose& object_pose) const = 0;
  /// Default: DoInverseKinematics.
  virtual std::optional<VectorX> DoInverseKinematicsInWorld(const RobotContacts& contacts, const Pose& object_pose,
                                                            const WorldView& world) const;
  virtual std::vector<Vector3> DoForwardKinematics(const VectorX& joints) const = 0;
  /// Default: InverseKinematics succeeds.
  virtual bool DoIsReachable(const RobotContacts& contacts, const Pose& object_pose) const;
  virtual bool DoInCollision(const RobotContacts& contacts, const Pose& object_pose, const WorldView& world) const = 0;
  /// Default: every point where the finger alone (the others inactive) is reachable.
  virtual std::vector<int> DoReachableSurfacePoints(int finger, const Pose& object_pose,
                                                    const std::vector<ContactPoint>& surface_points) const;
  virtual RelocationPath DoPlanRelocation(const RelocationRequest& request, const WorldView& world,
                                          const Deadline& deadline) const;
  virtual std::optional<RobotContacts> DoSampleContacts(const Pose& object_pose,
                                                        const std::vector<ContactPoint>& surface_points,
                                                        const RobotContacts& current, Rng& rng) const;
  virtual JointTrajectory DoExportJointTrajectory(const std::vector<ExecutionStep>& steps) const;
  virtual std::vector<VisualElement> DoVisualGeometry(const VectorX& joints) const;

 private:
  void CheckContacts(const char* method, const RobotContacts& contacts) const;
  void CheckJoints(const char* method, const std::optional<VectorX>& q) const;
  void CheckFinger(const char* method, int finger) const;
};

DEXPLAN_SDK_NAMESPACE_END
