// The DDHand's planar two-link kinematics (see kinematics.h).
#include "kinematics.h"

#include <cmath>

namespace ddhand {

double WrapAngle(double angle) {
  return std::remainder(angle, 2.0 * M_PI);  // in [-pi, pi]
}

Vector2 HandKinematics::Command(int finger, const dexplan::Vector3& hand_point) const {
  const double s = model_.scale;
  const double dx = finger == 0 ? -model_.fingertip_offset.x() : model_.fingertip_offset.x();
  return Vector2(hand_point.x() / s + dx, hand_point.z() / s + model_.fingertip_offset.y());
}

dexplan::Vector3 HandKinematics::HandPoint(int finger, const Vector2& command) const {
  const double s = model_.scale;
  const double dx = finger == 0 ? -model_.fingertip_offset.x() : model_.fingertip_offset.x();
  return dexplan::Vector3(s * (command.x() - dx), 0.0, s * (command.y() - model_.fingertip_offset.y()));
}

Vector2 HandKinematics::ToBase(int finger, const Vector2& command) const {
  const double half = 0.5 * model_.base_distance;
  // Finger 1 is mirrored so that both fingers bend the same way in their own frames.
  return finger == 0 ? Vector2(command.x() + half, command.y()) : Vector2(half - command.x(), command.y());
}

Vector2 HandKinematics::FromBase(int finger, const Vector2& local) const {
  const double half = 0.5 * model_.base_distance;
  return finger == 0 ? Vector2(local.x() - half, local.y()) : Vector2(half - local.x(), local.y());
}

std::optional<Vector2> HandKinematics::Solve(int finger, const Vector2& command) const {
  const double l1 = model_.proximal_length;
  const double l2 = model_.distal_length;
  const Vector2 p = ToBase(finger, command);
  const double r2 = p.squaredNorm();
  // The tip is reachable when |l1 - l2| <= |p| <= l1 + l2. The product of the two margins is sigma^2, where
  // sigma = 2 l1 l2 sin(elbow) is four times the area of the triangle base-elbow-tip.
  const double outer = (l1 + l2) * (l1 + l2) - r2;
  const double inner = r2 - (l1 - l2) * (l1 - l2);
  if (outer < 0.0 || inner < 0.0 || r2 <= 0.0) return std::nullopt;
  const double sigma = std::sqrt(outer * inner);
  // The proximal link sits clockwise of the base-to-tip line by the triangle's angle at the base, and the elbow
  // turns counter-clockwise by its exterior angle, in [0, pi].
  const double base_angle = std::atan2(sigma, r2 + l1 * l1 - l2 * l2);
  const double elbow = std::atan2(sigma, r2 - l1 * l1 - l2 * l2);
  const double theta1 = WrapAngle(std::atan2(p.y(), p.x()) - base_angle);
  const Vector2 angles(theta1, theta1 + elbow);
  if (!WithinLimits(angles)) return std::nullopt;
  return angles;
}

Vector2 HandKinematics::Reach(int finger, const Vector2& angles) const {
  const double l1 = model_.proximal_length;
  const double l2 = model_.distal_length;
  const Vector2 local(l1 * std::cos(angles.x()) + l2 * std::cos(angles.y()),
                      l1 * std::sin(angles.x()) + l2 * std::sin(angles.y()));
  return FromBase(finger, local);
}

Vector2 HandKinematics::Base(int finger) const { return FromBase(finger, Vector2::Zero()); }

Vector2 HandKinematics::Elbow(int finger, const Vector2& angles) const {
  const double l1 = model_.proximal_length;
  return FromBase(finger, Vector2(l1 * std::cos(angles.x()), l1 * std::sin(angles.x())));
}

bool HandKinematics::WithinLimits(const Vector2& angles) const {
  const JointLimits& limits = model_.limits;
  const double theta1 = angles.x();
  const double theta2 = WrapAngle(angles.y());
  if (std::abs(model_.proximal_length * std::sin(theta1 - angles.y())) < limits.distal_line_clearance) return false;
  if (theta2 < limits.distal_angle_min || theta2 > limits.distal_angle_max) return false;
  if (theta1 < limits.folded_proximal_below && theta2 > limits.folded_distal_above) return false;
  return true;
}

}  // namespace ddhand
