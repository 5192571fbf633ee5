// Robots whose kinematics disagree with themselves, for the conformance checker's robot tier. Each is a planar
// two-link arm with its shoulder at the world origin, moving in the plane z = 0 (links of 1 and 0.6, so its
// fingertip reaches the ring 0.4 <= r <= 1.6 of that plane), with analytic inverse kinematics. They load, configure
// and answer without errors, and have every optional part (a contact sampler, a relocation planner that swings the
// joints, a joint export, visual geometry: the two links as capsules):
// - planar_arm is correct: the robot tier passes it, which shows that the tier fails the others for their flaw
//   alone;
// - arm_wrong_fk forgets, in its forward kinematics, that the elbow angle is relative to the upper arm, so
//   ForwardKinematics(InverseKinematics(contact)) misses the contact;
// - arm_wrong_reach answers ReachableSurfacePoints in the object frame (it ignores the object pose) while
//   IsReachable and InverseKinematics work in the world, so the two disagree as soon as the object is moved;
// - arm_stateful_sampler's contact sampler counts its calls and skips that many draws, so the same seed gives
//   other contacts on every call;
// - arm_shifting_visuals draws its elbow joint only while the shoulder is turned more than 1 radian, so its visual
//   geometry has other elements for other joints.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <dexplan/sdk/robot.h>

namespace {

constexpr double kUpper = 1.0;  // shoulder to elbow
constexpr double kLower = 0.6;  // elbow to fingertip

enum class Flaw { kNone, kForwardKinematics, kReachableSurfacePoints, kStatefulSampler, kShiftingVisuals };

template <Flaw flaw>
class PlanarArm : public dexplan::Robot {
 protected:
  int DoNumFingers() const override { return 1; }
  int DoNumJoints() const override { return 2; }
  std::vector<std::string> DoJointNames() const override { return {"shoulder", "elbow"}; }
  dexplan::ContactModel DoFingerContactModel(int) const override { return dexplan::ContactModel::kPoint; }
  Capabilities DoGetCapabilities() const override {
    Capabilities c;
    c.relocation_planner = c.contact_sampler = c.joint_export = c.visual_geometry = true;
    return c;
  }

  std::vector<dexplan::VisualElement> DoVisualGeometry(const dexplan::VectorX& q) const override {
    const dexplan::Vector3 elbow(kUpper * std::cos(q[0]), kUpper * std::sin(q[0]), 0.0);
    const dexplan::Vector3 tip = elbow + kLower * dexplan::Vector3(std::cos(q[0] + q[1]), std::sin(q[0] + q[1]), 0.0);
    std::vector<dexplan::VisualElement> elements = {
        dexplan::VisualElement::Segment("upper_arm", 0, dexplan::Vector3::Zero(), elbow, 0.05, 0x4a6fa5, 1.0, true),
        dexplan::VisualElement::Segment("forearm", 0, elbow, tip, 0.04, 0x4a6fa5, 1.0, true)};
    if (flaw == Flaw::kShiftingVisuals && q[0] > 1.0) {
      elements.push_back(dexplan::VisualElement::Primitive("elbow", 0, dexplan::Shape::Sphere(0.06),
                                                           dexplan::Pose(elbow, Eigen::Quaterniond::Identity()),
                                                           0x37474f));
    }
    return elements;
  }

  std::vector<dexplan::ContactPoint> DoPointContacts(const dexplan::RobotContacts& contacts,
                                                     const dexplan::Pose&) const override {
    std::vector<dexplan::ContactPoint> points;
    if (contacts.fingers[0]) points.push_back(*contacts.fingers[0]);
    return points;
  }

  std::optional<dexplan::VectorX> DoInverseKinematics(const dexplan::RobotContacts& contacts,
                                                      const dexplan::Pose& object_pose) const override {
    if (!contacts.fingers[0]) return Joints(0.0, 1.5);  // rest: elbow bent
    const dexplan::Vector3 p = object_pose.TransformPoint(contacts.fingers[0]->position);
    if (!InReach(p)) return std::nullopt;
    const double r2 = p.x() * p.x() + p.y() * p.y();
    const double c = std::clamp((r2 - kUpper * kUpper - kLower * kLower) / (2 * kUpper * kLower), -1.0, 1.0);
    const double elbow = std::acos(c);
    const double shoulder = std::atan2(p.y(), p.x()) - std::atan2(kLower * std::sin(elbow), kUpper + kLower * c);
    return Joints(shoulder, elbow);
  }

  std::vector<dexplan::Vector3> DoForwardKinematics(const dexplan::VectorX& q) const override {
    const double lower_angle = flaw == Flaw::kForwardKinematics ? q[1] : q[0] + q[1];
    return {dexplan::Vector3(kUpper * std::cos(q[0]) + kLower * std::cos(lower_angle),
                             kUpper * std::sin(q[0]) + kLower * std::sin(lower_angle), 0.0)};
  }

  bool DoInCollision(const dexplan::RobotContacts& contacts, const dexplan::Pose& object_pose,
                     const dexplan::WorldView& world) const override {
    return contacts.fingers[0] &&
           world.SphereCollidesWithEnvironment(object_pose.TransformPoint(contacts.fingers[0]->position), 0.01);
  }

  std::vector<int> DoReachableSurfacePoints(int finger, const dexplan::Pose& object_pose,
                                            const std::vector<dexplan::ContactPoint>& surface_points) const override {
    if (flaw != Flaw::kReachableSurfacePoints) {
      return dexplan::Robot::DoReachableSurfacePoints(finger, object_pose, surface_points);
    }
    std::vector<int> reachable;
    for (std::size_t i = 0; i < surface_points.size(); ++i) {
      if (InReach(surface_points[i].position)) reachable.push_back(static_cast<int>(i));
    }
    return reachable;
  }

  // Up to 50 draws of a surface point the fingertip reaches.
  std::optional<dexplan::RobotContacts> DoSampleContacts(const dexplan::Pose& object_pose,
                                                         const std::vector<dexplan::ContactPoint>& surface_points,
                                                         const dexplan::RobotContacts& /*current*/,
                                                         dexplan::Rng& rng) const override {
    if (surface_points.empty()) return std::nullopt;
    if (flaw == Flaw::kStatefulSampler) {
      for (std::uint64_t k = 0; k < calls_; ++k) rng.NextU64();
      ++calls_;
    }
    for (int attempt = 0; attempt < 50; ++attempt) {
      const auto& point = surface_points[rng.UniformInt(surface_points.size())];
      if (InReach(object_pose.TransformPoint(point.position))) {
        dexplan::RobotContacts contacts(1);
        contacts.fingers[0] = point;
        return contacts;
      }
    }
    return std::nullopt;
  }

  // The joints swung linearly from one contact's solution to the other's, in 8 steps.
  dexplan::RelocationPath DoPlanRelocation(const dexplan::RelocationRequest& request, const dexplan::WorldView&,
                                           const dexplan::Deadline&) const override {
    dexplan::RelocationPath path;
    const auto from = DoInverseKinematics(request.from, request.object_pose);
    const auto to = DoInverseKinematics(request.to, request.object_pose);
    if (!from || !to) {
      path.failure = "a contact is out of reach";
      return path;
    }
    path.status = dexplan::RelocationStatus::kFound;
    path.fingertip_waypoints.resize(1);
    for (int k = 0; k <= 8; ++k) {
      const dexplan::VectorX q = *from + (k / 8.0) * (*to - *from);
      path.joint_waypoints.push_back(q);
      path.fingertip_waypoints[0].push_back(DoForwardKinematics(q)[0]);
    }
    return path;
  }

  dexplan::JointTrajectory DoExportJointTrajectory(const std::vector<dexplan::ExecutionStep>& steps) const override {
    dexplan::JointTrajectory trajectory;
    trajectory.joint_names = DoJointNames();
    for (const auto& step : steps) {
      std::optional<dexplan::VectorX> q;
      if (!step.free_fingertips.empty() && step.free_fingertips[0]) {
        dexplan::RobotContacts at(1);
        at.fingers[0] = dexplan::ContactPoint(*step.free_fingertips[0], dexplan::Vector3::UnitX());
        q = DoInverseKinematics(at, dexplan::Pose());
      } else {
        q = DoInverseKinematics(step.contacts, step.object_pose);
      }
      trajectory.positions.push_back(q ? *q : Joints(0.0, 1.5));
    }
    return trajectory;
  }

 private:
  static dexplan::VectorX Joints(double shoulder, double elbow) {
    dexplan::VectorX q(2);
    q << shoulder, elbow;
    return q;
  }
  // In the plane z = 0 and in the ring the fingertip sweeps.
  static bool InReach(const dexplan::Vector3& p) {
    const double r = std::hypot(p.x(), p.y());
    return std::abs(p.z()) <= 1e-9 * std::max(1.0, r) && r >= kUpper - kLower && r <= kUpper + kLower;
  }

  mutable std::uint64_t calls_ = 0;  // kStatefulSampler only
};

using CorrectArm = PlanarArm<Flaw::kNone>;
using ArmWrongFk = PlanarArm<Flaw::kForwardKinematics>;
using ArmWrongReach = PlanarArm<Flaw::kReachableSurfacePoints>;
using ArmStatefulSampler = PlanarArm<Flaw::kStatefulSampler>;
using ArmShiftingVisuals = PlanarArm<Flaw::kShiftingVisuals>;

}  // namespace

DEXPLAN_EXPORT_PLUGIN(planar_arm, dexplan::Robot, CorrectArm, "1.0.0")
DEXPLAN_EXPORT_PLUGIN(arm_wrong_fk, dexplan::Robot, ArmWrongFk, "1.0.0")
DEXPLAN_EXPORT_PLUGIN(arm_wrong_reach, dexplan::Robot, ArmWrongReach, "1.0.0")
DEXPLAN_EXPORT_PLUGIN(arm_stateful_sampler, dexplan::Robot, ArmStatefulSampler, "1.0.0")
DEXPLAN_EXPORT_PLUGIN(arm_shifting_visuals, dexplan::Robot, ArmShiftingVisuals, "1.0.0")
