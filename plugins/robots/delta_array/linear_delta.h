#pragma once
// The kinematics of one linear delta robot, in its own base frame (origin at the base location, z up).
//
// Three vertical rails stand at the angles 90, 210 and 330 degrees around the robot's vertical axis, at
// `base_radius` from it. A carriage slides on each rail; its height above the base is the actuator value. A rod of
// `link_length` joins each carriage to the effector at `effector_radius` from the effector's centre, on the same
// side as its rail; the effector stays level, so only its position moves (3 translational DoF). The fingertip is
// `tip_offset` above the effector's centre (below when negative).
//
// Because the effector does not turn, rod i behaves as if it joined the effector's centre to the point
// o_i = (base_radius - effector_radius) * (cos a_i, sin a_i) on a virtual rail, so for an effector centre e:
//   inverse:  h_i = e_z + sqrt(L^2 - |e_xy - o_i|^2)       (the carriage above the effector)
//   forward:  e is the intersection of the three spheres of radius L around (o_i, h_i) below the plane of the
//             carriages (the assembly in which every rod slopes down from its carriage to the effector).
// The inverse kinematics accepts only tips in that assembly, so ForwardKinematics(InverseKinematics(p)) == p.
#include <array>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace delta_array {

struct LinearDeltaGeometry {
  double base_radius = 6.0;      ///< rail distance from the robot's axis
  double effector_radius = 1.0;  ///< rod attachment distance from the effector centre
  double link_length = 10.0;     ///< rod length
  double tip_offset = 0.0;       ///< fingertip height above the effector centre
  double actuator_min = 0.0;     ///< lowest carriage height above the base
  double actuator_max = 30.0;    ///< highest carriage height above the base
};

class LinearDelta {
 public:
  /// @pre base_radius != effector_radius (else the carriage heights do not determine the effector), link_length > 0.
  explicit LinearDelta(const LinearDeltaGeometry& geometry);

  const LinearDeltaGeometry& geometry() const { return geometry_; }

  /// The carriage heights that put the fingertip at `tip` (base frame), or nothing when a rod cannot reach it, a
  /// carriage would leave the actuator range, or the effector would not hang below the carriages.
  std::optional<Eigen::Vector3d> InverseKinematics(const Eigen::Vector3d& tip) const;

  /// The fingertip (base frame) for these carriage heights, or nothing when the rods cannot meet. The actuator range
  /// is not checked: this is the geometry of the linkage.
  std::optional<Eigen::Vector3d> ForwardKinematics(const Eigen::Vector3d& heights) const;

 private:
  LinearDeltaGeometry geometry_;
  std::array<Eigen::Vector2d, 3> virtual_rails_;  // o_i: the rails moved in by the effector radius
};

}  // namespace delta_array
