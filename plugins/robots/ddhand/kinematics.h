#pragma once
// The planar kinematics of the DDHand (appendix II-C): two fingers, each a two-link arm in the hand's xz plane.
//
// Three frames meet here:
// - the hand frame (task units): x to the right, z up, y normal to the plane the fingers move in;
// - the finger command u = (x, z) in metres, the frame the hand's own IK works in: a hand-frame point q maps to
//   u_0 = (q_x/s - dx, q_z/s + dz) for finger 0 and u_1 = (q_x/s + dx, q_z/s + dz) for finger 1, where s is the
//   scale (task units per metre) and (dx, dz) the offset from the fingertip to the point the IK aims at;
// - each finger's base frame: finger 0's base sits at (-l0/2, 0) and finger 1's at (+l0/2, 0) in command
//   coordinates, and finger 1's frame is mirrored in x, so that both fingers share one IK.
// A finger's joints are the absolute angles (theta1, theta2) of its proximal and distal links in its base frame.
#include <optional>

#include <Eigen/Core>

#include <dexplan/sdk/types.h>

namespace ddhand {

using Vector2 = Eigen::Vector2d;

/// The three joint-limit conditions of 8.3, on the absolute link angles.
struct JointLimits {
  /// The distal link's line must pass at least this far from the finger base: |l1 sin(theta1 - theta2)| >= value
  /// (metres).
  double distal_line_clearance = 8.5e-3;
  /// The distal link's angle theta2, wrapped to [-pi, pi], must lie in [min, max] (radians).
  double distal_angle_min = 0.0;
  double distal_angle_max = 0.0;
  /// theta1 below the first value together with theta2 (wrapped) above the second is a forbidden folded elbow
  /// (radians).
  double folded_proximal_below = 0.0;
  double folded_distal_above = 0.0;
};

/// The numbers that define the hand's kinematics.
struct HandModel {
  double base_distance = 0.074;    ///< l0: between the two finger bases, metres
  double proximal_length = 0.050;  ///< l1, metres
  double distal_length = 0.030;    ///< l2, metres
  Vector2 fingertip_offset = Vector2(15.64e-3, 28.63e-3);  ///< (dx, dz), metres
  double scale = 1.0;              ///< task units per metre
  JointLimits limits;
};

/// Wraps an angle to [-pi, pi].
double WrapAngle(double angle);

class HandKinematics {
 public:
  HandKinematics() = default;
  explicit HandKinematics(const HandModel& model) : model_(model) {}

  const HandModel& model() const { return model_; }

  /// The command of `finger` (0 or 1) for a hand-frame point (task units). The point's y is not used.
  Vector2 Command(int finger, const dexplan::Vector3& hand_point) const;
  /// The hand-frame point (task units, y = 0) whose command is `command`: the inverse of Command in the plane.
  dexplan::Vector3 HandPoint(int finger, const Vector2& command) const;

  /// The link angles (theta1, theta2) that put `finger` at `command`: the closed-form two-link solution on the
  /// second branch (the proximal link clockwise of the base-to-tip line, the elbow bent counter-clockwise), or
  /// nothing when the command is out of reach or the solution breaks a joint limit.
  std::optional<Vector2> Solve(int finger, const Vector2& command) const;
  /// The command that link angles put `finger` at: the exact inverse of Solve.
  Vector2 Reach(int finger, const Vector2& angles) const;
  /// Where `finger`'s base and elbow (the joint between its proximal and distal links) are, in command coordinates
  /// (metres; the base is (-+l0/2, 0)). The distal link runs from the elbow to Reach(finger, angles).
  Vector2 Base(int finger) const;
  Vector2 Elbow(int finger, const Vector2& angles) const;
  /// True when the link angles satisfy the three joint-limit conditions.
  bool WithinLimits(const Vector2& angles) const;

 private:
  /// The command as a point in the finger's own (possibly mirrored) base frame, and back.
  Vector2 ToBase(int finger, const Vector2& command) const;
  Vector2 FromBase(int finger, const Vector2& local) const;

  HandModel model_;
};

}  // namespace ddhand
