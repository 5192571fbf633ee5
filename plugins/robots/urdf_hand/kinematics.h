#pragma once
// The URDF hand's fingers over its kinematic tree (model.h): one chain per fingertip link, from the root down to
// it. A finger's joints are the moving, non-mimic joints of its chain that no other chain uses, in chain order; the
// hand's joint vector is the fingers' joints, finger by finger. Every other joint holds a fixed value (joint_values,
// or zero clamped into its limits); mimic joints follow their master (multiplier * master + offset).
//
// Everything here is in the URDF root frame and URDF metres: forward kinematics of the tip point, its position
// Jacobian, inverse kinematics under the joint limits (damped least squares from a few seeds, then Ceres' bounded
// solver), and the reach grid each finger's sampled workspace is stored in.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <dexplan/sdk/errors.h>

#include "model.h"

namespace urdf_hand {

using VectorX = Eigen::VectorXd;
/// The most moving joints a finger's chain may have (a config error beyond).
constexpr int kMaxChainJoints = 16;
/// One finger's position Jacobian and joints, sized at run time but stored inline (no allocation in IK).
using Jacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxChainJoints>;
using FingerJoints = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxChainJoints, 1>;

struct FingertipSpec {
  std::string link;
  Vector3 point = Vector3::Zero();  ///< the tip point in the link frame, metres
  double radius = 0.01;             ///< metres
  bool patch = false;
  VectorX rest;                     ///< the finger's joints when it touches nothing; empty: 0 clamped into limits
  dexplan::SourceLocation where;    ///< the config entry, for messages
};

struct JointValueSpec {
  std::string joint;
  double value = 0.0;
  dexplan::SourceLocation where;
};

/// A finger's joints' sampled tip positions, as occupied cells of a grid in the root frame (dilated by one cell),
/// so that most targets out of reach are rejected before any inverse kinematics.
class ReachGrid {
 public:
  ReachGrid() = default;
  /// Marks the cells of `points`, then every cell next to a marked one; `cells` along the longest side.
  ReachGrid(const std::vector<Vector3>& points, int cells);
  /// False when `p` is certainly out of the sampled reach (outside every marked cell).
  bool MayReach(const Vector3& p) const;
  double cell() const { return cell_; }
  std::size_t marked() const;

 private:
  Vector3 origin_ = Vector3::Zero();
  double cell_ = 1.0;
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  std::vector<bool> occupied_;
};

struct Finger {
  std::string tip_name;
  int tip_link = -1;
  Vector3 point = Vector3::Zero();
  double radius = 0.01;
  bool patch = false;
  std::vector<int> joints;  ///< model joints that are this finger's, chain order
  int offset = 0;           ///< index of its first joint in the hand's joint vector
  VectorX lower, upper, rest;
  ReachGrid reach;
  std::vector<VectorX> seed_joints;  ///< sampled joints and their tip points, for IK seeds
  std::vector<Vector3> seed_points;
  int size() const { return static_cast<int>(joints.size()); }
};

struct IkOptions {
  int max_iterations = 60;
  int seeds = 4;            ///< nearest sampled configurations tried after the given seed
  double tolerance = 1e-10; ///< metres
  bool use_dls = true;
  bool use_ceres = true;    ///< Ceres' bounded solver where damped least squares fails
};

class Kinematics {
 public:
  Kinematics() = default;
  /// Builds the fingers; `where` locates the config for messages. Throws ConfigError for a fingertip link not in
  /// the URDF (naming the nearest), two fingertips on one chain, a finger without a joint of its own, a mimic
  /// joint on a finger's chain following another finger's joint, and a joint_values joint that does not exist,
  /// that a finger moves, or whose value is outside its limits.
  Kinematics(Model model, std::vector<FingertipSpec> tips, const std::vector<JointValueSpec>& values,
             const dexplan::SourceLocation& where, int samples_per_finger = 20000);

  const Model& model() const { return model_; }
  int NumFingers() const { return static_cast<int>(fingers_.size()); }
  int NumJoints() const { return num_joints_; }
  const Finger& finger(int f) const { return fingers_[static_cast<std::size_t>(f)]; }
  std::vector<std::string> JointNames() const;
  /// The hand's joints at rest.
  VectorX Rest() const;

  /// The tip point of finger f for its joints q, root frame; with its position Jacobian (3 x q.size()) when asked.
  Vector3 Tip(int f, const Eigen::Ref<const VectorX>& q, Jacobian* jacobian = nullptr) const;
  /// Every model joint's value for the hand's joints (fixed values, the fingers' joints, mimic joints).
  VectorX ModelValues(const VectorX& hand_joints) const;
  /// Every link's frame in the root frame, for model joint values.
  std::vector<Transform> LinkFrames(const VectorX& model_values) const;

  /// Finger f's joints (within limits) putting its tip at `target` (root frame), from `seed` when given, then the
  /// nearest sampled configurations, then rest; nothing when none converges. Deterministic.
  std::optional<VectorX> Solve(int f, const Vector3& target, const VectorX* seed = nullptr,
                               const IkOptions& options = {}) const;
  /// Up to `most` different solutions (within limits, more than 1e-3 apart in joint space) putting finger f's tip
  /// at `target`: from `seed` when given, then from each of the nearest sampled configurations. For callers that
  /// need a solution meeting further conditions (clear of collisions) when the first does not. Deterministic.
  std::vector<VectorX> Solutions(int f, const Vector3& target, const VectorX* seed, int most,
                                 const IkOptions& options = {}) const;
  /// One damped-least-squares run from `seed` (clamped into the limits); `end`, when given, receives the joints
  /// it ended at and `residual` their distance to the target, converged or not.
  std::optional<VectorX> SolveDls(int f, const Vector3& target, const VectorX& seed, const IkOptions& options,
                                  VectorX* end = nullptr, double* residual = nullptr) const;
  /// One Ceres run with the joint limits as parameter bounds.
  std::optional<VectorX> SolveCeres(int f, const Vector3& target, const VectorX& seed, const IkOptions& options) const;

  /// Whether `q` is within finger f's limits (up to 1e-12).
  bool WithinLimits(int f, const VectorX& q) const;

 private:
  struct Step {
    int joint = -1;
    int dof = -1;         ///< index into the finger's joints, or -1
    double factor = 1.0;  ///< d value / d q[dof] (a mimic's multiplier)
    double constant = 0.0;
    // The joint's motion, precomputed: origin rotation r and translation t; for a revolute joint about unit
    // axis a (K = [a]x), r * rot(a, v) = r + sin(v) rk + (1 - cos(v)) rk2 with rk = r K, rk2 = r K^2.
    Joint::Type type = Joint::Type::kFixed;
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity(), rk = Eigen::Matrix3d::Zero(), rk2 = Eigen::Matrix3d::Zero();
    Vector3 t = Vector3::Zero();
    Vector3 axis = Vector3::UnitX();
  };

  /// Indices of the k sampled configurations of finger f whose tips are nearest `target`, nearest first.
  std::vector<int> NearestSamples(int f, const Vector3& target, int k) const;

  Model model_;
  std::vector<Finger> fingers_;
  std::vector<std::vector<Step>> steps_;  ///< per finger: its chain, root first
  VectorX fixed_;                         ///< per model joint: its value when no finger moves it
  std::vector<int> owner_;                ///< per model joint: the finger moving it, or -1
  int num_joints_ = 0;
};

}  // namespace urdf_hand
