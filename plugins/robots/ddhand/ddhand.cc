// ddhand: the Dexterous DDHand, a two-finger direct-drive hand (algorithm.md 8.3, appendix II-C).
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
// Relocation (the original's output-stage planner of algorithm.md 10.1, used here during planning): a finger that
// changes contact follows the object's surface at `relocation_distance` outside it (at half that where the full
// distance is out of reach or blocked), stepping greedily from surface point to surface point around the object's
// centre, once clockwise and once counter-clockwise, and keeps the shorter walk whose waypoints and the segments
// between them are reachable and collision-free. A finger that
// lets go backs off along the normal and goes to its rest posture; one that comes into contact starts from rest
// (which must be clear of the scene): it enters the walk at the surface point nearest to rest as the original
// did, or, when that way is blocked, goes straight to the contact or enters at the next nearest surface point it
// can reach. The fingers move one after another in the SDK's RelocationOrder.
//
// The joint export puts each finger in contact force/stiffness (appendix equation 7) inside the object along the
// contact normal, so that position control presses with about that force, and applies the motor calibration.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/robot.h>

#include "kinematics.h"

namespace {

using ddhand::HandKinematics;
using ddhand::Vector2;
using dexplan::Pose;
using dexplan::Vector3;

constexpr int kFingers = 2;
constexpr double kDegree = M_PI / 180.0;
// Path segments are checked at about the fingertip radius, but at no more than this many points each.
constexpr double kMaxSegmentPieces = 10000.0;

// Hand-frame points of the two fingers' contacts; nothing for a finger that is not in contact.
using HandPoints = std::array<std::optional<Vector3>, kFingers>;
using HandAngles = std::array<Vector2, kFingers>;

// A fingertip position on a relocation path.
struct Tip {
  Vector3 world = Vector3::Zero();
  // The normal (world frame, into the object) of the surface the tip is at or next to; zero when there is none.
  // The vertical fingertip's shapes sit outside the contact along it.
  Vector3 normal = Vector3::Zero();
  // True when the tip must not touch the object (every waypoint but the contacts and the first steps off one).
  bool clear = false;
};

// A surface point near the hand plane, as the surface walk sees it: hand-frame (x, z) and in-plane normal.
struct Site {
  Vector2 xz;
  Vector2 normal;  // unit, into the object
};

// One finger's relocation: who moves, where the other finger is, and what the world looks like.
struct Move {
  const dexplan::WorldView& world;
  const Pose& object_pose;
  const dexplan::Deadline& deadline;
  int finger;
  std::optional<Vector3> other;  // the other finger's contact (hand frame); nothing when it rests
  const std::vector<Site>& sites;
  Vector2 centre;                // the object's centre in the hand plane
  double offset;                 // how far outside the surface the finger travels
};

enum class Verdict { kOk, kUnreachable, kEnvironment, kObject, kDeadline };

// The result of planning one finger's path: the tips, or why there is none, or that time ran out.
struct FingerPath {
  std::vector<Tip> tips;
  std::string failure;
  bool deadline = false;
};

// A fingertip's collision shapes at one position.
struct TipGeometry {
  int count = 0;
  std::array<dexplan::Shape, 2> shapes;
  std::array<Pose, 2> poses;
};

const char* VerdictText(Verdict v) {
  switch (v) {
    case Verdict::kOk: return "is fine";
    case Verdict::kUnreachable: return "is out of reach";
    case Verdict::kEnvironment: return "collides with the environment";
    case Verdict::kObject: return "touches the object";
    case Verdict::kDeadline: return "was not checked before the deadline";
  }
  return "?";
}

Vector2 PlaneOf(const Vector3& hand_point) { return Vector2(hand_point.x(), hand_point.z()); }

// The y component of a x b, for (x, z) vectors of the hand plane: positive when b is clockwise of a as seen with
// the hand's x axis to the right and z up.
double CrossY(const Vector2& a, const Vector2& b) { return a.y() * b.x() - a.x() * b.y(); }

std::string JoinReasons(const std::vector<std::string>& reasons) {
  std::string out;
  for (const auto& r : reasons) out += (out.empty() ? "" : "; ") + r;
  return out;
}

class DdHand : public dexplan::Robot {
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
    relocation_distance_ = config.GetDouble("relocation_distance");
    max_waypoints_ = static_cast<std::size_t>(config.GetInt("relocation_max_waypoints"));
    contact_offset_ = scale_ * config.GetDouble("contact_force") / config.GetDouble("contact_stiffness");
    const Eigen::VectorXd calibration = config.GetVector("calibration_offsets_deg");
    calibration_ = Vector2(calibration[0] * kDegree, calibration[1] * kDegree);
    negate_proximal_ = config.GetBool("calibration_negate_proximal");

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
      rest_world_[static_cast<std::size_t>(f)] = WorldOfHand(kinematics_.HandPoint(f, kinematics_.Reach(f, *angles)));
    }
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
    return c;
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
    std::vector<Site> sites;
    Vector2 centre = Vector2::Zero();
    bool sites_ready = false;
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
      if (!sites_ready) {
        sites = Sites(world, pose);
        centre = PlaneOf(HandOfWorld(pose.TransformPoint(world.ObjectCenter())));
        sites_ready = true;
      }
      const std::size_t other = 1 - fi;
      // At relocation_distance outside the surface, as the original; where that is out of reach or blocked (a
      // finger backing off from a contact near the edge of its workspace, a way between the object and a wall),
      // at half that distance, while the rod still clears the surface by half its radius.
      FingerPath path;
      for (const double offset : Offsets()) {
        const Move move{world, pose, deadline, f, moved[other] ? to[other] : from[other], sites, centre, offset};
        FingerPath attempt;
        if (before && after) {
          attempt = Reposition(move, *before, *after);
        } else if (before) {
          attempt = Release(move, *before);
        } else {
          attempt = Place(move, *after);
        }
        const bool first = path.tips.empty() && path.failure.empty() && !path.deadline;
        if (first || attempt.deadline || attempt.failure.empty()) path = std::move(attempt);
        if (path.deadline || path.failure.empty()) break;
      }
      if (path.deadline) return dexplan::RelocationPath::DeadlinePassed();
      if (!path.failure.empty()) {
        return dexplan::RelocationPath::NoPath("finger " + std::to_string(f) + ": " + path.failure +
                                               (Offsets().size() > 1 ? " (and at half the relocation distance)" : ""));
      }
      const std::optional<Vector3> other_contact = moved[other] ? to[other] : from[other];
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
  TipGeometry Geometry(const Vector3& point, const Vector3& normal) const {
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

  bool TouchesObject(const Move& move, const Tip& tip) const {
    const TipGeometry g = Geometry(tip.world, tip.normal);
    for (int k = 0; k < g.count; ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (move.world.ShapeCollidesWithObject(g.shapes[i], g.poses[i], move.object_pose)) return true;
    }
    return false;
  }

  // Whether the moving finger can be at `tip`: reachable with the other finger where it is, clear of the
  // environment, and (when tip.clear) clear of the object.
  Verdict CheckTip(const Move& move, const Tip& tip) const {
    if (move.deadline.Expired()) return Verdict::kDeadline;
    const Vector3 h = HandOfWorld(tip.world);
    if (!FingerAngles(move.finger, h)) return Verdict::kUnreachable;
    if (move.other && !(move.finger == 0 ? PairAllowed(h, *move.other) : PairAllowed(*move.other, h))) {
      return Verdict::kUnreachable;
    }
    const TipGeometry g = Geometry(tip.world, tip.normal);
    for (int k = 0; k < g.count; ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (move.world.ShapeCollidesWithEnvironment(g.shapes[i], g.poses[i])) return Verdict::kEnvironment;
    }
    if (tip.clear && TouchesObject(move, tip)) return Verdict::kObject;
    return Verdict::kOk;
  }

  // Checks every waypoint and the straight segments between them (from `start`, which is not itself checked) at
  // about the fingertip radius. Returns kOk, or the first problem and a description of where it is.
  std::pair<Verdict, std::string> CheckPath(const Move& move, const Tip& start, const std::vector<Tip>& tips) const {
    const Tip* previous = &start;
    const std::string count = std::to_string(tips.size());
    for (std::size_t k = 0; k < tips.size(); ++k) {
      const Tip& tip = tips[k];
      const Vector3 delta = tip.world - previous->world;
      const int pieces = static_cast<int>(std::min(std::ceil(delta.norm() / radius_), kMaxSegmentPieces));
      for (int i = 1; i < pieces; ++i) {
        Tip mid;
        mid.world = previous->world + (static_cast<double>(i) / pieces) * delta;
        mid.normal = previous->normal.isZero() ? tip.normal : previous->normal;
        mid.clear = previous->clear && tip.clear;
        const Verdict v = CheckTip(move, mid);
        if (v != Verdict::kOk) {
          return {v, "the way to waypoint " + std::to_string(k + 1) + " of " + count + " " + VerdictText(v)};
        }
      }
      const Verdict v = CheckTip(move, tip);
      if (v != Verdict::kOk) return {v, "waypoint " + std::to_string(k + 1) + " of " + count + " " + VerdictText(v)};
      previous = &tip;
    }
    return {Verdict::kOk, ""};
  }

  // --- the surface walk ---

  // The object's surface points near the hand plane, projected onto it.
  std::vector<Site> Sites(const dexplan::WorldView& world, const Pose& object_pose) const {
    const Pose object_in_hand = hand_inverse_ * object_pose;
    const double band = std::max(plane_tolerance_, radius_);
    std::vector<Site> sites;
    for (const auto& point : world.ObjectSurfacePoints()) {
      const Vector3 h = object_in_hand.TransformPoint(point.position);
      if (!(std::abs(h.y()) <= band)) continue;
      const Vector3 n = object_in_hand.RotateVector(point.normal);
      const Vector2 in_plane = PlaneOf(n);
      if (in_plane.norm() < 0.5) continue;  // a normal mostly along the hand's y axis: no way to it in the plane
      sites.push_back({PlaneOf(h), in_plane.normalized()});
    }
    return sites;
  }

  // The distances outside the surface relocation paths are tried at, in order: relocation_distance, then half of
  // it when the rod (radius r) still clears the surface by r / 2 there.
  std::vector<double> Offsets() const {
    std::vector<double> offsets = {relocation_distance_};
    if (0.5 * relocation_distance_ >= 1.5 * radius_) offsets.push_back(0.5 * relocation_distance_);
    return offsets;
  }

  Tip OffsetTip(const Move& move, const Vector2& xz, const Vector2& normal) const {
    const Vector2 out = xz - move.offset * normal;
    Tip tip;
    tip.world = WorldOfHand(Vector3(out.x(), 0.0, out.y()));
    tip.normal = hand_.RotateVector(Vector3(normal.x(), 0.0, normal.y()));
    tip.clear = true;
    return tip;
  }

  // A contact (object frame) as the tip on it, and its hand-plane position and normal.
  struct ContactInPlane {
    Tip tip;
    Vector2 xz;
    Vector2 normal;
  };
  ContactInPlane InPlane(const Move& move, const dexplan::ContactPoint& contact) const {
    ContactInPlane c;
    c.tip.world = move.object_pose.TransformPoint(contact.position);
    c.tip.normal = move.object_pose.RotateVector(contact.normal);
    c.tip.clear = false;
    c.xz = PlaneOf(HandOfWorld(c.tip.world));
    const Vector2 n = PlaneOf(hand_inverse_.RotateVector(c.tip.normal));
    // A normal along the hand's y axis has no in-plane direction; any outward direction serves then, and the
    // checks decide.
    c.normal = n.norm() > 1e-9 ? n.normalized() : Vector2(0.0, -1.0);
    return c;
  }

  // The index of the site whose offset point is nearest to a hand-plane point, or -1 when there is none.
  int NearestSite(const Move& move, const Vector2& xz) const {
    int best = -1;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < move.sites.size(); ++i) {
      const Site& s = move.sites[i];
      const double d = (s.xz - move.offset * s.normal - xz).norm();
      if (d < best_distance) {
        best_distance = d;
        best = static_cast<int>(i);
      }
    }
    return best;
  }

  // Greedy walk over the sites from `start` to `goal` in one direction around the object's centre (+1 clockwise,
  // -1 counter-clockwise): each step goes to the nearest unvisited site on that side of the current point, until
  // the goal is within the fingertip radius or nearer than every such site. Returns the visited sites in order,
  // or nothing (with the reason) when the walk does not get there within relocation_max_waypoints steps.
  std::optional<std::vector<int>> Walk(const Move& move, const Vector2& start, const Vector2& goal, int direction,
                                       std::string& why) const {
    std::vector<char> visited(move.sites.size(), 0);
    const double same = 1e-9 * scale_;
    for (std::size_t i = 0; i < move.sites.size(); ++i) {
      if ((move.sites[i].xz - start).norm() <= same) visited[i] = 1;
    }
    std::vector<int> walk;
    Vector2 current = start;
    while ((goal - current).norm() > radius_) {
      int best = -1;
      double best_distance = std::numeric_limits<double>::infinity();
      const Vector2 from_centre = current - move.centre;
      for (std::size_t i = 0; i < move.sites.size(); ++i) {
        if (visited[i]) continue;
        const Vector2& q = move.sites[i].xz;
        if (direction * CrossY(from_centre, q - move.centre) <= 0.0) continue;
        const double d = (q - current).norm();
        if (d < best_distance) {
          best_distance = d;
          best = static_cast<int>(i);
        }
      }
      if (best < 0 || (goal - current).norm() <= best_distance) break;
      if (walk.size() >= max_waypoints_) {
        why = "did not reach the target within " + std::to_string(max_waypoints_) + " surface points";
        return std::nullopt;
      }
      visited[static_cast<std::size_t>(best)] = 1;
      walk.push_back(best);
      current = move.sites[static_cast<std::size_t>(best)].xz;
    }
    return walk;
  }

  static double PathLength(const Tip& start, const std::vector<Tip>& tips) {
    double length = 0.0;
    const Vector3* previous = &start.world;
    for (const Tip& t : tips) {
      length += (t.world - *previous).norm();
      previous = &t.world;
    }
    return length;
  }

  // The shorter of the clockwise and counter-clockwise surface paths from `start` that pass every check: the tips
  // `prefix`, the walk's offset points from `walk_start` to `goal`, then `suffix`.
  FingerPath SurfacePath(const Move& move, const Tip& start, const Vector2& walk_start, const Vector2& goal,
                         const std::vector<Tip>& prefix, const std::vector<Tip>& suffix) const {
    struct Candidate {
      const char* label;
      std::vector<Tip> tips;
      double length;
    };
    std::vector<Candidate> candidates;
    std::vector<std::string> reasons;
    for (const auto& [direction, label] : {std::pair<int, const char*>{1, "clockwise"}, {-1, "counter-clockwise"}}) {
      std::string why;
      const auto walk = Walk(move, walk_start, goal, direction, why);
      if (!walk) {
        reasons.push_back(std::string("the ") + label + " walk " + why);
        continue;
      }
      std::vector<Tip> tips = prefix;
      for (int i : *walk) {
        const Site& s = move.sites[static_cast<std::size_t>(i)];
        tips.push_back(OffsetTip(move, s.xz, s.normal));
      }
      tips.insert(tips.end(), suffix.begin(), suffix.end());
      const bool duplicate = std::any_of(candidates.begin(), candidates.end(), [&](const Candidate& c) {
        return c.tips.size() == tips.size() &&
               std::equal(c.tips.begin(), c.tips.end(), tips.begin(),
                          [](const Tip& a, const Tip& b) { return a.world == b.world; });
      });
      if (duplicate) continue;
      const double length = PathLength(start, tips);
      candidates.push_back({label, std::move(tips), length});
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.length < b.length; });
    FingerPath result;
    for (auto& c : candidates) {
      const auto [verdict, where] = CheckPath(move, start, c.tips);
      if (verdict == Verdict::kOk) {
        result.tips = std::move(c.tips);
        return result;
      }
      if (verdict == Verdict::kDeadline) {
        result.deadline = true;
        return result;
      }
      reasons.push_back(std::string("on the ") + c.label + " path, " + where);
    }
    result.failure = "no way along the surface: " + JoinReasons(reasons);
    return result;
  }

  // Active to active: off the old contact, along the surface, onto the new one.
  FingerPath Reposition(const Move& move, const dexplan::ContactPoint& from, const dexplan::ContactPoint& to) const {
    const ContactInPlane a = InPlane(move, from);
    const ContactInPlane b = InPlane(move, to);
    return SurfacePath(move, a.tip, a.xz, b.xz, {OffsetTip(move, a.xz, a.normal)},
                       {OffsetTip(move, b.xz, b.normal), b.tip});
  }

  // The sites ordered by the distance of their offset points from a hand-plane point, nearest first (ties by
  // index, so the order is deterministic).
  std::vector<int> SitesByDistance(const Move& move, const Vector2& xz) const {
    std::vector<std::pair<double, int>> order;
    order.reserve(move.sites.size());
    for (std::size_t i = 0; i < move.sites.size(); ++i) {
      const Site& s = move.sites[i];
      order.emplace_back((s.xz - move.offset * s.normal - xz).norm(), static_cast<int>(i));
    }
    std::sort(order.begin(), order.end());
    std::vector<int> sites;
    sites.reserve(order.size());
    for (const auto& [distance, i] : order) sites.push_back(i);
    return sites;
  }

  Tip RestTip(int finger) const {
    Tip rest;
    rest.world = rest_world_[static_cast<std::size_t>(finger)];
    rest.clear = true;
    return rest;
  }

  // Inactive to active: from rest onto the contact. As the original, the finger enters the surface walk at the
  // surface point nearest to rest; when that way is blocked (rest can be beside an obstacle the nearest surface
  // point is behind, such as the walls of a hole the object is in), it goes straight to the point off the
  // contact, or enters the walk at the next nearest surface point it can reach straight from rest, and so on.
  FingerPath Place(const Move& move, const dexplan::ContactPoint& to) const {
    const ContactInPlane b = InPlane(move, to);
    const Tip rest = RestTip(move.finger);
    const std::vector<Tip> suffix = {OffsetTip(move, b.xz, b.normal), b.tip};
    const Vector2 rest_xz = PlaneOf(HandOfWorld(rest.world));
    FingerPath result;
    const Verdict at_rest = CheckTip(move, rest);
    if (at_rest == Verdict::kDeadline) {
      result.deadline = true;
      return result;
    }
    if (at_rest != Verdict::kOk) {
      result.failure = std::string("its rest posture (rest_positions) ") + VerdictText(at_rest);
      return result;
    }
    std::vector<std::string> reasons;
    bool straight_tried = false;
    auto straight = [&]() -> bool {
      straight_tried = true;
      const auto [verdict, where] = CheckPath(move, rest, suffix);
      if (verdict == Verdict::kOk) {
        result.tips = suffix;
        return true;
      }
      if (verdict == Verdict::kDeadline) {
        result.deadline = true;
        return true;
      }
      reasons.push_back("straight from rest, " + where);
      return false;
    };
    const std::vector<int> entries = SitesByDistance(move, rest_xz);
    for (std::size_t k = 0; k < entries.size(); ++k) {
      if (k == 1 && straight()) return result;
      const Site& s = move.sites[static_cast<std::size_t>(entries[k])];
      // An entry at the contact itself is the straight way.
      if ((s.xz - b.xz).norm() <= radius_) {
        if (!straight_tried && straight()) return result;
        continue;
      }
      const Tip entry = OffsetTip(move, s.xz, s.normal);
      const auto [verdict, where] = CheckPath(move, rest, {entry});
      if (verdict == Verdict::kDeadline) {
        result.deadline = true;
        return result;
      }
      if (verdict != Verdict::kOk) {
        if (k == 0) reasons.push_back("to the surface point nearest to rest, " + where);
        continue;
      }
      FingerPath path = SurfacePath(move, rest, s.xz, b.xz, {entry}, suffix);
      if (path.deadline || path.failure.empty()) return path;
      if (reasons.size() < 3) reasons.push_back("entering at surface point " + std::to_string(entries[k]) + ": " + path.failure);
    }
    if (!straight_tried && straight()) return result;
    result.failure = "no way from rest to the contact: " + JoinReasons(reasons);
    return result;
  }

  // Active to inactive: back off along the normal (steps of a tenth of the relocation distance, while reachable,
  // until clear of the object), then to rest, straight or along the surface, when one of those ways is free.
  FingerPath Release(const Move& move, const dexplan::ContactPoint& from) const {
    const ContactInPlane a = InPlane(move, from);
    FingerPath result;
    const double step = 0.1 * move.offset;
    const double far_step = std::max(step, radius_);
    constexpr int kSteps = 10;
    constexpr int kExtraSteps = 20;  // beyond the relocation distance, while still touching the object
    double distance = 0.0;
    Verdict stop = Verdict::kOk;
    for (int k = 1; k <= kSteps + kExtraSteps; ++k) {
      if (k > kSteps && !result.tips.empty() && !TouchesObject(move, result.tips.back())) break;
      distance += k <= kSteps ? step : far_step;
      const Vector2 out = a.xz - distance * a.normal;
      Tip tip;
      tip.world = WorldOfHand(Vector3(out.x(), 0.0, out.y()));
      tip.normal = a.tip.normal;
      const Verdict v = CheckTip(move, tip);
      if (v == Verdict::kDeadline) {
        result.deadline = true;
        return result;
      }
      if (v != Verdict::kOk) {
        stop = v;
        break;
      }
      result.tips.push_back(tip);
    }
    if (result.tips.empty()) {
      result.failure = std::string("cannot leave its contact: the first step out along the normal ") + VerdictText(stop);
      return result;
    }
    if (TouchesObject(move, result.tips.back())) {
      result.failure = std::string("cannot get clear of the object: the way out along the normal ") +
                       (stop == Verdict::kOk ? "is too short" : VerdictText(stop));
      result.tips.clear();
      return result;
    }
    result.tips.back().clear = true;
    const Tip out = result.tips.back();

    Tip rest;
    rest.world = rest_world_[static_cast<std::size_t>(move.finger)];
    rest.clear = true;
    const Verdict straight = CheckPath(move, out, {rest}).first;
    if (straight == Verdict::kDeadline) {
      result.deadline = true;
      return result;
    }
    if (straight == Verdict::kOk) {
      result.tips.push_back(rest);
      return result;
    }
    // The straight way to rest is blocked: follow the surface to the point nearest to rest, then go there.
    const int exit_site = NearestSite(move, PlaneOf(HandOfWorld(rest.world)));
    if (exit_site >= 0) {
      const Site& s = move.sites[static_cast<std::size_t>(exit_site)];
      FingerPath around = SurfacePath(move, out, a.xz, s.xz, {}, {OffsetTip(move, s.xz, s.normal), rest});
      if (around.deadline) return around;
      if (around.failure.empty()) {
        result.tips.insert(result.tips.end(), around.tips.begin(), around.tips.end());
        return result;
      }
    }
    // No free way to rest: the finger stays clear of the object where it backed off to.
    return result;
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
  double relocation_distance_ = 0.01;
  std::size_t max_waypoints_ = 200;
  double contact_offset_ = 1e-3;
  Vector2 calibration_ = Vector2::Zero();
  bool negate_proximal_ = true;
  HandAngles rest_angles_ = {Vector2::Zero(), Vector2::Zero()};
  std::array<Vector3, kFingers> rest_world_ = {Vector3::Zero(), Vector3::Zero()};
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(ddhand, dexplan::Robot, DdHand, "1.0.0")
