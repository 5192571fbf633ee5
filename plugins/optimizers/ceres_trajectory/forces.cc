// Stage 2 of ceres_trajectory: the forces farthest from slipping at one step (trajectory.h).
#include "trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/solvers.h>

namespace dexplan::ceres_trajectory {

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

}  // namespace dexplan::ceres_trajectory
