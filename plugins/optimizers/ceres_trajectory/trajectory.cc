#include "trajectory.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>

#include <ceres/ceres.h>
#include <ceres/manifold.h>
#include <ceres/rotation.h>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/math.h>
#include <dexplan/sdk/solvers.h>

namespace dexplan::ceres_trajectory {

namespace {

using Row6 = Eigen::Matrix<double, 1, 6>;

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

ceres::LinearSolverType SparseOrDense() {
  if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE) ||
      ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)) {
    return ceres::SPARSE_NORMAL_CHOLESKY;
  }
  return ceres::DENSE_QR;
}

/// Solves with at most `iterations` iterations, within the deadline, on one thread (same input, same output).
ceres::Solver::Summary SolveWithin(ceres::Problem& problem, int iterations, const Deadline& deadline) {
  ceres::Solver::Options o;
  o.max_num_iterations = iterations;
  o.max_solver_time_in_seconds = std::max(1e-3, std::min(deadline.RemainingSeconds(), 1e6));
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  o.linear_solver_type = SparseOrDense();
  ceres::Solver::Summary summary;
  ceres::Solve(o, &problem, &summary);
  return summary;
}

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

namespace {

/// A contact's force directions (object frame), and whether its margin counts.
struct Pusher {
  const ContactPoint* contact = nullptr;
  double mu = 0.0;
  bool cone = false;  ///< sticking: a friction cone, shrunk by the bisection; else one fixed direction (sliding)
  Vector3 direction = Vector3::Zero();
};

/// The unit tangential velocity direction of a contact point (object frame), or zero below the tolerance.
Vector3 SlidingDirectionOf(const ContactPoint& c, const Twist& twist, double tolerance) {
  const Vector3 u = ContactJacobian(c) * twist;
  const double speed = u.head<2>().norm();
  if (speed <= tolerance) return Vector3::Zero();
  return ContactFrameRotation(c.normal) * Vector3(u.x() / speed, u.y() / speed, 0.0);
}

std::vector<Pusher> Pushers(const MechanicsQuery& query, const ObjectProperties& object,
                            const Mechanics::Capabilities& capabilities, double sliding_tolerance) {
  std::vector<Pusher> out;
  for (std::size_t k = 0; k < query.environment_contacts.size(); ++k) {
    const ContactPoint& c = query.environment_contacts[k];
    Pusher pusher;
    pusher.contact = &c;
    pusher.mu = object.environment_friction;
    const bool contacting = capabilities.environment_forces && query.environment_mode.IsContacting(k);
    if (contacting) {
      const Vector3 slide = SlidingDirectionOf(c, query.object_twist, sliding_tolerance);
      if (slide.squaredNorm() == 0.0) {
        pusher.cone = true;
      } else {
        pusher.direction = c.normal - pusher.mu * slide;
      }
    }
    out.push_back(pusher);  // a separating contact has neither cone nor direction: no force
  }
  for (const ContactPoint& c : query.robot_contacts) out.push_back({&c, object.robot_friction, true, Vector3::Zero()});
  return out;
}

/// The generator matrix with every cone's friction scaled by `shrink`; `owner` the pusher of each column.
void Generators(const std::vector<Pusher>& pushers, double shrink, int edges, Eigen::MatrixXd& w,
                std::vector<std::size_t>& owner, std::vector<Vector3>& directions) {
  owner.clear();
  directions.clear();
  for (std::size_t k = 0; k < pushers.size(); ++k) {
    const Pusher& p = pushers[k];
    if (p.cone) {
      const Matrix3 frame = ContactFrameRotation(p.contact->normal);
      const Eigen::Matrix3Xd cone = FrictionConeEdges(p.mu * shrink, edges);
      for (Eigen::Index j = 0; j < cone.cols(); ++j) {
        directions.push_back(frame * cone.col(j));
        owner.push_back(k);
      }
    } else if (p.direction.squaredNorm() > 0.0) {
      directions.push_back(p.direction);
      owner.push_back(k);
    }
  }
  w.resize(6, static_cast<Eigen::Index>(directions.size()));
  for (std::size_t j = 0; j < directions.size(); ++j) {
    const Vector3& d = directions[j];
    w.col(static_cast<Eigen::Index>(j)) << d, pushers[owner[j]].contact->position.cross(d);
  }
}

}  // namespace

StepForces MaximumMarginForces(const MechanicsQuery& query, const ObjectProperties& object,
                               const Mechanics::Capabilities& capabilities, const ForceOptions& options) {
  StepForces out;
  if (capabilities.balance == Mechanics::Balance::kNone) return out;
  const std::vector<Pusher> pushers = Pushers(query, object, capabilities, options.sliding_tolerance);
  Wrench target = -WorldWrenchInObjectFrame(object.external_wrench_world, query.object_pose);
  if (capabilities.balance == Mechanics::Balance::kQuasiDynamic && capabilities.step_duration > 0.0) {
    target += object.inertia * query.object_twist / capabilities.step_duration;
  }
  // Every generator has a unit normal component, so the weights sum to the total normal force: squeezing harder
  // always widens the margin, and the budget bounds it.
  const double force = target.head<3>().norm() > 0.0 ? target.head<3>().norm() : target.norm();
  double budget = options.normal_force_ratio * force;
  Eigen::MatrixXd w;
  std::vector<std::size_t> owner;
  std::vector<Vector3> directions;
  Eigen::MatrixXd augmented;
  Eigen::VectorXd rhs(7);
  Eigen::VectorXd x;
  // Non-negative weights that balance with a total normal force within the budget (a slack column takes the rest).
  auto balances = [&](double shrink) {
    Generators(pushers, shrink, options.cone_edges, w, owner, directions);
    const Eigen::Index m = w.cols();
    if (m == 0) return target.norm() <= options.tolerance * std::max(target.norm(), 1e-300);
    if (!std::isfinite(budget)) {
      const double r = SolveNnlsInto(w, target, x);
      return r >= 0.0 && r <= options.tolerance * std::max(target.norm(), 1e-300);
    }
    augmented.setZero(7, m + 1);
    augmented.topLeftCorner(6, m) = w;
    augmented.row(6).setOnes();
    rhs << target, budget;
    const double r = SolveNnlsInto(augmented, rhs, x);
    return r >= 0.0 && r <= options.tolerance * rhs.norm();
  };
  if (!balances(1.0)) {
    budget = std::numeric_limits<double>::infinity();  // the balance needs more squeeze than the budget: no budget
    if (!balances(1.0)) return out;
  }
  double feasible = 1.0;
  double infeasible = 0.0;
  if (balances(0.0)) {
    feasible = 0.0;
  } else {
    for (int i = 0; i < options.bisection_steps; ++i) {
      const double mid = 0.5 * (feasible + infeasible);
      (balances(mid) ? feasible : infeasible) = mid;
    }
  }
  balances(feasible);
  const Eigen::Index m = w.cols();
  Eigen::VectorXd weights = x.head(m).cwiseMax(0.0);
  if (m > 0) {
    // The minimum-norm weights at that shrinking (unique, so symmetric grasps get symmetric forces): they stay in
    // the shrunk cones whatever their total, which may pass the budget a little.
    Eigen::VectorXd minimum;
    if (SolveMinimumNormNonNegative(w, target, minimum) &&
        (w * minimum - target).norm() <= options.tolerance * std::max(target.norm(), 1e-300)) {
      weights = minimum;
    }
  }
  const std::size_t ne = query.environment_contacts.size();
  std::vector<Vector3> forces(pushers.size(), Vector3::Zero());
  for (std::size_t j = 0; j < directions.size(); ++j) forces[owner[j]] += weights[static_cast<Eigen::Index>(j)] * directions[j];
  out.environment.assign(forces.begin(), forces.begin() + static_cast<long>(ne));
  out.robot.assign(forces.begin() + static_cast<long>(ne), forces.end());
  out.found = true;
  out.margin = SmallestConeMargin(query, out.environment, out.robot, object, options.sliding_tolerance);
  return out;
}

namespace {

/// How much faster than its limits an interval's motion is over its duration: the ratio of each speed to its
/// limit, the largest.
double SpeedRatio(const IntervalMotion& m, double duration, const TimingLimits& limits) {
  double need = std::max(m.translation.norm() / limits.speed, m.rotation.norm() / limits.angular_speed);
  for (Eigen::Index j = 0; j < m.joints.size(); ++j) {
    const double limit = j < limits.joint_speeds.size() && std::isfinite(limits.joint_speeds[j]) ? limits.joint_speeds[j]
                                                                                                  : limits.joint_speed;
    need = std::max(need, std::abs(m.joints[j]) / limit);
  }
  return duration > 0.0 ? need / duration : (need > 0.0 ? std::numeric_limits<double>::infinity() : 0.0);
}

/// The largest ratio of an acceleration to its limit.
double AccelerationRatio(const StepAcceleration& a, const TimingLimits& limits) {
  double r = 0.0;
  if (limits.acceleration > 0.0) r = std::max(r, a.linear.norm() / limits.acceleration);
  if (limits.angular_acceleration > 0.0) r = std::max(r, a.angular.norm() / limits.angular_acceleration);
  if (limits.joint_acceleration > 0.0 && a.joints.size() > 0) {
    r = std::max(r, a.joints.cwiseAbs().maxCoeff() / limits.joint_acceleration);
  }
  return r;
}

/// The hinge on the squared acceleration ratios of one group at a step between two intervals (either may be
/// absent: then its velocity is zero and its duration does not count). Residuals: one per component group row.
struct AccelerationHinge {
  /// Columns: the motion of the interval before and after, stacked (group rows); limits per row group.
  Eigen::MatrixXd before;  // rows x 1 blocks: each row group is 3 (linear, angular) or 1 (a joint)
  Eigen::MatrixXd after;
  std::vector<int> group_size;
  std::vector<double> limit;
  bool has_before = false;
  bool has_after = false;
  double weight = 1.0;
  /// The smoothness term: each acceleration component over its limit, times sqrt(smoothing * duration /
  /// reference), one residual per row after the hinges; none when 0.
  double smoothing = 0.0;
  double reference = 1.0;

  int Residuals() const {
    int rows = 0;
    for (int g : group_size) rows += g;
    return static_cast<int>(group_size.size()) + (smoothing > 0.0 ? rows : 0);
  }

  template <typename T>
  bool Evaluate(const T* tb, const T* ta, T* r) const {
    using std::sqrt;
    const T zero(0);
    const T duration = T(0.5) * ((has_before ? *tb : zero) + (has_after ? *ta : zero));
    Eigen::Index row = 0;
    for (std::size_t g = 0; g < group_size.size(); ++g) {
      T squared(0);
      for (int j = 0; j < group_size[g]; ++j, ++row) {
        T dv(0);
        if (has_after) dv += T(after(row, 0)) / *ta;
        if (has_before) dv -= T(before(row, 0)) / *tb;
        const T a = dv / duration;
        squared += a * a;
        if (smoothing > 0.0) {
          r[group_size.size() + static_cast<std::size_t>(row)] =
              a / T(limit[g]) * sqrt(T(smoothing / reference) * duration);
        }
      }
      const T excess = squared / T(limit[g] * limit[g]) - T(1);
      r[g] = excess > zero ? T(weight) * excess : zero;
    }
    return true;
  }
};

struct HingeBoth {
  AccelerationHinge h;
  template <typename T>
  bool operator()(const T* tb, const T* ta, T* r) const { return h.Evaluate(tb, ta, r); }
};
struct HingeOne {
  AccelerationHinge h;
  template <typename T>
  bool operator()(const T* t, T* r) const { return h.Evaluate(t, t, r); }
};

/// Total time, as least squares: sqrt(t / reference) squared sums to the total over the reference.
struct TimeCost {
  double reference;
  template <typename T>
  bool operator()(const T* t, T* r) const {
    using std::sqrt;
    r[0] = sqrt(*t / T(reference));
    return true;
  }
};

}  // namespace

TimingResult TimeSteps(const std::vector<IntervalMotion>& motions, const std::vector<double>& relocation,
                       const TimingLimits& limits, const Deadline& deadline) {
  TimingResult out;
  const std::size_t m = motions.size();
  std::vector<double> lower(m, 0.0);
  for (std::size_t i = 0; i < m; ++i) lower[i] = SpeedRatio(motions[i], 1.0, limits);
  std::vector<double> tau = lower;
  double reference = 0.0;
  for (double l : lower) reference += l;

  // Groups of an acceleration: linear (3 rows), angular (3), each joint (1), those with a limit.
  const Eigen::Index joints = m > 0 ? motions.front().joints.size() : 0;
  std::vector<int> group_size;
  std::vector<double> group_limit;
  if (limits.acceleration > 0.0) { group_size.push_back(3); group_limit.push_back(limits.acceleration); }
  if (limits.angular_acceleration > 0.0) { group_size.push_back(3); group_limit.push_back(limits.angular_acceleration); }
  if (limits.joint_acceleration > 0.0) {
    for (Eigen::Index j = 0; j < joints; ++j) { group_size.push_back(1); group_limit.push_back(limits.joint_acceleration); }
  }
  auto stack = [&](const IntervalMotion& x) {
    Eigen::MatrixXd v(0, 1);
    std::vector<double> rows;
    if (limits.acceleration > 0.0) rows.insert(rows.end(), x.translation.data(), x.translation.data() + 3);
    if (limits.angular_acceleration > 0.0) rows.insert(rows.end(), x.rotation.data(), x.rotation.data() + 3);
    if (limits.joint_acceleration > 0.0) rows.insert(rows.end(), x.joints.data(), x.joints.data() + x.joints.size());
    v = Eigen::Map<const Eigen::VectorXd>(rows.data(), static_cast<Eigen::Index>(rows.size()));
    return v;
  };

  if (reference > 0.0 && !group_size.empty() && !deadline.Expired()) {
    ceres::Problem problem;
    for (std::size_t i = 0; i < m; ++i) {
      if (!(lower[i] > 0.0)) continue;
      problem.AddParameterBlock(&tau[i], 1);
      problem.SetParameterLowerBound(&tau[i], 0, lower[i]);
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<TimeCost, 1, 1>(new TimeCost{reference}), nullptr, &tau[i]);
    }
    for (std::size_t k = 0; k <= m; ++k) {
      AccelerationHinge h;
      h.group_size = group_size;
      h.limit = group_limit;
      h.weight = 1e3;
      h.smoothing = limits.smoothing;
      h.reference = reference;
      h.has_before = k > 0 && lower[k - 1] > 0.0 && relocation[k] == 0.0;
      h.has_after = k < m && lower[k] > 0.0;
      // A relocation at step k: the object arrives at rest, and leaves from rest after the fingers moved.
      if (k > 0 && lower[k - 1] > 0.0 && relocation[k] > 0.0) {
        AccelerationHinge stop = h;
        stop.has_before = true;
        stop.has_after = false;
        stop.before = stack(motions[k - 1]);
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<HingeOne, ceres::DYNAMIC, 1>(new HingeOne{stop}, stop.Residuals()),
                                 nullptr, &tau[k - 1]);
      }
      if (!h.has_before && !h.has_after) continue;
      if (h.has_before) h.before = stack(motions[k - 1]);
      if (h.has_after) h.after = stack(motions[k]);
      if (h.has_before && h.has_after) {
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<HingeBoth, ceres::DYNAMIC, 1, 1>(new HingeBoth{h}, h.Residuals()),
                                 nullptr, &tau[k - 1], &tau[k]);
      } else {
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<HingeOne, ceres::DYNAMIC, 1>(new HingeOne{h}, h.Residuals()),
                                 nullptr, h.has_before ? &tau[k - 1] : &tau[k]);
      }
    }
    const ceres::Solver::Summary summary = SolveWithin(problem, limits.max_iterations, deadline);
    out.message = summary.BriefReport();
    if (!summary.IsSolutionUsable()) tau = lower;
    // Bounds hold exactly, and an interval the solver left a rounding error above its velocity bound meets it.
    for (std::size_t i = 0; i < m; ++i) tau[i] = tau[i] <= lower[i] * (1.0 + 1e-6) ? lower[i] : tau[i];
  }

  auto build = [&](const std::vector<double>& durations) {
    StepTiming t;
    t.relocation = relocation;
    t.times.assign(m + 1, 0.0);
    t.times[0] = relocation.empty() ? 0.0 : relocation[0];
    for (std::size_t i = 0; i < m; ++i) t.times[i + 1] = t.times[i] + durations[i] + relocation[i + 1];
    return t;
  };
  auto peak_acceleration = [&](const StepTiming& t) {
    double peak = 0.0;
    for (const StepAcceleration& a : StepAccelerations(motions, t)) peak = std::max(peak, AccelerationRatio(a, limits));
    return peak;
  };
  StepTiming timing = build(tau);
  // Where an acceleration limit is still exceeded (the hinges leave rounding-sized excesses), slow the intervals
  // either side of that step down: their accelerations scale with 1 / s^2. A few passes settle what that does to
  // the neighbours; should they not, the whole plan slows down.
  for (int pass = 0; pass < 20; ++pass) {
    bool exceeded = false;
    std::vector<double> slow(m, 1.0);
    for (const StepAcceleration& a : StepAccelerations(motions, timing)) {
      const double r = AccelerationRatio(a, limits);
      if (!(r > 1.0)) continue;
      exceeded = true;
      const double s = std::sqrt(r) * (1.0 + 1e-12);
      if (a.step > 0) slow[a.step - 1] = std::max(slow[a.step - 1], s);
      if (a.step < m) slow[a.step] = std::max(slow[a.step], s);
    }
    if (!exceeded) break;
    for (std::size_t i = 0; i < m; ++i) tau[i] *= slow[i];
    timing = build(tau);
  }
  const double excess = peak_acceleration(timing);
  if (excess > 1.0) {
    const double s = std::sqrt(excess) * (1.0 + 1e-12);
    for (double& t : tau) t *= s;
    timing = build(tau);
  }
  out.peak_acceleration_ratio = peak_acceleration(timing);
  for (std::size_t i = 0; i < m; ++i) out.peak_speed_ratio = std::max(out.peak_speed_ratio, SpeedRatio(motions[i], tau[i], limits));
  out.timing = std::move(timing);
  return out;
}

TimingResult FixedSpeedAtLimits(const std::vector<IntervalMotion>& motions, const std::vector<double>& relocation,
                                const TimingLimits& limits) {
  const std::size_t m = motions.size();
  std::vector<double> tau(m, 0.0);
  double slow = 1.0;
  for (std::size_t i = 0; i < m; ++i) {
    tau[i] = std::max(motions[i].translation.norm() / limits.speed, motions[i].rotation.norm() / limits.angular_speed);
    slow = std::max(slow, SpeedRatio(motions[i], tau[i], limits));  // the joints may need longer
  }
  auto build = [&](double s) {
    StepTiming t;
    t.relocation = relocation;
    t.times.assign(m + 1, relocation.empty() ? 0.0 : relocation[0]);
    for (std::size_t i = 0; i < m; ++i) t.times[i + 1] = t.times[i] + s * tau[i] + relocation[i + 1];
    return t;
  };
  TimingResult out;
  out.timing = build(slow);
  double peak = 0.0;
  for (const StepAcceleration& a : StepAccelerations(motions, out.timing)) peak = std::max(peak, AccelerationRatio(a, limits));
  if (peak > 1.0) out.timing = build(slow * std::sqrt(peak) * (1.0 + 1e-12));
  for (std::size_t i = 0; i < m; ++i) {
    out.peak_speed_ratio = std::max(out.peak_speed_ratio, SpeedRatio(motions[i], out.timing.Motion(i), limits));
  }
  for (const StepAcceleration& a : StepAccelerations(motions, out.timing)) {
    out.peak_acceleration_ratio = std::max(out.peak_acceleration_ratio, AccelerationRatio(a, limits));
  }
  return out;
}

std::optional<Invalid> ValidateSteps(const std::vector<PlanStep>& steps, const std::vector<Pose>& poses,
                                     const OptimizationProblem& problem, const ValidationTolerances& tolerances,
                                     const Deadline& deadline, std::size_t from) {
  const Robot& robot = *problem.robot;
  const WorldView& world = *problem.world;
  const std::size_t n = steps.size();
  for (std::size_t i = from; i < n; ++i) {
    if (deadline.Expired()) return Invalid{i, "the deadline passed"};
    const PlanStep& step = steps[i];
    const Pose& pose = poses[i];
    if (step.relocation) continue;  // relocation poses are never moved
    if (step.robot_contacts.NumActive() > 0) {
      if (!robot.IsReachable(step.robot_contacts, pose)) return Invalid{i, "the robot cannot reach its contacts"};
      if (robot.InCollision(step.robot_contacts, pose, world)) return Invalid{i, "the robot collides with the world"};
    }
    for (const ContactPoint& c : world.EnvironmentContacts(pose)) {
      if (c.signed_distance < -tolerances.penetration_limit) return Invalid{i, "the object penetrates the environment"};
    }
    for (const ContactPoint& c : step.environment_contacts) {
      const double gap = world.DistanceToEnvironment(Shape::Sphere(1e-6), Pose(pose.TransformPoint(c.position), Eigen::Quaterniond::Identity()));
      if (gap > tolerances.contact_gap_limit) return Invalid{i, "an environment contact leaves the environment"};
    }
    MechanicsQuery query;
    query.object_pose = pose;
    query.environment_contacts = step.environment_contacts;
    query.need_forces = false;
    if (step.robot_contacts.NumActive() > 0) query.robot_contacts = robot.PointContacts(step.robot_contacts, pose);
    if (i + 1 < n) {
      if (PoseDistance(pose, poses[i + 1], tolerances.translation_weight, tolerances.rotation_weight) > tolerances.max_step) {
        return Invalid{i, "the object jumps too far to the next step"};
      }
      query.object_twist = BodyTwistTowards(pose, poses[i + 1]);
      query.environment_mode = ModeOfVelocity(step.environment_contacts, query.object_twist, tolerances.sliding_tolerance);
    } else {
      query.environment_mode = ContactMode::AllSticking(step.environment_contacts.size());
    }
    if (!problem.mechanics->CheckStep(query, problem.object).feasible) {
      return Invalid{i, "the mechanics do not allow the step"};
    }
  }
  return std::nullopt;
}

}  // namespace dexplan::ceres_trajectory
