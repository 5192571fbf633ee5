#pragma once
// The DDHand's relocation planner (the original's output-stage planner, used here during planning): the path one
// finger takes when its contact changes, with the object still.
//
// A finger that changes contact follows the object's surface at `relocation_distance` outside it (at half that
// where the full distance is out of reach or blocked), stepping greedily from surface point to surface point around
// the object's centre, once clockwise and once counter-clockwise, and keeps the shorter walk whose waypoints and the
// segments between them are reachable and collision-free. A finger that lets go backs off along the normal and goes
// to its rest posture; one that comes into contact starts from rest (which must be clear of the scene): it enters
// the walk at the surface point nearest to rest as the original did, or, when that way is blocked, goes straight to
// the contact or enters at the next nearest surface point it can reach.
//
// The planner knows the hand's frame, its fingertip radius and rest positions (RelocationSettings); whether a
// finger reaches a point and what its fingertip's shapes are, it asks the robot (FingerChecks). The robot
// (ddhand.cc) moves the fingers one after another and turns the paths into joints.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <dexplan/sdk/robot.h>

#include "kinematics.h"

namespace ddhand {

inline constexpr int kFingers = 2;

/// A fingertip's collision shapes at one position.
struct TipGeometry {
  int count = 0;
  std::array<dexplan::Shape, 2> shapes;
  std::array<dexplan::Pose, 2> poses;
};

/// What the planner asks the robot about every fingertip position it considers.
class FingerChecks {
 public:
  virtual ~FingerChecks() = default;
  /// Whether `finger` reaches the hand-frame point with the other finger's contact at `other` (hand frame; nothing
  /// when it rests).
  virtual bool Reaches(int finger, const dexplan::Vector3& hand_point,
                       const std::optional<dexplan::Vector3>& other) const = 0;
  /// The fingertip's shapes for a tip at `point` next to a surface of normal `normal` (world frame, into the
  /// object; zero for none).
  virtual TipGeometry Geometry(const dexplan::Vector3& point, const dexplan::Vector3& normal) const = 0;
};

/// The hand as the planner sees it, fixed when the robot is configured. Lengths are in task units.
struct RelocationSettings {
  dexplan::Pose hand;          ///< the hand frame in the world
  dexplan::Pose hand_inverse;  ///< its inverse, as the robot computes it
  double scale = 1.0;          ///< task units per metre
  double radius = 0.002;       ///< the fingertip radius
  double plane_tolerance = 1e-7;      ///< how far from the hand plane a contact may be
  double relocation_distance = 0.01;  ///< how far outside the surface paths run
  std::size_t max_waypoints = 200;    ///< most surface points one walk visits
  /// Each finger's rest position, world frame.
  std::array<dexplan::Vector3, kFingers> rest = {dexplan::Vector3::Zero(), dexplan::Vector3::Zero()};
};

/// A fingertip position on a relocation path.
struct Tip {
  dexplan::Vector3 world = dexplan::Vector3::Zero();
  /// The normal (world frame, into the object) of the surface the tip is at or next to; zero when there is none.
  /// The vertical fingertip's shapes sit outside the contact along it.
  dexplan::Vector3 normal = dexplan::Vector3::Zero();
  /// True when the tip must not touch the object (every waypoint but the contacts and the first steps off one).
  bool clear = false;
};

/// A surface point near the hand plane, as the surface walk sees it: hand-frame (x, z) and in-plane normal.
struct Site {
  Vector2 xz;
  Vector2 normal;  ///< unit, into the object
};

/// The object's outline in the hand plane: what the surface walk follows.
struct Outline {
  std::vector<Site> sites;
  Vector2 centre = Vector2::Zero();  ///< the object's centre in the hand plane
};

/// One finger's relocation: who moves, between which contacts, where the other finger is, and what the world looks
/// like.
struct FingerRelocation {
  const dexplan::WorldView& world;
  const dexplan::Pose& object_pose;
  const dexplan::Deadline& deadline;
  const Outline& outline;
  int finger;
  std::optional<dexplan::Vector3> other;               ///< the other finger's contact (hand frame); nothing at rest
  const std::optional<dexplan::ContactPoint>& before;  ///< the old contact; nothing when the finger starts at rest
  const std::optional<dexplan::ContactPoint>& after;   ///< the new contact; nothing when it goes to rest
};

/// The result of planning one finger's path: the tips, or why there is none, or that time ran out.
struct FingerPath {
  std::vector<Tip> tips;
  std::string failure;
  bool deadline = false;
};

class RelocationPlanner {
 public:
  RelocationPlanner() = default;
  explicit RelocationPlanner(const RelocationSettings& settings) : settings_(settings) {}

  /// The object's surface points near the hand plane, projected onto it, and its centre there.
  Outline OutlineOf(const dexplan::WorldView& world, const dexplan::Pose& object_pose) const;

  /// The path of one finger whose contact changes (from contact to contact, from rest or to rest), the tips after
  /// its start: at relocation_distance outside the surface, as the original; where that is out of reach or blocked
  /// (a finger backing off from a contact near the edge of its workspace, a way between the object and a wall), at
  /// half that distance, while the rod still clears the surface by half its radius.
  FingerPath PlanFinger(const FingerChecks& checks, const FingerRelocation& request) const;

 private:
  RelocationSettings settings_;
};

}  // namespace ddhand
