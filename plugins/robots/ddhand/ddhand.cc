// ddhand: the Dexterous DDHand, a two-finger direct-drive hand (appendix II-C).
//
// The hand is fixed at `hand_pose`. Each of its two fingers is a planar two-link arm moving in the hand's xz plane,
// so a finger reaches only contacts in that plane (within `plane_tolerance`). A hand-frame contact q (task units)
// becomes the finger command u_0 = (q_x/s - dx, q_z/s + dz) or u_1 = (q_x/s + dx, q_z/s + dz) in metres (s is
// `scale`, task units per metre), and the closed-form two-link IK of kinematics.h turns the command into the
// absolute link angles (theta1, theta2) within three joint limits. With both fingers in contact, the contacts must
// be at least `min_contact_separation` apart and finger 1 must not be left of finger 0. A finger that is not in
// contact rests at a fixed command (`rest_positions`). The joints are the four link angles; forward kinematics
// gives each fingertip's contact point back, in the hand plane.
//
// The fingertips are either horizontal rods along the hand's y axis, whose force is a line contact (the rod's two
// end points, each a 3-point patch of the fingertip radius: 6 point contacts) and whose collision shape is a
// cylinder centred at the contact, or vertical rods along the hand's z axis ending in a ball, whose force is a
// 3-point patch and whose shapes are the ball and the rod just outside the contact. Only the fingertips of the
// fingers in contact are tested against the environment.
//
// Relocation (relocation.h): a finger that changes contact follows the object's outline in the hand plane at
// `relocation_distance` outside it, or backs off to rest, or comes from rest. The fingers move one after another in
// the SDK's RelocationOrder.
//
// The visual geometry (for the plan viewer) is, in the hand plane, a palm box across the finger bases with a motor
// at each base, each finger's proximal and distal links as cylinders from its base to its elbow to the end of the
// distal link (the point the IK aims at), the fingertip piece from there to the fingertip, and the fingertip rod
// at the fingertip (along the hand's y axis, or up the z axis for vertical fingertips).
//
// The joint export puts each finger in contact force/stiffness (appendix equation 7) inside the object along the
// contact normal, so that position control presses with about that force, and applies the motor calibration.
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/robot.h>

#include "kinematics.h"
#include "relocation.h"

namespace {

using ddhand::HandKinematics;
using ddhand::kFingers;
using ddhand::TipGeometry;
using ddhand::Vector2;
using dexplan::Pose;
using dexplan::Vector3;

constexpr double kDegree = M_PI / 180.0;

// Hand-frame points of the two fingers' contacts; nothing for a finger that is not in contact.
using HandPoints = std::array<std::optional<Vector3>, kFingers>;
using HandAngles = std::array<Vector2, kFingers>;

class DdHand final : public dexplan::Robot, private ddhand::FingerChecks {
 protected:
  void DoDeclareParameters(dexplan::ParameterSchema& schema) const override {
    schema.AddVector("hand_pose", (Eigen::VectorXd(7) << 0, 0, 0, 0, 0, 0, 1).finished(),
                     "world pose [x y z qx qy qz qw] of the hand frame; the fingers move in its xz plane")
        .Unit("task units")
        .Size(7);
    schema.AddString("finger_type", "horizontal",
                     "fingertips: rods along the hand y axis (line contact) or along the hand z axis with a ball tip "
                     "(patch contact)")
        .Choices({"horizontal", "vertical"});
    schema.AddDouble("scale", 1.0, "task units per metre (100 when the task is in centimetres)")
        .Unit("task units/m")
        .Range(1e-6, 1e9);
    schema.AddVector("link_lengths", (Eigen::VectorXd(3) << 0.074, 0.050, 0.030).finished(),
                     "[l0, l1, l2]: distance between the finger bases, proximal and distal link lengths")
        .Unit("m")
        .Size(3)
        .Range(1e-6, 100.0);
    schema.AddVector("fingertip_offset", (Eigen::VectorXd(2) << 15.64e-3, 28.63e-3).finished(),
                     "[dx, dz] from a fingertip contact to the point the finger IK aims at: u = (q_x/s -+ dx, "
                     "q_z/s + dz)")
        .Unit("m")
        .Size(2)
        .Range(-100.0, 100.0);
    schema.AddDouble("fingertip_radius", 0.002, "fingertip radius: collision shapes and contact patches")
        .Unit("m")
        .Range(1e-9, 100.0);
    schema.AddDouble("rod_length", 0.02, "length of the fingertip rod: collision cylinder and line contact")
        .Unit("m")
        .Range(1e-9, 100.0);
    schema.AddDouble("min_contact_separation", 0.005, "two contacts closer than this cannot both be held")
        .Unit("m")
        .Range(0.0, 100.0);
    schema.AddDouble("distal_line_clearance", 8.5e-3,
                     "joint limit: the distal link's line passes at least this far from the finger base, "
                     "|l1 sin(theta1 - theta2)| >= value")
        .Unit("m")
        .Range(0.0, 100.0);
    const double edge = std::asin(8.0 / 15.0) / kDegree;  // the original's 15 mm sin(theta2 + 60 deg) >= 8 mm
    schema.AddVector("distal_angle_range_deg", (Eigen::VectorXd(2) << edge - 60.0, 120.0 - edge).finished(),
                     "joint limit: [min, max] of the distal link's absolute angle theta2, wrapped to [-180, 180]")
        .Unit("deg")
        .Size(2)
        .Range(-180.0, 180.0);
    schema.AddVector("folded_elbow_limit_deg", (Eigen::VectorXd(2) << -140.0, -70.0).finished(),
                     "joint limit: theta1 below the first value with theta2 above the second is forbidden")
        .Unit("deg")
        .Size(2)
        .Range(-360.0, 360.0);
    // The original's inactive-finger command, (-+0.04, -0.05), only placed its output rows and was never checked;
    // here fingers leave rest and return to it, so rest must be clear of the scene: 7.9 cm below the palm, that
    // command put the tips 0.4 cm above the table under a hand 8.3 cm up (inside the obstacle and against the
    // block of the occluded grasp). The default is retracted as far as the fingers reach at that x, 2 cm higher.
    schema.AddVectorList("rest_positions", {Eigen::VectorXd(Vector2(-0.04, -0.03)), Eigen::VectorXd(Vector2(0.04, -0.03))},
                         "finger command (x, z) of each finger when not in contact, finger 0 first; fingers placed "
                         "from rest start there, released ones return there, so it must be clear of the scene")
        .Unit("m")
        .Size(2)
        .Range(-100.0, 100.0);
    schema.AddDouble("plane_tolerance", 1e-7,
                     "a contact farther than this from the hand's xz plane is out of reach (forward kinematics "
                     "returns points in the plane)")
        .Unit("task units")
        .Range(0.0, 1e9);
    schema.AddDouble("relocation_distance", 0.01, "relocation paths run this far outside the object surface")
        .Unit("task units")
        .Range(1e-9, 1e9);
    schema.AddInt("relocation_max_waypoints", 200, "most surface points one relocation walk visits").Unit("1").Range(1, 1000000);
    schema.AddDouble("contact_force", 1.0, "joint export: desired contact force (appendix equation 7)")
        .Unit("N")
        .Range(0.0, 1e6);
    schema.AddDouble("contact_stiffness", 1000.0,
                     "joint export: finger stiffness; a contact is commanded force/stiffness inside the object")
        .Unit("N/m")
        .Range(1e-9, 1e12);
    schema.AddVector("calibration_offsets_deg", (Eigen::VectorXd(2) << 140.0, -6.05).finished(),
                     "joint export: [a, b] added to theta1 and theta2 to give the motor angles")
        .Unit("deg")
        .Size(2)
        .Range(-360.0, 360.0);
    schema.AddBool("calibration_negate_proximal", true,
                   "joint export: the proximal motor angle is -(theta1 + a) rather than theta1 + a");
  }

  void DoConfigure(const dexplan::Config& config) override {
    const Eigen::VectorXd pose = config.GetVector("hand_pose");
    if (!(pose.tail<4>().norm() > 1e-9)) {
      throw dexplan::ConfigError(config.At("hand_pose").location(),
                                 "'hand_pose' has a zero quaternion; give [x y z qx qy qz qw] with a unit quaternion");
    }
    hand_ = Pose::FromVector(pose);
    hand_inverse_ = hand_.Inverse();
    horizontal_ = config.GetString("finger_type") == "horizontal";
    rod_orientation_ = (hand_.orientation * Eigen::AngleAxisd(-0.5 * M_PI, Vector3::UnitX())).normalized();

    ddhand::HandModel model;
    const Eigen::VectorXd links = config.GetVector("link_lengths");
    model.base_distance = links[0];
    model.proximal_length = links[1];
    model.distal_length = links[2];
    model.fingertip_offset = config.GetVector("fingertip_offset");
    model.scale = config.GetDouble("scale");
    model.limits.distal_line_clearance = config.GetDouble("distal_line_clearance");
    const Eigen::VectorXd distal = config.GetVector("distal_angle_range_deg");
    if (distal[0] > distal[1]) {
      throw dexplan::ConfigError(config.At("distal_angle_range_deg").location(),
                                 "'distal_angle_range_deg' must be [min, max] with min <= max");
    }
    model.limits.distal_angle_min = distal[0] * kDegree;
    model.limits.distal_angle_max = distal[1] * kDegree;
    const Eigen::VectorXd folded = config.GetVector("folded_elbow_limit_deg");
    model.limits.folded_proximal_below = folded[0] * kDegree;
    model.limits.folded_distal_above = folded[1] * kDegree;
    kinematics_ = HandKinematics(model);
    scale_ = model.scale;

    radius_ = scale_ * config.GetDouble("fingertip_radius");
    rod_length_ = scale_ * config.GetDouble("rod_length");
    min_separation_ = scale_ * config.GetDouble("min_contact_separation");
    plane_tolerance_ = config.GetDouble("plane_tolerance");
    contact_offset_ = scale_ * config.GetDouble("contact_force") / config.GetDouble("contact_stiffness");
    const Eigen::VectorXd calibration = config.GetVector("calibration_offsets_deg");
    calibration_ = Vector2(calibration[0] * kDegree, calibration[1] * kDegree);
    negate_proximal_ = config.GetBool("calibration_negate_proximal");

    // The relocation planner's view of the hand, and the fingers' rest positions, world frame.
    ddhand::RelocationSettings relocation;
    relocation.hand = hand_;
    relocation.hand_inverse = hand_inverse_;
    relocation.scale = scale_;
    relocation.radius = radius_;
    relocation.plane_tolerance = plane_tolerance_;
    relocation.relocation_distance = config.GetDouble("relocation_distance");
    relocation.max_waypoints = static_cast<std::size_t>(config.GetInt("relocation_max_waypoints"));
    const auto rest = config.GetVectorList("rest_positions");
    if (rest.size() != kFingers) {
      throw dexplan::ConfigError(config.At("rest_positions").location(),
                                 "'rest_positions' has " + std::to_string(rest.size()) +
                                     " entries; give one (x, z) command per finger, finger 0 first");
    }
    for (int f = 0; f < kFingers; ++f) {
      const auto angles = kinematics_.Solve(f, rest[static_cast<std::size_t>(f)]);
      if (!angles) {
        throw dexplan::ConfigError(config.At("rest_positions").AsList()[static_cast<std::size_t>(f)].location(),
                                   "the rest position of finger " + std::to_string(f) +
                                       " is out of reach or breaks a joint limit; choose a command the finger "
                                       "reaches, e.g. the default (" + (f == 0 ? "-" : "") + "0.04, -0.03)");
      }
      rest_angles_[static_cast<std::size_t>(f)] = *angles;
      relocation.rest[static_cast<std::size_t>(f)] =
          WorldOfHand(kinematics_.HandPoint(f, kinematics_.Reach(f, *angles)));
    }
    planner_ = ddhand::RelocationPlanner(relocation);
  }

  int DoNumFingers() const override { return kFingers; }
  int DoNumJoints() const override { return 2 * kFingers; }

  std::vector<std::string> DoJointNames() const override {
    return {"finger0_proximal", "finger0_distal", "finger1_proximal", "finger1_distal"};
  }

  Capabilities DoGetCapabilities() const override {
    Capabilities c;
    c.relocation_planner = true;
    c.joint_export = true;
    c.visual_geometry = true;
    return c;
  }

  std::vector<dexplan::VisualElement> DoVisualGeometry(const dexplan::VectorX& joints) const override {
    using dexplan::VisualElement;
    constexpr std::uint32_t kLink = 0x4a6fa5, kBody = 0x37474f, kTip = 0x546e7a;
    const ddhand::HandModel& m = kinematics_.model();
    // Command coordinates (metres, in the hand plane) to world points; the hand frame is the command frame scaled.
    auto world = [&](const Vector2& c) { return WorldOfHand(Vector3(scale_ * c.x(), 0.0, scale_ * c.y())); };
    const double link_radius = 0.1 * m.distal_length * scale_;
    std::vector<VisualElement> elements;
    const double width = m.base_distance + 4.0 * link_radius / scale_;
    elements.push_back(VisualElement::Primitive(
        "palm", -1, dexplan::Shape::Box(scale_ * Vector3(width, 0.25 * m.base_distance, 0.15 * m.base_distance)),
        Pose(world(Vector2(0.0, 0.075 * m.base_distance + 1.5 * link_radius / scale_)), hand_.orientation), kBody));
    const Vector3 across = hand_.orientation * Vector3::UnitY();
    for (int f = 0; f < kFingers; ++f) {
      const std::string name = "finger" + std::to_string(f);
      const Vector2 angles = joints.segment<2>(2 * f);
      const Vector3 base = world(kinematics_.Base(f));
      const Vector3 elbow = world(kinematics_.Elbow(f, angles));
      const Vector2 end_command = kinematics_.Reach(f, angles);
      const Vector3 end = world(end_command);
      const Vector3 tip = WorldOfHand(kinematics_.HandPoint(f, end_command));
      elements.push_back(VisualElement::Segment(name + "_motor", f, base - 1.5 * link_radius * across,
                                                base + 1.5 * link_radius * across, 1.6 * link_radius, kBody));
      elements.push_back(VisualElement::Segment(name + "_proximal", f, base, elbow, link_radius, kLink, 1.0, true));
      elements.push_back(VisualElement::Segment(name + "_distal", f, elbow, end, 0.8 * link_radius, kLink, 1.0, true));
      elements.push_back(VisualElement::Segment(name + "_tip", f, end, tip, 0.5 * link_radius, kTip, 1.0, true));
      if (horizontal_) {
        elements.push_back(VisualElement::Segment(name + "_rod", f, tip - 0.5 * rod_length_ * across,
                                                  tip + 0.5 * rod_length_ * across, radius_, kTip));
      } else {
        const Vector3 up = hand_.orientation * Vector3::UnitZ();
        elements.push_back(VisualElement::Segment(name + "_rod", f, tip, tip + rod_length_ * up, radius_, kTip));
      }
    }
    return elements;
  }

  dexplan::ContactModel DoFingerContactModel(int) const override {
    return horizontal_ ? dexplan::ContactModel::kLine : dexplan::ContactModel::kPatch;
  }

  std::vector<dexplan::ContactPoint> DoPointContacts(const dexplan::RobotContacts& contacts,
                                                     const Pose& object_pose) const override {
    std::vector<dexplan::ContactPoint> points;
    points.reserve(contacts.size() * (horizontal_ ? 6 : 3));
    // The rod lies along the hand's y axis, seen from the object.
    const Vector3 rod_axis = object_pose.orientation.conjugate() * (hand_.orientation * Vector3::UnitY());
    for (const auto& finger : contacts.fingers) {
      if (!finger) continue;
      if (horizontal_) {
        for (const auto& end : dexplan::LineContactPoints(*finger, rod_axis, rod_length_)) {
          for (const auto& p : dexplan::PatchContactPoints(end, radius_)) points.push_back(p);
        }
      } else {
        for (const auto& p : dexplan::PatchContactPoints(*finger, radius_)) points.push_back(p);
      }
    }
    return points;
  }

  std::optional<dexplan::VectorX> DoInverseKinematics(const dexplan::RobotContacts& contacts,
                                                      const Pose& object_pose) const override {
    const auto angles = SolveHand(ContactHandPoints(contacts, object_pose));
    if (!angles) return std::nullopt;
    return ToJoints(*angles);
  }

  std::vector<Vector3> DoForwardKinematics(const dexplan::VectorX& joints) const override {
    std::vector<Vector3> tips;
    tips.reserve(kFingers);
    for (int f = 0; f < kFingers; ++f) {
      const Vector2 angles = joints.segment<2>(2 * f);
      tips.push_back(WorldOfHand(kinematics_.HandPoint(f, kinematics_.Reach(f, angles))));
    }
    return tips;
  }

  bool DoIsReachable(const dexplan::RobotContacts& contacts, const Pose& object_pose) const override {
    return SolveHand(ContactHandPoints(contacts, object_pose)).has_value();
  }

  bool DoInCollision(const dexplan::RobotContacts& contacts, const Pose& object_pose,
                     const dexplan::WorldView& world) const override {
    for (const auto& finger : contacts.fingers) {
      if (!finger) continue;
      const TipGeometry g =
          Geometry(object_pose.TransformPoint(finger->position), object_pose.RotateVector(finger->normal));
      for (int k = 0; k < g.count; ++k) {
        if (world.ShapeCollidesWithEnvironment(g.shapes[static_cast<std::size_t>(k)],
                                               g.poses[static_cast<std::size_t>(k)])) {
          return true;
        }
      }
    }
    return false;
  }

  std::vector<int> DoReachableSurfacePoints(int finger, const Pose& object_pose,
                                            const std::vector<dexplan::ContactPoint>& surface_points) const override {
    const Pose object_in_hand = hand_inverse_ * object_pose;
    std::vector<int> reachable;
    reachable.reserve(surface_points.size());
    for (std::size_t i = 0; i < surface_points.size(); ++i) {
      if (FingerAngles(finger, object_in_hand.TransformPoint(surface_points[i].position))) {
        reachable.push_back(static_cast<int>(i));
      }
    }
    return reachable;
  }

  dexplan::RelocationPath DoPlanRelocation(const dexplan::RelocationRequest& request, const dexplan::WorldView& world,
                                           const dexplan::Deadline& deadline) const override {
    dexplan::RelocationPath result;
    result.fingertip_waypoints.assign(kFingers, {});
    if (deadline.Expired()) return dexplan::RelocationPath::DeadlinePassed();
    const Pose& pose = request.object_pose;
    const HandPoints from = ContactHandPoints(request.from, pose);
    const HandPoints to = ContactHandPoints(request.to, pose);
    std::optional<ddhand::Outline> outline;  // found when a first finger moves
    // The fingers move in the SDK's RelocationOrder (fingers placed from rest first, so that nothing is lifted
    // before they hold): those already moved are on their new contacts, the others on their old ones.
    std::array<bool, kFingers> moved = {false, false};
    for (const int f : dexplan::RelocationOrder(request)) {
      if (f < 0 || f >= kFingers) continue;
      const auto fi = static_cast<std::size_t>(f);
      const auto& before = request.from.fingers[fi];
      const auto& after = request.to.fingers[fi];
      if (!dexplan::ContactChanged(before, after)) {
        moved[fi] = true;
        continue;
      }
      if (!outline) outline = planner_.OutlineOf(world, pose);
      const std::size_t other = 1 - fi;
      const std::optional<Vector3> other_contact = moved[other] ? to[other] : from[other];
      const ddhand::FingerPath path = planner_.PlanFinger(*this, {world, pose, deadline, *outline, f, other_contact,
                                                                  before, after});
      if (path.deadline) return dexplan::RelocationPath::DeadlinePassed();
      if (!path.failure.empty()) {
        return dexplan::RelocationPath::NoPath("finger " + std::to_string(f) + ": " + path.failure);
      }
      for (std::size_t k = 0; k < path.tips.size(); ++k) {
        HandPoints at;
        at[fi] = HandOfWorld(path.tips[k].world);
        at[other] = other_contact;
        const auto angles = SolveHand(at);
        if (!angles) {
          return dexplan::RelocationPath::NoPath("finger " + std::to_string(f) + ": waypoint " + std::to_string(k + 1) +
                                                 " is out of reach");
        }
        result.fingertip_waypoints[fi].push_back(path.tips[k].world);
        result.joint_waypoints.push_back(ToJoints(*angles));
      }
      moved[fi] = true;
    }
    result.status = dexplan::RelocationStatus::kFound;
    return result;
  }

  dexplan::JointTrajectory DoExportJointTrajectory(const std::vector<dexplan::ExecutionStep>& steps) const override {
    // Each finger's calibrated link angles at its target (equation 7's pushed-in contact, a waypoint, or rest).
    return dexplan::ExportFingerJoints(
        *this, steps, DoJointNames(), contact_offset_,
        [&](int f, const Vector3& world) -> std::optional<dexplan::VectorX> {
          const auto angles = FingerAngles(f, HandOfWorld(world));
          if (!angles) return std::nullopt;
          return dexplan::VectorX(Calibrated(*angles));
        },
        [&](int f) { return dexplan::VectorX(Calibrated(rest_angles_[static_cast<std::size_t>(f)])); });
  }

 private:
  // --- frames and kinematics ---

  Vector3 HandOfWorld(const Vector3& world) const { return hand_inverse_.TransformPoint(world); }
  Vector3 WorldOfHand(const Vector3& hand) const { return hand_.TransformPoint(hand); }

  HandPoints ContactHandPoints(const dexplan::RobotContacts& contacts, const Pose& object_pose) const {
    const Pose object_in_hand = hand_inverse_ * object_pose;
    HandPoints points;
    for (std::size_t f = 0; f < points.size(); ++f) {
      if (contacts.fingers[f]) points[f] = object_in_hand.TransformPoint(contacts.fingers[f]->position);
    }
    return points;
  }

  // One finger's link angles for a hand-frame point: in the hand plane, within reach and the joint limits.
  std::optional<Vector2> FingerAngles(int finger, const Vector3& hand_point) const {
    if (!(std::abs(hand_point.y()) <= plane_tolerance_)) return std::nullopt;
    return kinematics_.Solve(finger, kinematics_.Command(finger, hand_point));
  }

  // Both fingers in contact: far enough apart, and finger 1 not left of finger 0 (u_1.x - u_0.x >= 2 dx).
  bool PairAllowed(const Vector3& finger0, const Vector3& finger1) const {
    if ((finger0 - finger1).norm() < min_separation_) return false;
    return finger1.x() >= finger0.x();
  }

  // The link angles of both fingers (rest for a finger without a point), or nothing when unreachable.
  std::optional<HandAngles> SolveHand(const HandPoints& points) const {
    HandAngles angles = rest_angles_;
    for (int f = 0; f < kFingers; ++f) {
      const auto& p = points[static_cast<std::size_t>(f)];
      if (!p) continue;
      const auto a = FingerAngles(f, *p);
      if (!a) return std::nullopt;
      angles[static_cast<std::size_t>(f)] = *a;
    }
    if (points[0] && points[1] && !PairAllowed(*points[0], *points[1])) return std::nullopt;
    return angles;
  }

  static dexplan::VectorX ToJoints(const HandAngles& angles) {
    dexplan::VectorX q(2 * kFingers);
    q << angles[0], angles[1];
    return q;
  }

  Vector2 Calibrated(const Vector2& angles) const {
    const double proximal = angles.x() + calibration_.x();
    return Vector2(negate_proximal_ ? -proximal : proximal, angles.y() + calibration_.y());
  }

  // --- collision ---

  // The fingertip's shapes for a tip at `point` next to a surface of normal `normal` (world frame, into the
  // object; zero for none).
  TipGeometry Geometry(const Vector3& point, const Vector3& normal) const override {
    TipGeometry g;
    if (horizontal_) {
      g.count = 1;
      g.shapes[0] = dexplan::Shape::Cylinder(radius_, rod_length_);
      g.poses[0] = Pose(point, rod_orientation_);
      return g;
    }
    const Vector3 axis = hand_.orientation * Vector3::UnitZ();
    const Vector3 tip = point - radius_ * normal;  // the ball's surface point opposite the contact
    g.count = 2;
    g.shapes[0] = dexplan::Shape::Sphere(radius_);
    g.poses[0] = Pose(tip + 1.1 * radius_ * axis, hand_.orientation);
    g.shapes[1] = dexplan::Shape::Cylinder(radius_, rod_length_);
    g.poses[1] = Pose(tip + 0.5 * (rod_length_ + 1.2 * radius_) * axis, hand_.orientation);
    return g;
  }

  // --- what the relocation planner asks ---

  bool Reaches(int finger, const Vector3& hand_point, const std::optional<Vector3>& other) const override {
    if (!FingerAngles(finger, hand_point)) return false;
    return !other || (finger == 0 ? PairAllowed(hand_point, *other) : PairAllowed(*other, hand_point));
  }

  HandKinematics kinematics_;
  Pose hand_;
  Pose hand_inverse_;
  Eigen::Quaterniond rod_orientation_ = Eigen::Quaterniond::Identity();  // local z along the hand's y axis
  bool horizontal_ = true;
  double scale_ = 1.0;
  // Lengths below are in task units.
  double radius_ = 0.002;
  double rod_length_ = 0.02;
  double min_separation_ = 0.005;
  double plane_tolerance_ = 1e-7;
  double contact_offset_ = 1e-3;
  Vector2 calibration_ = Vector2::Zero();
  bool negate_proximal_ = true;
  HandAngles rest_angles_ = {Vector2::Zero(), Vector2::Zero()};
  ddhand::RelocationPlanner planner_;
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(ddhand, dexplan::Robot, DdHand, "1.0.0")
