#include "linear_delta.h"

#include <cmath>

namespace delta_array {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

LinearDelta::LinearDelta(const LinearDeltaGeometry& geometry) : geometry_(geometry) {
  const double inset = geometry_.base_radius - geometry_.effector_radius;
  for (int i = 0; i < 3; ++i) {
    const double angle = kPi / 2.0 + 2.0 * kPi * i / 3.0;  // 90, 210, 330 degrees
    virtual_rails_[static_cast<std::size_t>(i)] = inset * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  }
}

std::optional<Eigen::Vector3d> LinearDelta::InverseKinematics(const Eigen::Vector3d& tip) const {
  const Eigen::Vector3d effector = tip - Eigen::Vector3d(0, 0, geometry_.tip_offset);
  const double l2 = geometry_.link_length * geometry_.link_length;
  Eigen::Vector3d heights;
  for (int i = 0; i < 3; ++i) {
    const double reach2 = l2 - (effector.head<2>() - virtual_rails_[static_cast<std::size_t>(i)]).squaredNorm();
    if (!(reach2 >= 0.0)) return std::nullopt;  // the rod is too short (or the tip is not finite)
    heights[i] = effector.z() + std::sqrt(reach2);
    if (heights[i] < geometry_.actuator_min || heights[i] > geometry_.actuator_max) return std::nullopt;
  }
  // Only the assembly with the effector below the plane of the carriages is the forward kinematics' answer.
  const Eigen::Vector3d c0(virtual_rails_[0].x(), virtual_rails_[0].y(), heights[0]);
  const Eigen::Vector3d c1(virtual_rails_[1].x(), virtual_rails_[1].y(), heights[1]);
  const Eigen::Vector3d c2(virtual_rails_[2].x(), virtual_rails_[2].y(), heights[2]);
  Eigen::Vector3d up = (c1 - c0).cross(c2 - c0);
  if (up.z() < 0.0) up = -up;
  if ((effector - c0).dot(up) > 1e-12 * up.norm() * (1.0 + geometry_.link_length)) return std::nullopt;
  return heights;
}

std::optional<Eigen::Vector3d> LinearDelta::ForwardKinematics(const Eigen::Vector3d& heights) const {
  std::array<Eigen::Vector3d, 3> c;
  for (int i = 0; i < 3; ++i) {
    const auto& o = virtual_rails_[static_cast<std::size_t>(i)];
    c[static_cast<std::size_t>(i)] = Eigen::Vector3d(o.x(), o.y(), heights[i]);
  }
  // The three spheres meet on the line through the circumcentre of the carriages, normal to their plane.
  const Eigen::Vector3d a = c[0] - c[2];
  const Eigen::Vector3d b = c[1] - c[2];
  const Eigen::Vector3d normal = a.cross(b);
  const double normal2 = normal.squaredNorm();
  if (!(normal2 > 0.0)) return std::nullopt;
  const Eigen::Vector3d circumcentre =
      c[2] + (a.squaredNorm() * b - b.squaredNorm() * a).cross(normal) / (2.0 * normal2);
  const double l2 = geometry_.link_length * geometry_.link_length;
  double depth2 = l2 - (c[0] - circumcentre).squaredNorm();
  if (depth2 < 0.0 && depth2 > -1e-12 * l2) depth2 = 0.0;  // rods exactly horizontal, up to rounding
  if (!(depth2 >= 0.0)) return std::nullopt;
  Eigen::Vector3d up = normal / std::sqrt(normal2);
  if (up.z() < 0.0) up = -up;
  const Eigen::Vector3d effector = circumcentre - std::sqrt(depth2) * up;
  return effector + Eigen::Vector3d(0, 0, geometry_.tip_offset);
}

}  // namespace delta_array
