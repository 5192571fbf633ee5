#include "dexplan/sdk/math.h"

#include <algorithm>
#include <cmath>

DEXPLAN_SDK_NAMESPACE_BEGIN

Matrix3 Skew(const Vector3& v) {
  Matrix3 s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

Matrix6 Adjoint(const Pose& t) {
  const Matrix3 r = t.Rotation();
  Matrix6 ad = Matrix6::Zero();
  ad.topLeftCorner<3, 3>() = r;
  ad.topRightCorner<3, 3>() = Skew(t.position) * r;
  ad.bottomRightCorner<3, 3>() = r;
  return ad;
}

Pose ExpTwist(const Twist& twist) {
  const Vector3 v = twist.head<3>();
  const Vector3 w = twist.tail<3>();
  const double theta = w.norm();
  Pose out;
  if (theta < 1e-9) {
    out.position = v + 0.5 * w.cross(v);  // second order in theta
    out.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(theta, theta > 0 ? Vector3(w / theta) : Vector3::UnitZ()));
    out.orientation.normalize();
    return out;
  }
  const Vector3 axis = w / theta;
  const Matrix3 k = Skew(axis);
  // V = I + (1 - cos t)/t K + (t - sin t)/t K^2, with K the unit-axis skew matrix and t the angle.
  const Matrix3 V = Matrix3::Identity() + ((1.0 - std::cos(theta)) / theta) * k + ((theta - std::sin(theta)) / theta) * k * k;
  out.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(theta, axis));
  out.position = V * v;
  return out;
}

Twist LogPose(const Pose& t) {
  const Eigen::AngleAxisd aa(t.orientation.normalized());
  double theta = aa.angle();
  Vector3 axis = aa.axis();
  if (theta > M_PI) {
    theta = 2 * M_PI - theta;
    axis = -axis;
  }
  Twist out;
  if (theta < 1e-9) {
    out << t.position, Vector3::Zero();
    return out;
  }
  const Matrix3 k = Skew(axis);
  const double half = 0.5 * theta;
  // V^-1 = I - t/2 K + (1 - (t/2) cot(t/2)) K^2.
  const Matrix3 v_inv = Matrix3::Identity() - half * k + (1.0 - half * std::cos(half) / std::sin(half)) * k * k;
  out << v_inv * t.position, theta * axis;
  return out;
}

Pose IntegrateBodyTwist(const Pose& x, const Twist& body_twist) { return x * ExpTwist(body_twist); }

Twist BodyTwistTowards(const Pose& from, const Pose& to) {
  const Pose rel = from.Inverse() * to;
  Eigen::AngleAxisd aa(rel.orientation.normalized());
  double angle = aa.angle();
  Vector3 axis = aa.axis();
  if (angle > M_PI) {
    angle = 2 * M_PI - angle;
    axis = -axis;
  }
  Twist out;
  out << rel.position, angle * axis;
  return out;
}

double AngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  // From the relative rotation's vector and scalar parts: atan2 stays exact near zero, where acos of a dot product
  // rounded just below 1 would give an angle of about 1e-8 between a rotation and itself.
  const Eigen::Quaterniond r = a.normalized().conjugate() * b.normalized();
  return 2.0 * std::atan2(r.vec().norm(), std::abs(r.w()));
}

double PoseDistance(const Pose& a, const Pose& b, double translation_weight, double rotation_weight) {
  return translation_weight * (a.position - b.position).norm() +
         rotation_weight * AngleBetween(a.orientation, b.orientation);
}

Pose SteerTowards(const Pose& from, const Pose& to, double max_translation, double max_rotation) {
  Pose out;
  const Vector3 dp = to.position - from.position;
  const double dist = dp.norm();
  out.position = dist > max_translation ? Vector3(from.position + dp * (max_translation / dist)) : to.position;
  const double angle = AngleBetween(from.orientation, to.orientation);
  out.orientation = angle > max_rotation ? from.orientation.slerp(max_rotation / angle, to.orientation).normalized()
                                         : to.orientation;
  return out;
}

DEXPLAN_SDK_NAMESPACE_END
