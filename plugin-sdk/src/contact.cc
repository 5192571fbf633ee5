#include "dexplan/sdk/contact.h"

#include <cmath>

#include <Eigen/Geometry>

DEXPLAN_SDK_NAMESPACE_BEGIN

Matrix3 ContactFrameRotation(const Vector3& normal) {
  const Vector3 z = normal.normalized();
  // The rotation taking e_z to z about the axis e_z x z; for z = -e_z, a half turn about x.
  const Vector3 axis = Vector3::UnitZ().cross(z);
  const double s = axis.norm();
  const double c = z.z();
  if (s < 1e-12) {
    return c > 0 ? Matrix3::Identity() : Matrix3(Eigen::AngleAxisd(M_PI, Vector3::UnitX()));
  }
  return Matrix3(Eigen::AngleAxisd(std::atan2(s, c), axis / s));
}

Eigen::Matrix3Xd FrictionConeEdges(double mu, int edges) {
  Eigen::Matrix3Xd e(3, edges);
  for (int k = 0; k < edges; ++k) {
    const double a = 2.0 * M_PI * k / edges;
    e.col(k) << mu * std::cos(a), mu * std::sin(a), 1.0;
  }
  return e;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> ContactWrenchGenerators(const ContactPoint& contact, double mu, int edges) {
  const Matrix3 r = ContactFrameRotation(contact.normal);
  const Eigen::Matrix3Xd f = mu > 0 ? FrictionConeEdges(mu, edges) : Eigen::Matrix3Xd(Vector3::UnitZ());
  Eigen::Matrix<double, 6, Eigen::Dynamic> w(6, f.cols());
  for (Eigen::Index k = 0; k < f.cols(); ++k) {
    const Vector3 force = r * f.col(k);
    w.col(k) << force, contact.position.cross(force);
  }
  return w;
}

Eigen::Matrix<double, 3, 6> ContactJacobian(const ContactPoint& contact) {
  const Matrix3 rt = ContactFrameRotation(contact.normal).transpose();
  Eigen::Matrix<double, 3, 6> j;
  // v + w x p = v - p x w = [I, -p^] (v, w)
  Matrix3 p_hat;
  const Vector3& p = contact.position;
  p_hat << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
  j.leftCols<3>() = rt;
  j.rightCols<3>() = -rt * p_hat;
  return j;
}

Eigen::Matrix<double, 1, 6> ContactNormalRow(const ContactPoint& contact) {
  const Vector3 n = contact.normal.normalized();
  Eigen::Matrix<double, 1, 6> row;
  row << n.transpose(), contact.position.cross(n).transpose();
  return row;
}

std::vector<ContactPoint> PatchContactPoints(const ContactPoint& contact, double radius) {
  const Matrix3 r = ContactFrameRotation(contact.normal);
  std::vector<ContactPoint> points;
  points.reserve(3);
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * M_PI * k / 3.0;
    const Vector3 offset = radius * (std::cos(a) * r.col(0) + std::sin(a) * r.col(1));
    points.emplace_back(contact.position + offset, contact.normal, contact.signed_distance);
  }
  return points;
}

std::vector<ContactPoint> LineContactPoints(const ContactPoint& contact, const Vector3& axis, double length) {
  const Vector3 n = contact.normal.normalized();
  Vector3 a = axis - axis.dot(n) * n;
  if (a.norm() < 1e-12) a = ContactFrameRotation(n).col(0);
  a.normalize();
  return {ContactPoint(contact.position - 0.5 * length * a, contact.normal, contact.signed_distance),
          ContactPoint(contact.position + 0.5 * length * a, contact.normal, contact.signed_distance)};
}

ContactMode ModeOfVelocity(const std::vector<ContactPoint>& contacts, const Twist& twist, double tolerance) {
  ContactMode mode(std::vector<ContactState>(contacts.size()), std::vector<SlidingDirection>(contacts.size()));
  auto sign = [tolerance](double x) -> std::int8_t { return x > tolerance ? 1 : (x < -tolerance ? -1 : 0); };
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Vector3 u = ContactJacobian(contacts[i]) * twist;
    if (u.z() > tolerance) {
      mode.states[i] = ContactState::kSeparating;
    } else if (u.head<2>().norm() > tolerance) {
      mode.sliding[i] = {sign(u.x()), sign(u.y())};
    }
  }
  return mode;
}

double FrictionConeMargin(const Vector3& force, const Vector3& normal, double mu) {
  const double fn = force.dot(normal);
  const double ft = (force - fn * normal).norm();
  return std::atan(mu) - std::atan2(ft, fn);
}

Wrench WorldWrenchInObjectFrame(const Wrench& world, const Pose& object_pose) {
  const Matrix3 rt = object_pose.Rotation().transpose();
  Wrench w;
  w << rt * world.head<3>(), rt * world.tail<3>();
  return w;
}

DEXPLAN_SDK_NAMESPACE_END
