#include "dexplan/sdk/robot.h"

#include <limits>

#include <algorithm>
#include <cmath>

DEXPLAN_SDK_NAMESPACE_BEGIN

const char* ContactModelName(ContactModel model) {
  switch (model) {
    case ContactModel::kPoint: return "point";
    case ContactModel::kPatch: return "patch";
    case ContactModel::kLine: return "line";
  }
  return "?";
}

const char* RelocationStatusName(RelocationStatus status) {
  switch (status) {
    case RelocationStatus::kNoPath: return "no path";
    case RelocationStatus::kFound: return "found";
    case RelocationStatus::kDeadline: return "deadline";
  }
  return "?";
}

RelocationPath RelocationPath::NoPath(std::string why) {
  RelocationPath path;
  path.status = RelocationStatus::kNoPath;
  path.failure = std::move(why);
  return path;
}

RelocationPath RelocationPath::DeadlinePassed() {
  RelocationPath path;
  path.status = RelocationStatus::kDeadline;
  return path;
}

bool ContactChanged(const std::optional<ContactPoint>& before, const std::optional<ContactPoint>& after) {
  if (before.has_value() != after.has_value()) return true;
  if (!before) return false;
  const double scale = std::max({1.0, before->position.norm(), after->position.norm()});
  return (before->position - after->position).norm() > kSameContactTolerance * scale ||
         (before->normal - after->normal).norm() > kSameContactTolerance;
}

FingertipTarget ExecutionTarget(const ExecutionStep& step, std::size_t finger, double contact_offset,
                                double standoff) {
  FingertipTarget target;
  if (!step.free_fingertips.empty() && step.free_fingertips[finger]) {
    target.kind = FingertipTarget::Kind::kFree;
    target.aim = *step.free_fingertips[finger];
  } else if (const auto& contact = step.contacts.fingers[finger]) {
    target.kind = FingertipTarget::Kind::kContact;
    const Vector3 out = -standoff * step.object_pose.RotateVector(contact->normal);
    target.surface = step.object_pose.TransformPoint(contact->position) + out;
    target.aim = step.object_pose.TransformPoint(contact->position + contact_offset * contact->normal) + out;
  }
  return target;
}

JointTrajectory ExportFingerJoints(const Plugin& robot, const std::vector<ExecutionStep>& steps,
                                   std::vector<std::string> joint_names, double contact_offset,
                                   const std::function<std::optional<VectorX>(int, const Vector3&)>& solve,
                                   const std::function<VectorX(int)>& rest,
                                   const std::function<double(int)>& standoff) {
  JointTrajectory trajectory;
  trajectory.joint_names = std::move(joint_names);
  trajectory.positions.reserve(steps.size());
  auto text = [](const Vector3& p) {
    return "(" + NumberText(p.x()) + ", " + NumberText(p.y()) + ", " + NumberText(p.z()) + ")";
  };
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const ExecutionStep& step = steps[s];
    std::vector<VectorX> fingers;
    Eigen::Index size = 0;
    for (std::size_t f = 0; f < step.contacts.size(); ++f) {
      const int finger = static_cast<int>(f);
      const FingertipTarget target = ExecutionTarget(step, f, contact_offset, standoff ? standoff(finger) : 0.0);
      std::optional<VectorX> joints;
      switch (target.kind) {
        case FingertipTarget::Kind::kRest: joints = rest(finger); break;
        case FingertipTarget::Kind::kFree: joints = solve(finger, target.aim); break;
        case FingertipTarget::Kind::kContact:
          joints = solve(finger, target.aim);
          if (!joints) joints = solve(finger, target.surface);
          break;
      }
      if (!joints) {
        throw ContractError(robot.Describe() + ".ExportJointTrajectory: step " + std::to_string(s) + ", finger " +
                            std::to_string(f) + ": " +
                            (target.kind == FingertipTarget::Kind::kFree ? "its free fingertip position "
                                                                         : "its contact ") +
                            text(target.kind == FingertipTarget::Kind::kFree ? target.aim : target.surface) +
                            " is out of reach");
      }
      size += joints->size();
      fingers.push_back(std::move(*joints));
    }
    VectorX row(size);
    Eigen::Index at = 0;
    for (const VectorX& j : fingers) {
      row.segment(at, j.size()) = j;
      at += j.size();
    }
    trajectory.positions.push_back(std::move(row));
  }
  return trajectory;
}

VisualElement VisualElement::Primitive(std::string link, int finger, const Shape& shape, const Pose& pose,
                                       std::uint32_t color, double opacity) {
  VisualElement e;
  e.kind = Kind::kShape;
  e.link = std::move(link);
  e.finger = finger;
  e.pose = pose;
  e.shape = shape;
  e.color = color;
  e.opacity = opacity;
  return e;
}

VisualElement VisualElement::Segment(std::string link, int finger, const Vector3& from, const Vector3& to,
                                     double radius, std::uint32_t color, double opacity, bool capsule) {
  const Vector3 axis = to - from;
  const double length = axis.norm();
  // The shape's z axis along the segment (any orientation for a segment of no length).
  const Eigen::Quaterniond turn = length > 0.0 ? Eigen::Quaterniond::FromTwoVectors(Vector3::UnitZ(), axis / length)
                                               : Eigen::Quaterniond::Identity();
  const double drawn = std::max(length, 1e-9 * std::max(1.0, radius));
  return Primitive(std::move(link), finger, capsule ? Shape::Capsule(radius, drawn) : Shape::Cylinder(radius, drawn),
                   Pose(0.5 * (from + to), turn.normalized()), color, opacity);
}

namespace {
std::string PoseText(const Pose& p) {
  const Vector7 v = p.ToVector();
  std::string s = "[";
  for (int i = 0; i < 7; ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}
}  // namespace

Robot::Robot() : Plugin(kInterfaceName) {}
Robot::~Robot() = default;

void Robot::CheckContacts(const char* method, const RobotContacts& contacts) const {
  RequireConfigured(method);
  const int n = NumFingers();
  if (contacts.size() != static_cast<std::size_t>(n)) {
    ContractViolation(method, "got contacts for " + std::to_string(contacts.size()) + " fingers, the robot has " +
                                  std::to_string(n));
  }
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    if (contacts.fingers[i] && !contacts.fingers[i]->IsValid(1e-6)) {
      ContractViolation(method, "the contact of finger " + std::to_string(i) +
                                    " is not finite or its normal is not a unit vector");
    }
  }
}

void Robot::CheckFinger(const char* method, int finger) const {
  RequireConfigured(method);
  if (finger < 0 || finger >= NumFingers()) {
    ContractViolation(method, "finger " + std::to_string(finger) + " does not exist (the robot has " +
                                  std::to_string(NumFingers()) + " fingers)");
  }
}

int Robot::NumFingers() const {
  RequireConfigured("NumFingers");
  const int n = Guarded("DoNumFingers", [&] { return DoNumFingers(); });
  if (n < 1) ContractViolation("NumFingers", "DoNumFingers returned " + std::to_string(n) + "; a robot has at least one finger");
  return n;
}

int Robot::NumJoints() const {
  RequireConfigured("NumJoints");
  const int n = Guarded("DoNumJoints", [&] { return DoNumJoints(); });
  if (n < 0) ContractViolation("NumJoints", "DoNumJoints returned " + std::to_string(n));
  return n;
}

std::vector<std::string> Robot::JointNames() const {
  RequireConfigured("JointNames");
  auto names = Guarded("DoJointNames", [&] { return DoJointNames(); });
  if (names.size() != static_cast<std::size_t>(NumJoints())) {
    ContractViolation("JointNames", "DoJointNames returned " + std::to_string(names.size()) + " names for " +
                                        std::to_string(NumJoints()) + " joints");
  }
  return names;
}

VectorX Robot::JointVelocityLimits() const {
  RequireConfigured("JointVelocityLimits");
  VectorX limits = Guarded("DoJointVelocityLimits", [&] { return DoJointVelocityLimits(); });
  if (limits.size() != NumJoints()) {
    ContractViolation("JointVelocityLimits", "DoJointVelocityLimits returned " + std::to_string(limits.size()) +
                                                 " limits for " + std::to_string(NumJoints()) + " joints");
  }
  for (Eigen::Index j = 0; j < limits.size(); ++j) {
    if (!(limits[j] > 0.0)) {
      ContractViolation("JointVelocityLimits", "joint " + std::to_string(j) + "'s velocity limit is not positive");
    }
  }
  return limits;
}

VectorX Robot::DoJointVelocityLimits() const {
  return VectorX::Constant(NumJoints(), std::numeric_limits<double>::infinity());
}

Robot::Capabilities Robot::GetCapabilities() const {
  RequireConfigured("GetCapabilities");
  return Guarded("DoGetCapabilities", [&] { return DoGetCapabilities(); });
}

ContactModel Robot::FingerContactModel(int finger) const {
  CheckFinger("FingerContactModel", finger);
  return Guarded("DoFingerContactModel", [&] { return DoFingerContactModel(finger); });
}

double Robot::FingertipStandoff(int finger) const {
  CheckFinger("FingertipStandoff", finger);
  const double d = Guarded("DoFingertipStandoff", [&] { return DoFingertipStandoff(finger); });
  if (!(std::isfinite(d) && d >= 0.0)) {
    ContractViolation("FingertipStandoff", "DoFingertipStandoff(" + std::to_string(finger) + ") returned " +
                                               NumberText(d) + "; it must be finite and >= 0");
  }
  return d;
}

std::vector<ContactPoint> Robot::PointContacts(const RobotContacts& contacts, const Pose& object_pose) const {
  CheckContacts("PointContacts", contacts);
  if (!object_pose.IsValid()) ContractViolation("PointContacts", "invalid object pose " + PoseText(object_pose));
  auto points = Guarded("DoPointContacts", [&] { return DoPointContacts(contacts, object_pose); });
  if (contacts.NumActive() > 0 && points.empty()) {
    ContractViolation("PointContacts", "DoPointContacts returned no point contacts for " +
                                           std::to_string(contacts.NumActive()) + " active fingers");
  }
  if (contacts.NumActive() == 0 && !points.empty()) {
    ContractViolation("PointContacts", "DoPointContacts returned point contacts for a robot with no active finger");
  }
  for (const auto& p : points) {
    if (!p.IsValid(1e-6)) ContractViolation("PointContacts", "DoPointContacts returned a non-finite or non-unit contact");
  }
  return points;
}

std::optional<VectorX> Robot::InverseKinematics(const RobotContacts& contacts, const Pose& object_pose) const {
  CheckContacts("InverseKinematics", contacts);
  if (!object_pose.IsValid()) ContractViolation("InverseKinematics", "invalid object pose " + PoseText(object_pose));
  auto q = Guarded("DoInverseKinematics", [&] { return DoInverseKinematics(contacts, object_pose); });
  CheckJoints("DoInverseKinematics", q);
  return q;
}

std::optional<VectorX> Robot::InverseKinematics(const RobotContacts& contacts, const Pose& object_pose,
                                                const WorldView& world) const {
  CheckContacts("InverseKinematics", contacts);
  if (!object_pose.IsValid()) ContractViolation("InverseKinematics", "invalid object pose " + PoseText(object_pose));
  auto q = Guarded("DoInverseKinematicsInWorld", [&] { return DoInverseKinematicsInWorld(contacts, object_pose, world); });
  CheckJoints("DoInverseKinematicsInWorld", q);
  return q;
}

void Robot::CheckJoints(const char* method, const std::optional<VectorX>& q) const {
  if (!q) return;
  if (q->size() != NumJoints()) {
    ContractViolation("InverseKinematics", std::string(method) + " returned " + std::to_string(q->size()) +
                                               " joint values for " + std::to_string(NumJoints()) + " joints");
  }
  if (!q->allFinite()) ContractViolation("InverseKinematics", std::string(method) + " returned non-finite joint values");
}

std::optional<VectorX> Robot::DoInverseKinematicsInWorld(const RobotContacts& contacts, const Pose& object_pose,
                                                         const WorldView&) const {
  return DoInverseKinematics(contacts, object_pose);
}

std::vector<Vector3> Robot::ForwardKinematics(const VectorX& joints) const {
  RequireConfigured("ForwardKinematics");
  if (joints.size() != NumJoints()) {
    ContractViolation("ForwardKinematics", "got " + std::to_string(joints.size()) + " joint values for " +
                                               std::to_string(NumJoints()) + " joints");
  }
  if (!joints.allFinite()) ContractViolation("ForwardKinematics", "got non-finite joint values");
  auto tips = Guarded("DoForwardKinematics", [&] { return DoForwardKinematics(joints); });
  if (tips.size() != static_cast<std::size_t>(NumFingers())) {
    ContractViolation("ForwardKinematics", "DoForwardKinematics returned " + std::to_string(tips.size()) +
                                               " fingertips for " + std::to_string(NumFingers()) + " fingers");
  }
  for (const auto& t : tips) {
    if (!t.allFinite()) ContractViolation("ForwardKinematics", "DoForwardKinematics returned a non-finite fingertip");
  }
  return tips;
}

bool Robot::IsReachable(const RobotContacts& contacts, const Pose& object_pose) const {
  CheckContacts("IsReachable", contacts);
  if (!object_pose.IsValid()) ContractViolation("IsReachable", "invalid object pose " + PoseText(object_pose));
  return Guarded("DoIsReachable", [&] { return DoIsReachable(contacts, object_pose); });
}

bool Robot::InCollision(const RobotContacts& contacts, const Pose& object_pose, const WorldView& world) const {
  CheckContacts("InCollision", contacts);
  if (!object_pose.IsValid()) ContractViolation("InCollision", "invalid object pose " + PoseText(object_pose));
  return Guarded("DoInCollision", [&] { return DoInCollision(contacts, object_pose, world); });
}

std::vector<int> Robot::ReachableSurfacePoints(int finger, const Pose& object_pose,
                                               const std::vector<ContactPoint>& surface_points) const {
  CheckFinger("ReachableSurfacePoints", finger);
  if (!object_pose.IsValid()) {
    ContractViolation("ReachableSurfacePoints", "invalid object pose " + PoseText(object_pose));
  }
  auto indices = Guarded("DoReachableSurfacePoints",
                         [&] { return DoReachableSurfacePoints(finger, object_pose, surface_points); });
  for (int i : indices) {
    if (i < 0 || static_cast<std::size_t>(i) >= surface_points.size()) {
      ContractViolation("ReachableSurfacePoints", "DoReachableSurfacePoints returned index " + std::to_string(i) +
                                                      " for " + std::to_string(surface_points.size()) + " points");
    }
  }
  return indices;
}

std::vector<int> RelocationOrder(const RelocationRequest& request, bool placed_first) {
  std::vector<int> order;
  const std::size_t n = std::max(request.from.size(), request.to.size());
  auto placed = [&](std::size_t f) {
    const bool had = f < request.from.size() && request.from.fingers[f].has_value();
    const bool has = f < request.to.size() && request.to.fingers[f].has_value();
    return !had && has;
  };
  for (const bool first_group : {true, false}) {
    for (std::size_t f = 0; f < n; ++f) {
      if (placed(f) == (first_group == placed_first)) order.push_back(static_cast<int>(f));
    }
  }
  return order;
}

bool LiftsBeforePlacing(const RelocationRequest& request, const std::vector<int>& order) {
  bool lifted = false;
  for (const int i : order) {
    const auto f = static_cast<std::size_t>(i);
    const std::optional<ContactPoint> none;
    const auto& before = f < request.from.size() ? request.from.fingers[f] : none;
    const auto& after = f < request.to.size() ? request.to.fingers[f] : none;
    if (!before && after && lifted) return true;
    if (before && ContactChanged(before, after)) lifted = true;
  }
  return false;
}

RelocationPath Robot::PlanRelocation(const RelocationRequest& request, const WorldView& world,
                                     const Deadline& deadline) const {
  CheckContacts("PlanRelocation", request.from);
  CheckContacts("PlanRelocation", request.to);
  if (!GetCapabilities().relocation_planner) ContractViolation("PlanRelocation", "this robot has no relocation planner");
  auto path = Guarded("DoPlanRelocation", [&] { return DoPlanRelocation(request, world, deadline); });
  if (path.found() && path.fingertip_waypoints.size() != static_cast<std::size_t>(NumFingers())) {
    ContractViolation("PlanRelocation", "DoPlanRelocation returned waypoints for " +
                                            std::to_string(path.fingertip_waypoints.size()) + " fingers");
  }
  if (path.found() && !path.order.empty()) {
    std::vector<int> sorted = path.order;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t k = 0; k < sorted.size(); ++k) {
      if (sorted.size() != static_cast<std::size_t>(NumFingers()) || sorted[k] != static_cast<int>(k)) {
        ContractViolation("PlanRelocation", "DoPlanRelocation's order does not list every finger once");
      }
    }
  }
  if (path.status == RelocationStatus::kNoPath && path.failure.empty()) {
    ContractViolation("PlanRelocation", "DoPlanRelocation found no path but gave no reason");
  }
  return path;
}

std::optional<RobotContacts> Robot::SampleContacts(const Pose& object_pose,
                                                   const std::vector<ContactPoint>& surface_points,
                                                   const RobotContacts& current, Rng& rng) const {
  CheckContacts("SampleContacts", current);
  if (!GetCapabilities().contact_sampler) ContractViolation("SampleContacts", "this robot has no contact sampler");
  auto sample = Guarded("DoSampleContacts", [&] { return DoSampleContacts(object_pose, surface_points, current, rng); });
  if (sample) CheckContacts("SampleContacts (result)", *sample);
  return sample;
}

JointTrajectory Robot::ExportJointTrajectory(const std::vector<ExecutionStep>& steps) const {
  RequireConfigured("ExportJointTrajectory");
  if (!GetCapabilities().joint_export) ContractViolation("ExportJointTrajectory", "this robot has no joint export");
  for (const auto& s : steps) {
    CheckContacts("ExportJointTrajectory", s.contacts);
    if (!s.free_fingertips.empty() && s.free_fingertips.size() != static_cast<std::size_t>(NumFingers())) {
      ContractViolation("ExportJointTrajectory", "a step has " + std::to_string(s.free_fingertips.size()) +
                                                     " free fingertips for " + std::to_string(NumFingers()) +
                                                     " fingers; give none or one per finger");
    }
    for (const auto& tip : s.free_fingertips) {
      if (tip && !tip->allFinite()) ContractViolation("ExportJointTrajectory", "a free fingertip is not finite");
    }
  }
  auto trajectory = Guarded("DoExportJointTrajectory", [&] { return DoExportJointTrajectory(steps); });
  if (trajectory.positions.size() != steps.size()) {
    ContractViolation("ExportJointTrajectory", "DoExportJointTrajectory returned " +
                                                   std::to_string(trajectory.positions.size()) + " rows for " +
                                                   std::to_string(steps.size()) + " steps");
  }
  for (const auto& row : trajectory.positions) {
    if (row.size() != static_cast<Eigen::Index>(trajectory.joint_names.size()) || !row.allFinite()) {
      ContractViolation("ExportJointTrajectory", "a row does not match the joint names or is not finite");
    }
  }
  return trajectory;
}

std::vector<VisualElement> Robot::VisualGeometry(const VectorX& joints) const {
  RequireConfigured("VisualGeometry");
  if (!GetCapabilities().visual_geometry) ContractViolation("VisualGeometry", "this robot has no visual geometry");
  if (joints.size() != NumJoints()) {
    ContractViolation("VisualGeometry", "got " + std::to_string(joints.size()) + " joint values for " +
                                            std::to_string(NumJoints()) + " joints");
  }
  if (!joints.allFinite()) ContractViolation("VisualGeometry", "got non-finite joint values");
  auto elements = Guarded("DoVisualGeometry", [&] { return DoVisualGeometry(joints); });
  const int fingers = NumFingers();
  auto positive = [](const Vector3& v) { return v.allFinite() && (v.array() > 0.0).all(); };
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const VisualElement& e = elements[i];
    const std::string which = "DoVisualGeometry's element " + std::to_string(i) + " ('" + e.link + "') ";
    if (e.link.empty()) ContractViolation("VisualGeometry", "DoVisualGeometry's element " + std::to_string(i) + " has no link name");
    if (e.finger < -1 || e.finger >= fingers) {
      ContractViolation("VisualGeometry", which + "belongs to finger " + std::to_string(e.finger) + "; the robot has " +
                                              std::to_string(fingers) + " (-1 for none)");
    }
    if (!e.pose.IsValid()) ContractViolation("VisualGeometry", which + "has an invalid pose " + PoseText(e.pose));
    if (!(e.opacity > 0.0 && e.opacity <= 1.0)) {
      ContractViolation("VisualGeometry", which + "has the opacity " + NumberText(e.opacity) + ", outside (0, 1]");
    }
    if (e.color > 0xffffffu) ContractViolation("VisualGeometry", which + "has a colour above 0xFFFFFF");
    switch (e.kind) {
      case VisualElement::Kind::kShape:
        if (!positive(e.shape.size)) ContractViolation("VisualGeometry", which + "has a shape whose size is not positive and finite");
        break;
      case VisualElement::Kind::kMesh: {
        if (e.vertices.empty() || e.triangles.empty()) ContractViolation("VisualGeometry", which + "is a mesh with no triangles");
        for (const Vector3& v : e.vertices) {
          if (!v.allFinite()) ContractViolation("VisualGeometry", which + "has a vertex that is not finite");
        }
        const auto n = static_cast<int>(e.vertices.size());
        for (const auto& t : e.triangles) {
          for (const int k : t) {
            if (k < 0 || k >= n) ContractViolation("VisualGeometry", which + "has a triangle with vertex " + std::to_string(k) + " of " + std::to_string(n));
          }
        }
        break;
      }
      case VisualElement::Kind::kMeshFile:
        if (e.mesh_file.empty()) ContractViolation("VisualGeometry", which + "names no mesh file");
        if (!positive(e.mesh_scale)) ContractViolation("VisualGeometry", which + "has a mesh scale that is not positive and finite");
        break;
      default: ContractViolation("VisualGeometry", which + "has an unknown kind");
    }
  }
  return elements;
}

double Robot::DoFingertipStandoff(int) const { return 0.0; }

std::vector<std::string> Robot::DoJointNames() const {
  std::vector<std::string> names;
  for (int i = 0; i < DoNumJoints(); ++i) names.push_back("joint_" + std::to_string(i));
  return names;
}

Robot::Capabilities Robot::DoGetCapabilities() const { return {}; }

bool Robot::DoIsReachable(const RobotContacts& contacts, const Pose& object_pose) const {
  return DoInverseKinematics(contacts, object_pose).has_value();
}

std::vector<int> Robot::DoReachableSurfacePoints(int finger, const Pose& object_pose,
                                                 const std::vector<ContactPoint>& surface_points) const {
  std::vector<int> reachable;
  RobotContacts single(static_cast<std::size_t>(DoNumFingers()));
  for (std::size_t i = 0; i < surface_points.size(); ++i) {
    single.fingers[static_cast<std::size_t>(finger)] = surface_points[i];
    if (DoIsReachable(single, object_pose)) reachable.push_back(static_cast<int>(i));
  }
  return reachable;
}

RelocationPath Robot::DoPlanRelocation(const RelocationRequest&, const WorldView&, const Deadline&) const {
  ContractViolation("PlanRelocation", "declares a relocation planner but does not override DoPlanRelocation");
}

std::optional<RobotContacts> Robot::DoSampleContacts(const Pose&, const std::vector<ContactPoint>&,
                                                     const RobotContacts&, Rng&) const {
  ContractViolation("SampleContacts", "declares a contact sampler but does not override DoSampleContacts");
}

JointTrajectory Robot::DoExportJointTrajectory(const std::vector<ExecutionStep>&) const {
  ContractViolation("ExportJointTrajectory", "declares a joint export but does not override DoExportJointTrajectory");
}

std::vector<VisualElement> Robot::DoVisualGeometry(const VectorX&) const {
  ContractViolation("VisualGeometry", "declares visual geometry but does not override DoVisualGeometry");
}

DEXPLAN_SDK_NAMESPACE_END
