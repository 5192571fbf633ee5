// Stage 1 of ceres_trajectory: the object poses smoothed on R^3 x the unit quaternions (trajectory.h).
#include "trajectory.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <ceres/ceres.h>
#include <ceres/manifold.h>
#include <ceres/rotation.h>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/math.h>

#include "ceres_solve.h"

namespace dexplan::ceres_trajectory {

namespace {

/// The body twist (v, w) from pose a to pose b, as BodyTwistTowards: v = R_a^T (p_b - p_a), w the rotation vector
/// of q_a^-1 q_b (shortest way). Quaternions are stored as Eigen stores them: x, y, z, w.
template <typename T>
void BodyTwist(const T* pa, const T* qa, const T* pb, const T* qb, T* twist) {
  const Eigen::Map<const Eigen::Quaternion<T>> a(qa);
  const Eigen::Map<const Eigen::Quaternion<T>> b(qb);
  const Eigen::Map<const Eigen::Matrix<T, 3, 1>> p0(pa);
  const Eigen::Map<const Eigen::Matrix<T, 3, 1>> p1(pb);
  const Eigen::Quaternion<T> ai = a.conjugate();
  const Eigen::Matrix<T, 3, 1> v = ai * (p1 - p0);
  const Eigen::Quaternion<T> r = ai * b;
  T wxyz[4] = {r.w(), r.x(), r.y(), r.z()};
  if (r.w() < T(0)) {
    for (T& c : wxyz) c = -c;
  }
  T w[3];
  ceres::QuaternionToAngleAxis(wxyz, w);
  for (int j = 0; j < 3; ++j) {
    twist[j] = v[j];
    twist[3 + j] = w[j];
  }
}

/// Second differences of position (world) and rotation (body increments) at the middle of three poses.
struct Smoothness {
  double translation_scale;
  double rotation_scale;
  template <typename T>
  bool operator()(const T* p0, const T* q0, const T* p1, const T* q1, const T* p2, const T* q2, T* r) const {
    T a[6], b[6];
    BodyTwist(p0, q0, p1, q1, a);
    BodyTwist(p1, q1, p2, q2, b);
    for (int j = 0; j < 3; ++j) {
      r[j] = T(translation_scale) * (p0[j] - T(2) * p1[j] + p2[j]);
      r[3 + j] = T(rotation_scale) * (b[3 + j] - a[3 + j]);
    }
    return true;
  }
};

/// The distance of a pose from the search's.
struct Fidelity {
  std::array<double, 3> p0;
  std::array<double, 4> q0;
  double translation_scale;
  double rotation_scale;
  template <typename T>
  bool operator()(const T* p, const T* q, T* r) const {
    const T pa[3] = {T(p0[0]), T(p0[1]), T(p0[2])};
    const T qa[4] = {T(q0[0]), T(q0[1]), T(q0[2]), T(q0[3])};
    T twist[6];
    BodyTwist(pa, qa, p, q, twist);
    for (int j = 0; j < 3; ++j) {
      r[j] = T(translation_scale) * (p[j] - pa[j]);
      r[3 + j] = T(rotation_scale) * twist[3 + j];
    }
    return true;
  }
};

/// Rows of an environment contact's Jacobian applied to the step's body twist: its normal velocity (contacting)
/// and tangential velocity (sticking) stay zero. Unused rows are zero.
struct ContactMotion {
  Eigen::Matrix<double, 3, 6> rows;
  template <typename T>
  bool operator()(const T* pa, const T* qa, const T* pb, const T* qb, T* r) const {
    T twist[6];
    BodyTwist(pa, qa, pb, qb, twist);
    for (int i = 0; i < 3; ++i) {
      r[i] = T(0);
      for (int j = 0; j < 6; ++j) r[i] += T(rows(i, j)) * twist[j];
    }
    return true;
  }
};

/// A sliding contact keeps sliding forwards: the hinge on `row` . twist (its tangential velocity along its sliding
/// direction over the step) falling below `least`.
struct SlidesOn {
  Eigen::Matrix<double, 1, 6> row;
  double least;
  double scale;
  template <typename T>
  bool operator()(const T* pa, const T* qa, const T* pb, const T* qb, T* r) const {
    T twist[6];
    BodyTwist(pa, qa, pb, qb, twist);
    T along(0);
    for (int j = 0; j < 6; ++j) along += T(row(0, j)) * twist[j];
    r[0] = along < T(least) ? T(scale) * (T(least) - along) : T(0);
    return true;
  }
};

/// The linearised signed distance of an object point from the environment's tangent plane: d0 + m . (x - x0),
/// x the world position of the object-frame point c at pose (p, q), x0 where it was, m the plane's outward normal
/// there (the contact normal, into the object, in the world frame).
struct PlaneDistance {
  Vector3 m;
  Vector3 x0;
  Vector3 c;
  double d0 = 0.0;
  template <typename T>
  T operator()(const T* p, const T* q) const {
    const Eigen::Map<const Eigen::Quaternion<T>> rot(q);
    const Eigen::Matrix<T, 3, 1> x = rot * c.cast<T>() + Eigen::Map<const Eigen::Matrix<T, 3, 1>>(p);
    return T(d0) + m.cast<T>().dot(x - x0.cast<T>());
  }
};

/// An environment contact stays on the environment's tangent plane at the search's pose (its gap unchanged).
struct OnPlane {
  PlaneDistance distance;
  double scale;
  template <typename T>
  bool operator()(const T* p, const T* q, T* r) const {
    r[0] = T(scale) * distance(p, q);
    return true;
  }
};

/// A point of the object that penetrates the environment at the current pose (d0 < 0) comes out of it: a hinge on
/// its linearised signed distance, zero once it is out.
struct OutOfEnvironment {
  PlaneDistance distance;
  double scale;
  template <typename T>
  bool operator()(const T* p, const T* q, T* r) const {
    const T d = distance(p, q);
    r[0] = d < T(0) ? T(-scale) * d : T(0);
    return true;
  }
};

bool SamePose(const Pose& a, const Pose& b) { return PoseDistance(a, b, 1.0, 1.0) < 1e-12; }

}  // namespace


Pose BlendPose(const Pose& from, const Pose& to, double alpha) {
  if (alpha <= 0.0) return from;
  if (alpha >= 1.0) return to;
  return Pose(from.position + alpha * (to.position - from.position),
              from.orientation.slerp(alpha, to.orientation).normalized());
}

SmoothingResult SmoothPoses(const std::vector<PlanStep>& steps, double translation_weight, double rotation_weight,
                            const SmoothingOptions& options, const Deadline& deadline, const WorldView* world) {
  SmoothingResult out;
  const std::size_t n = steps.size();
  for (const PlanStep& s : steps) out.poses.push_back(s.object_pose);
  if (n < 3) {
    out.solved = true;
    out.message = "nothing to smooth";
    return out;
  }
  // Which poses stay: the ends, the relocation steps and the rest either side of every interval without motion.
  std::vector<bool> fixed(n, false);
  std::vector<bool> moves(n - 1, false);
  fixed.front() = fixed.back() = true;
  std::vector<double> lengths;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    moves[i] = !SamePose(steps[i].object_pose, steps[i + 1].object_pose);
    if (!moves[i]) fixed[i] = fixed[i + 1] = true;
    if (moves[i]) {
      lengths.push_back(PoseDistance(steps[i].object_pose, steps[i + 1].object_pose, translation_weight, rotation_weight));
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (steps[i].relocation) fixed[i] = true;
  }
  if (std::all_of(fixed.begin(), fixed.end(), [](bool f) { return f; }) || lengths.empty()) {
    out.solved = true;
    out.message = "nothing to smooth";
    return out;
  }
  std::nth_element(lengths.begin(), lengths.begin() + static_cast<long>(lengths.size() / 2), lengths.end());
  const double step = std::max(lengths[lengths.size() / 2], 1e-9);

  std::vector<std::array<double, 3>> p(n);
  std::vector<std::array<double, 4>> q(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Pose& x = steps[i].object_pose;
    p[i] = {x.position.x(), x.position.y(), x.position.z()};
    q[i] = {x.orientation.x(), x.orientation.y(), x.orientation.z(), x.orientation.w()};
  }
  ceres::Problem::Options problem_options;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  ceres::EigenQuaternionManifold quaternion;
  for (std::size_t i = 0; i < n; ++i) {
    problem.AddParameterBlock(p[i].data(), 3);
    problem.AddParameterBlock(q[i].data(), 4, &quaternion);
  }
  const double ts = translation_weight / step;
  const double rs = rotation_weight / step;
  // Smoothness wherever three poses move on both sides of the middle one.
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (!moves[i - 1] || !moves[i] || (fixed[i - 1] && fixed[i] && fixed[i + 1])) continue;
    auto* cost = new ceres::AutoDiffCostFunction<Smoothness, 6, 3, 4, 3, 4, 3, 4>(
        new Smoothness{options.smoothness_weight * ts, options.smoothness_weight * rs});
    problem.AddResidualBlock(cost, nullptr, p[i - 1].data(), q[i - 1].data(), p[i].data(), q[i].data(),
                             p[i + 1].data(), q[i + 1].data());
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (fixed[i]) continue;
    auto* cost = new ceres::AutoDiffCostFunction<Fidelity, 6, 3, 4>(
        new Fidelity{p[i], q[i], options.fidelity_weight * ts, options.fidelity_weight * rs});
    problem.AddResidualBlock(cost, nullptr, p[i].data(), q[i].data());
  }
  // The contact sequence: every environment contact of a moving step keeps its role.
  const double cs = options.contact_weight * ts;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (!moves[i] || steps[i].relocation || (fixed[i] && fixed[i + 1])) continue;
    const Pose& a = steps[i].object_pose;
    const Twist twist = BodyTwistTowards(a, steps[i + 1].object_pose);
    for (const ContactPoint& c : steps[i].environment_contacts) {
      const Eigen::Matrix<double, 3, 6> j = ContactJacobian(c);
      const Vector3 u = j * twist;
      if (u.z() > options.sliding_tolerance) continue;  // separating: free to leave
      ContactMotion motion{Eigen::Matrix<double, 3, 6>::Zero()};
      motion.rows.row(2) = cs * j.row(2);
      const double speed = u.head<2>().norm();
      if (speed <= options.sliding_tolerance) motion.rows.topRows<2>() = cs * j.topRows<2>();
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ContactMotion, 3, 3, 4, 3, 4>(new ContactMotion(motion)),
                               nullptr, p[i].data(), q[i].data(), p[i + 1].data(), q[i + 1].data());
      if (speed > options.sliding_tolerance) {
        // A sliding contact keeps sliding the way it slid: its tangential velocity along its sliding direction at
        // least twice the tolerance, or what it was (its direction may turn, as a smoother push turns it).
        SlidesOn slides{(u.x() / speed) * j.row(0) + (u.y() / speed) * j.row(1),
                        std::min(2.0 * options.sliding_tolerance, speed), cs};
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<SlidesOn, 1, 3, 4, 3, 4>(new SlidesOn(slides)),
                                 nullptr, p[i].data(), q[i].data(), p[i + 1].data(), q[i + 1].data());
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (fixed[i]) continue;
    const Pose& a = steps[i].object_pose;
    const Twist twist = i + 1 < n ? BodyTwistTowards(a, steps[i + 1].object_pose) : Twist::Zero();
    for (const ContactPoint& c : steps[i].environment_contacts) {
      if (ContactJacobian(c).row(2).dot(twist) > options.sliding_tolerance) continue;
      OnPlane plane{{a.RotateVector(c.normal), a.TransformPoint(c.position), c.position, 0.0}, cs};
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<OnPlane, 1, 3, 4>(new OnPlane(plane)), nullptr,
                               p[i].data(), q[i].data());
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!fixed[i]) continue;
    problem.SetParameterBlockConstant(p[i].data());
    problem.SetParameterBlockConstant(q[i].data());
  }

  auto read = [&](std::size_t i) {
    const Eigen::Quaterniond qi(q[i][3], q[i][0], q[i][1], q[i][2]);
    return Pose(Vector3(p[i][0], p[i][1], p[i][2]), qi.normalized());
  };
  // Solve; then, where the world is given, the points the smoothed poses push into the environment (the project's
  // own contact generation finds them) come out of it, and solve again, a few rounds at most.
  int added = 0;
  for (int round = 0; round <= options.penetration_rounds; ++round) {
    const ceres::Solver::Summary summary = SolveWithin(problem, options.max_iterations, deadline);
    out.solved = summary.IsSolutionUsable();
    out.message = summary.BriefReport();
    if (!out.solved) return out;
    if (world == nullptr || round == options.penetration_rounds || deadline.Expired()) break;
    int found = 0;
    for (std::size_t i = 0; i < n && !deadline.Expired(); ++i) {
      if (fixed[i]) continue;
      const Pose pose = read(i);
      if (!pose.IsValid()) break;
      for (const ContactPoint& c : world->EnvironmentContacts(pose)) {
        if (!(c.signed_distance < -options.penetration_depth)) continue;
        OutOfEnvironment out_of{{pose.RotateVector(c.normal), pose.TransformPoint(c.position), c.position,
                                 c.signed_distance},
                                cs};
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<OutOfEnvironment, 1, 3, 4>(new OutOfEnvironment(out_of)),
                                 nullptr, p[i].data(), q[i].data());
        ++found;
      }
    }
    if (found == 0 || deadline.Expired()) break;
    added += found;
  }
  if (added > 0) out.message += " (" + std::to_string(added) + " penetrating points kept out)";
  for (std::size_t i = 0; i < n; ++i) {
    if (fixed[i]) continue;
    out.poses[i] = read(i);
    if (!out.poses[i].IsValid()) {
      out.solved = false;
      out.message = "the smoothed pose of step " + std::to_string(i) + " is not finite";
      return out;
    }
  }
  return out;
}

}  // namespace dexplan::ceres_trajectory
